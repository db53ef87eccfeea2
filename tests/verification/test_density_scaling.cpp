// Density scaling (seed ch. 3): fictitious masses make a unit time step stable for any
// stiffness, so a quasi-static compression takes few steps.  The response must still be the
// static one: a column of N spheres between two walls is N + 1 springs in series.
#include <gtest/gtest.h>

#include "fragdem/engine/engine.hpp"
#include "fragdem/world/world.hpp"

using namespace fragdem;

TEST(DensityScaling, ColumnCompressionIsStableAndQuasiStatic) {
  world::World w;
  world::Material m;
  m.name = "stiff";
  m.density = 2650;
  m.law = world::LawKind::kLinear;
  m.kn = 2e8;  // [N/m]; pair stiffness k = kn/2 by the series rule
  m.ks = 1e8;
  m.friction = 0.5;
  m.local_damping = 0.7;
  w.materials.push_back(m);
  const int n = 8;
  const double r = 1e-3;
  for (int k = 0; k < n; ++k)
    w.particles.add(
        {r, Vec3(0, 0, r + 2 * r * k), Vec3::Zero(), Vec3::Zero(), 0, false, m.density});
  world::Wall floor;
  floor.name = "floor";
  floor.point = Vec3::Zero();
  floor.normal = Vec3(0, 0, 1);
  w.walls.push_back(floor);
  world::Wall top = floor;
  top.name = "top";
  top.point = Vec3(0, 0, 2 * r * n);
  top.normal = Vec3(0, 0, -1);
  const double speed = 2e-10;  // [m per step], dt = 1 s
  top.velocity = Vec3(0, 0, -speed);
  w.walls.push_back(top);

  engine::EngineOptions o;
  o.dt = 1.0;  // unit step: with true masses (~1e-5 kg) the critical step is ~3e-7 s
  o.density_scaling = true;
  o.threads = 1;
  engine::Engine e(w, o);
  e.initialise();
  const int steps = 20000;
  for (int s = 0; s < steps; ++s) e.step();

  const double compression = speed * steps;  // total shortening [m]
  const double k_pair = m.kn / 2;
  const double expected = k_pair * compression / (n + 1);  // N + 1 equal springs in series
  const double measured = w.walls[1].force.z();            // particles push the top wall up (+z)
  EXPECT_NEAR(measured, expected, 0.01 * expected);
  EXPECT_NEAR(-w.walls[0].force.z(), expected, 0.01 * expected);
}
