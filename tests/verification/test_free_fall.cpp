// Free fall: velocity Verlet is exact for a constant force, so x(t) = x0 + v0 t + g t^2/2 and
// v(t) = v0 + g t hold to round-off, and the ledger's gravity work balances the kinetic energy.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "verification/contact_harness.hpp"

namespace fragdem::verification {
namespace {

TEST(FreeFall, ExactParabola) {
  world::World w;
  w.materials.push_back(hertz_material("m", 1e9, 0.3, 2500, 0.5, 1.0));
  w.gravity = Vec3(0.3, -0.2, -9.81);
  const Vec3 x0(0.1, -0.2, 0.3), v0(1.0, 0.5, 2.0);
  world::ParticleInit init;
  init.radius = 0.01;
  init.position = x0;
  init.velocity = v0;
  init.density = 2500;
  const auto id = w.particles.add(init);
  engine::EngineOptions opt;
  opt.dt = 1e-4;
  opt.domain_margin = 100;
  engine::Engine e(w, opt);
  e.initialise();
  double worst_x = 0, worst_v = 0;
  for (int n = 1; n <= 5000; ++n) {
    e.step();
    const double t = n * opt.dt;
    const Vec3 x = x0 + v0 * t + 0.5 * w.gravity * t * t;
    const Vec3 v = v0 + w.gravity * t;
    const auto s = w.particles.slot_of(id);
    worst_x = std::max(worst_x, (w.particles.x[s] - x).norm() / x.norm());
    worst_v = std::max(worst_v, (w.particles.v[s] - v).norm() / v.norm());
  }
  const auto& l = e.energy();
  const double res = std::abs(l.residual()) / l.kinetic();
  std::printf("[free fall] t = 0.5 s: max rel error x %.2e, v %.2e; ledger residual / KE %.2e\n",
              worst_x, worst_v, res);
  EXPECT_LT(worst_x, 1e-10);
  EXPECT_LT(worst_v, 1e-10);
  EXPECT_LT(res, 1e-10);
  EXPECT_GT(e.neighbors().builds, 10);  // the list was rebuilt on the way (no neighbours, no harm)
}

}  // namespace
}  // namespace fragdem::verification
