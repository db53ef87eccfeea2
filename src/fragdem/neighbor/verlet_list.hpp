// Verlet neighbour lists with a skin: sphere pairs and sphere-wall pairs whose surfaces are
// closer than `skin`.  Rebuilt when any particle (or wall) has moved more than skin/2 since the
// last build, which guarantees no contact is missed in between.
//
// Contact history (the tangential spring of each pair) lives beside the list and is carried
// across rebuilds and particle reordering by keying it on the pair of stable ids: the active
// entries of the old list are sorted by key, and each new pair finds its history by binary
// search (DEM-Engine's sort-and-merge idea, without a hash map).
#pragma once
#include <cstdint>
#include <vector>

#include "fragdem/core/vec3.hpp"
#include "fragdem/neighbor/cell_grid.hpp"
#include "fragdem/world/particle_store.hpp"
#include "fragdem/world/wall.hpp"

namespace fragdem::neighbor {

// Half list in CSR form: the partners j > i of slot i are partner[offset[i] .. offset[i+1]).
struct PairList {
  std::vector<std::uint32_t> offset;
  std::vector<std::uint32_t> partner;
  std::vector<Vec3> shear;  // tangential spring s per pair [m]
  [[nodiscard]] std::size_t size() const { return partner.size(); }
};

struct WallPairList {
  std::vector<std::uint32_t> particle;  // slot
  std::vector<std::uint32_t> wall;      // wall index
  std::vector<Vec3> shear;              // tangential spring s [m]
  [[nodiscard]] std::size_t size() const { return particle.size(); }
};

struct HistoryEntry {
  std::uint64_t key;
  Vec3 shear;
};

class VerletList {
 public:
  double skin = 0;  // [m]

  // Rebuilds both lists, carrying history over.  `sort` also reorders the particles by cell
  // for cache locality before building (done every few rebuilds by the engine).
  void rebuild(world::ParticleStore& p, const std::vector<world::Wall>& walls, bool sort,
               int threads);
  [[nodiscard]] bool needs_rebuild(const world::ParticleStore& p,
                                   const std::vector<world::Wall>& walls) const;

  PairList pairs;
  WallPairList wall_pairs;
  long long builds = 0;

  // History in key form, for checkpoints (stable across reordering).
  [[nodiscard]] std::vector<HistoryEntry> pair_history(const world::ParticleStore& p) const;
  [[nodiscard]] std::vector<HistoryEntry> wall_history(const world::ParticleStore& p) const;
  // Checkpoint access: the positions the current lists were built at.
  std::vector<Vec3>& built_positions() { return x_at_build_; }
  std::vector<Vec3>& built_wall_points() { return wall_at_build_; }
  // Installs history read from a checkpoint; the next rebuild distributes it.
  void set_pending_history(std::vector<HistoryEntry> pairs, std::vector<HistoryEntry> walls);

 private:
  void build_pairs(const world::ParticleStore& p, int threads);
  void build_wall_pairs(const world::ParticleStore& p, const std::vector<world::Wall>& walls);

  CellGrid grid_;
  std::vector<Vec3> x_at_build_;
  std::vector<Vec3> wall_at_build_;
  std::vector<HistoryEntry> pending_pairs_, pending_walls_;
  bool has_pending_ = false;
};

inline std::uint64_t pair_key(std::uint32_t id_a, std::uint32_t id_b) {
  const std::uint64_t lo = id_a < id_b ? id_a : id_b, hi = id_a < id_b ? id_b : id_a;
  return (lo << 32) | hi;
}
inline std::uint64_t wall_key(std::uint32_t wall, std::uint32_t id) {
  return (static_cast<std::uint64_t>(wall) << 32) | id;
}

}  // namespace fragdem::neighbor
