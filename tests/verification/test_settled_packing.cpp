// A packing settled under gravity in a box: in static equilibrium the floor carries the whole
// weight (the side walls are frictionless, so they can exert no vertical force).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "verification/packing.hpp"

namespace fragdem::verification {
namespace {

TEST(SettledPacking, FloorCarriesTheWeight) {
  BoxPackingSpec spec;  // 8 x 8 x 8 = 512 spheres, R 0.8-1.0 mm, Hertz E = 10 MPa, e = 0.3
  spec.particle.local_damping = 0.3;
  spec.seed = 7;
  auto w = make_box_packing(spec);
  w.gravity = Vec3(0, 0, -9.81);
  engine::EngineOptions opt;  // automatic dt = 0.2 x Rayleigh time
  engine::Engine e(w, opt);
  e.initialise();
  double weight = 0;
  for (double m : w.particles.mass) weight += m * 9.81;
  const auto t0 = std::chrono::steady_clock::now();
  // Settle: until the mean unbalanced force is below 1e-4 of the mean particle weight and the
  // kinetic energy is negligible, checked every 500 steps (and a hard cap of 0.6 s simulated).
  const double mean_weight = weight / static_cast<double>(w.particles.size());
  long long steps = 0;
  double floor_force = 0, ratio = 1;
  while (w.time < 0.6) {
    for (int k = 0; k < 500; ++k) e.step();
    steps += 500;
    floor_force = -w.walls[0].force.z();
    ratio = e.diagnostics().mean_unbalanced_force / mean_weight;
    if (w.time > 0.1 && ratio < 1e-4) break;
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  double side_vertical = 0;
  for (std::size_t k = 1; k < w.walls.size(); ++k) side_vertical += std::abs(w.walls[k].force.z());
  const double err = std::abs(floor_force - weight) / weight;
  std::printf(
      "[packing] %zu spheres, dt %.3e s, %lld steps (%.3f s simulated, %.1f s wall), "
      "unbalanced/weight %.2e, KE %.2e J, floor force %.6e N vs weight %.6e N (err %.2e), "
      "side walls vertical %.1e N, contacts %zu\n",
      w.particles.size(), e.dt(), steps, w.time, secs, ratio, e.energy().kinetic(), floor_force,
      weight, err, side_vertical, e.diagnostics().contacts);
  EXPECT_LT(ratio, 1e-4) << "did not settle";
  EXPECT_LT(err, 0.005);
  EXPECT_LT(side_vertical, 1e-9 * weight);
  // Everything stayed inside the box, nothing exploded.
  for (std::size_t i = 0; i < w.particles.size(); ++i) EXPECT_GT(w.particles.x[i].z(), 0.0);
}

}  // namespace
}  // namespace fragdem::verification
