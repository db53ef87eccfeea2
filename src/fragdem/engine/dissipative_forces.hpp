// Per-particle sums of the contacts' dashpot forces and torques in one step: their power at the
// end-of-step velocity is the energy they take out of the kinetic energy in velocity Verlet
// (engine.cpp, above pair_forces), exact for the scheme rather than a first-order estimate.
#pragma once
#include <array>
#include <cstddef>
#include <vector>

#include "fragdem/core/vec3.hpp"

namespace fragdem::engine {

struct DissipativeForces {
  enum Kind { kDashpotForce, kDashpotTorque, kKinds };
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
      for (std::size_t i = 0; i < overflow.sum[k].size(); ++i)
        sum[k][first + i] += overflow.sum[k][i];
  }
};

}  // namespace fragdem::engine
