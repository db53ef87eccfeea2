// Per-particle sums of the velocity-dependent forces of one step: the contacts' dashpots and
// Cundall's local damping, each with its torque.  Velocity Verlet applies a force F(n) in two
// half-kicks, at the end of step n and at the start of step n+1; the engine books the energy
// each half-kick takes out of the kinetic energy, dt/4 F(n) . (v_before + v_after), when it
// happens (engine.cpp, above pair_forces).  The sums therefore live until the next step's
// first half, and a checkpoint saves them.
#pragma once
#include <array>
#include <cstddef>
#include <vector>

#include "fragdem/core/vec3.hpp"

namespace fragdem::engine {

struct DissipativeForces {
  enum Kind { kDashpotForce, kDashpotTorque, kLocalForce, kLocalTorque, kKinds };
  std::array<std::vector<Vec3>, kKinds> sum;

  void assign(std::size_t n) {
    for (auto& v : sum) v.assign(n, Vec3::Zero());
  }
  void resize(std::size_t n) {
    for (auto& v : sum) v.resize(n, Vec3::Zero());
  }
  void clear(std::size_t begin, std::size_t end) {
    for (auto& v : sum)
      for (std::size_t i = begin; i < end; ++i) v[i].setZero();
  }
  // Adds `overflow` (entries for slots first, first + 1, ...) into these sums.
  void add(const DissipativeForces& overflow, std::size_t first) {
    for (int k = 0; k < kKinds; ++k)
      for (std::size_t i = 0; i < overflow.sum[k].size(); ++i) sum[k][first + i] += overflow.sum[k][i];
  }
};

}  // namespace fragdem::engine
