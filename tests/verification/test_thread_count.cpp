// Thread count: 1 and 2 threads differ only in the order in which a sphere's contact forces
// are summed (engine.cpp: per-thread buffers reduced in thread order), i.e. by round-off that
// a dense packing then amplifies; the same thread count twice must be bit-identical.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>

#include "verification/packing.hpp"

namespace fragdem::verification {
namespace {

struct Snapshot {
  std::vector<std::uint32_t> id;
  std::vector<Vec3> x, v, w;
};

Snapshot run(world::World w, int threads, int steps) {
  engine::EngineOptions opt;
  opt.threads = threads;
  opt.min_particles_per_thread = 1;  // really use 2 threads on 512 spheres
  engine::Engine e(w, opt);
  e.initialise();
  EXPECT_EQ(e.threads(), threads);
  for (int k = 0; k < steps; ++k) e.step();
  return {w.particles.id, w.particles.x, w.particles.v, w.particles.w};
}

TEST(ThreadCount, OneAndTwoThreadsAgree) {
  // A dense, moving packing: 512 spheres falling onto the floor and each other, taken after
  // 2000 steps (~0.028 s) when most are in contact.
  BoxPackingSpec spec;
  spec.spacing = 2.0e-3;
  spec.speed = 0.05;
  spec.seed = 11;
  auto w0 = make_box_packing(spec);
  w0.gravity = Vec3(0, 0, -9.81);
  {
    engine::Engine e(w0, engine::EngineOptions{});
    e.initialise();
    for (int k = 0; k < 2000; ++k) e.step();
    ASSERT_GT(e.diagnostics().contacts, w0.particles.size());
  }
  const int steps = 400;
  const auto a = run(w0, 1, steps);
  const auto b = run(w0, 2, steps);
  const auto c = run(w0, 2, steps);
  ASSERT_EQ(a.id, b.id);
  double dx = 0, dv = 0, vmax = 0;
  for (std::size_t i = 0; i < a.x.size(); ++i) {
    dx = std::max(dx, (a.x[i] - b.x[i]).norm());
    dv = std::max(dv, (a.v[i] - b.v[i]).norm());
    vmax = std::max(vmax, a.v[i].norm());
  }
  const double bitwise = std::memcmp(b.x.data(), c.x.data(), b.x.size() * sizeof(Vec3)) == 0 &&
                         std::memcmp(b.v.data(), c.v.data(), b.v.size() * sizeof(Vec3)) == 0 &&
                         std::memcmp(b.w.data(), c.w.data(), b.w.size() * sizeof(Vec3)) == 0;
  std::printf(
      "[threads] %zu spheres, %d steps: 1 vs 2 threads max |dx| %.2e m (%.2e R_min), max |dv| %.2e "
      "m/s"
      " (%.2e of max speed %.2e); 2 vs 2 threads bit-identical: %s\n",
      a.x.size(), steps, dx, dx / spec.r_min, dv, dv / vmax, vmax, bitwise ? "yes" : "NO");
  // Stated tolerance: after 400 steps of this dense packing, positions agree to 1e-11 R_min and
  // velocities to 1e-10 of the largest speed (round-off of ~1e-16 per summation amplified by the
  // contact network; measured 3.9e-13 R_min and 8.0e-13 with GCC 12 -O3 -march=native;
  // 1000 steps gave 8.7e-12 and 2.8e-11: the growth is chaotic, hence the margin).
  EXPECT_LT(dx, 1e-11 * spec.r_min);
  EXPECT_LT(dv, 1e-10 * vmax);
  EXPECT_TRUE(bitwise);
}

}  // namespace
}  // namespace fragdem::verification
