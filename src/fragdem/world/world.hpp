// The World owns everything that is simulated: particles, walls, materials and the
// per-pair contact parameters derived from them.  It holds state, not algorithms.
#pragma once
#include <string>
#include <vector>

#include "fragdem/core/vec3.hpp"
#include "fragdem/world/bond_store.hpp"
#include "fragdem/world/material.hpp"
#include "fragdem/world/particle_store.hpp"
#include "fragdem/world/wall.hpp"

namespace fragdem::world {

// Per material pair overrides of the mixing rules ([[interaction]] in the scenario).
struct InteractionOverride {
  int material_a = 0, material_b = 0;
  double friction = -1;                                // < 0: use the mixing rule
  double restitution = -1;                             // < 0: use the mixing rule
  double kn = -1, ks = -1;                             // linear law only; < 0: use the mixing rule
  double rolling_friction = -1, rolling_damping = -1;  // < 0: use the mixing rule
};

struct World {
  ParticleStore particles;
  BondStore bonds;                     // intact bonds
  std::vector<BondBreak> bond_breaks;  // every bond that failed, in order
  std::vector<Wall> walls;
  std::vector<Material> materials;
  std::vector<InteractionOverride> overrides;
  Vec3 gravity = Vec3::Zero();  // [m/s^2]
  double time = 0;              // [s]
  long long step = 0;

  [[nodiscard]] int material_index(const std::string& name) const;
  [[nodiscard]] int wall_index(const std::string& name) const;
};

}  // namespace fragdem::world
