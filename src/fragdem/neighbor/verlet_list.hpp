// Verlet neighbour lists with a skin: sphere pairs and sphere-wall pairs whose surfaces are
// closer than `skin`.  Rebuilt when any particle (or wall) has moved more than skin/2 since the
// last build, which guarantees no contact is missed in between.
//
// Contact history (the per-contact state the contact model declares: the tangential spring, the
// rolling spring, ...) lives beside the list, `stride` doubles per pair, and is carried across
// rebuilds and particle reordering by keying it on the pair of stable ids: the active entries of
// the old list are sorted by key, and each new pair finds its history by binary search
// (DEM-Engine's sort-and-merge idea, without a hash map).
#pragma once
#include <cstdint>
#include <vector>

#include "fragdem/core/vec3.hpp"
#include "fragdem/neighbor/cell_grid.hpp"
#include "fragdem/world/particle_store.hpp"
#include "fragdem/world/wall.hpp"

namespace fragdem::neighbor {

// The contact history of a list: `stride` doubles per contact, in the order the contact model
// lays out its sub-models' state (contact/contact_model.hpp; the tangential spring first).
struct HistoryColumns {
  std::size_t stride = 3;
  std::vector<double> values;
  [[nodiscard]] double* of(std::size_t k) { return values.data() + k * stride; }
  [[nodiscard]] const double* of(std::size_t k) const { return values.data() + k * stride; }
  // The first three values as a vector: the tangential spring s [m].
  [[nodiscard]] Vec3 shear(std::size_t k) const { return Vec3(of(k)[0], of(k)[1], of(k)[2]); }
  [[nodiscard]] bool active(std::size_t k) const;  // any value not zero
  void reset(std::size_t contacts) { values.assign(contacts * stride, 0.0); }
};

// Half list in CSR form: the partners j > i of slot i are partner[offset[i] .. offset[i+1]).
struct PairList {
  std::vector<std::uint32_t> offset;
  std::vector<std::uint32_t> partner;
  HistoryColumns history;
  [[nodiscard]] std::size_t size() const { return partner.size(); }
};

struct WallPairList {
  std::vector<std::uint32_t> particle;  // slot
  std::vector<std::uint32_t> wall;      // wall index
  HistoryColumns history;
  [[nodiscard]] std::size_t size() const { return particle.size(); }
};

// The active history of a list by stable keys, sorted: what survives a rebuild, a particle
// change or a checkpoint.
struct KeyedHistory {
  std::size_t stride = 3;
  std::vector<std::uint64_t> keys;
  std::vector<double> values;  // stride per key
  [[nodiscard]] const double* find(std::uint64_t key) const;
  [[nodiscard]] std::size_t size() const { return keys.size(); }
  // Sorts by key, moving the values along.
  void sort();
  // The same entries with `stride` values each: the first min(old, new) kept, the rest zero.
  void restride(std::size_t stride);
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
  [[nodiscard]] KeyedHistory pair_history(const world::ParticleStore& p) const;
  [[nodiscard]] KeyedHistory wall_history(const world::ParticleStore& p) const;
  // The doubles of history per contact (the contact model's); a change keeps the leading values
  // of every contact and of the pending history.
  void set_history_stride(std::size_t stride);
  [[nodiscard]] std::size_t history_stride() const { return pairs.history.stride; }
  // Checkpoint access: the positions the current lists were built at.
  std::vector<Vec3>& built_positions() { return x_at_build_; }
  std::vector<Vec3>& built_wall_points() { return wall_at_build_; }
  std::vector<double>& built_wall_radii() { return wall_radius_at_build_; }
  // Installs history read from a checkpoint; the next rebuild distributes it.
  void set_pending_history(KeyedHistory pairs, KeyedHistory walls);

 private:
  void build_pairs(const world::ParticleStore& p, int threads);
  void build_wall_pairs(const world::ParticleStore& p, const std::vector<world::Wall>& walls);

  CellGrid grid_;
  std::vector<Vec3> x_at_build_;
  std::vector<Vec3> wall_at_build_;
  std::vector<double> wall_radius_at_build_;  // a cylinder's radius may change (a servo)
  KeyedHistory pending_pairs_, pending_walls_;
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
