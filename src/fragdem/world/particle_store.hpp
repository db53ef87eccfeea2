// Sphere state as structure-of-arrays.  Index i is the current storage slot, which spatial
// sorting may change; id[i] is the stable identity that survives reordering and is what
// contact history, probes and outputs refer to.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "fragdem/core/vec3.hpp"

namespace fragdem::world {

struct ParticleInit {
  double radius = 0;                     // R [m]
  Vec3 position = Vec3::Zero();          // [m]
  Vec3 velocity = Vec3::Zero();          // [m/s]
  Vec3 angular_velocity = Vec3::Zero();  // [rad/s]
  int material = 0;
  bool fixed = false;
  double density = 0;  // [kg/m^3], sets mass and inertia
};

class ParticleStore {
 public:
  // Appends one sphere; returns its stable id (ids are never reused).
  std::uint32_t add(const ParticleInit& p);
  [[nodiscard]] std::size_t size() const { return x.size(); }
  // The spheres' total volume, sum of 4/3 pi r^3 [m^3] (porosities of specimens).
  [[nodiscard]] double solid_volume() const;
  void reserve(std::size_t n);

  // Removes the slots whose flag is non-zero (replacement breakage), keeping the order of the
  // others.  Their ids are retired: slot_of() gives UINT32_MAX for them from then on.
  // Returns the number removed.
  std::size_t remove(std::span<const std::uint8_t> flag);

  // Reorders every array so that new slot k holds old slot order[k].
  void permute(std::span<const std::uint32_t> order);
  // Slot of a stable id (O(1) through the inverse map, rebuilt by permute/add).
  [[nodiscard]] std::uint32_t slot_of(std::uint32_t stable_id) const { return slot_[stable_id]; }
  [[nodiscard]] std::uint32_t next_id() const { return next_id_; }

  // After the arrays were overwritten in place (checkpoint restore): re-derive id -> slot.
  // `next_id`: the first id not yet given out when the checkpoint was taken (replacement
  // breakage retires ids and creates new ones, so it may exceed the scenario's own count).
  void restore_slot_map(std::uint32_t next_id);

  // Recomputes mass and inertia of slot i from radius and density (solid sphere).
  void set_mass_from_density(std::size_t i, double density);

  std::vector<std::uint32_t> id;
  std::vector<Vec3> x;              // centre [m]
  std::vector<Vec3> v;              // velocity [m/s]
  std::vector<Vec3> w;              // angular velocity [rad/s]
  std::vector<Vec3> f;              // resultant force [N] (contacts + body forces)
  std::vector<Vec3> torque;         // resultant torque [N m]
  std::vector<Vec3> f_contact;      // contact force only [N] (probes, unbalanced-force ratio)
  std::vector<double> radius;       // R [m]
  std::vector<double> mass;         // m [kg]  (true mass; density scaling keeps its own arrays)
  std::vector<double> inv_mass;     // 1/m, 0 for fixed particles [1/kg]
  std::vector<double> inv_inertia;  // 1/I, I = 2/5 m R^2, 0 for fixed [1/(kg m^2)]
  std::vector<int> material;
  std::vector<std::uint8_t> fixed;       // 1: velocity imposed, never integrated
  std::vector<std::int32_t> cluster;     // bonded-cluster / fragment id, -1 = none
  std::vector<std::int32_t> generation;  // breakage generation, 0 = original

 private:
  void rebuild_slot_map();
  std::vector<std::uint32_t> slot_;  // stable id -> slot, UINT32_MAX if removed
  std::uint32_t next_id_ = 0;
};

}  // namespace fragdem::world
