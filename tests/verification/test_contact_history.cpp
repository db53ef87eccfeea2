// Contact history (the tangential spring) survives neighbour-list rebuilds and the spatial
// sort that reorders particle slots: a sphere dragged slowly across another under a fixed
// overlap, and one dragged along the floor, give the same tangential force history whether the
// list is never rebuilt or rebuilt and re-sorted at every step while spectators shuffle slots.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "verification/packing.hpp"

namespace fragdem::verification {
namespace {

struct TangentialTrace {
  std::vector<Vec3> pair, wall;  // tangential contact force on the dragged spheres [N]
  int slot_changes = 0;
  long long builds = 0;
};

TangentialTrace drag(bool shuffle) {
  const double R = 1e-3, delta0 = 1e-6, v = 1e-3;  // overlap 1e-3 R; drag at 1 mm/s
  world::World w;
  w.materials = {hertz_material("grain", 1e8, 0.3, 2500, 0.5, 0.7),
                 hertz_material("floor", 1e8, 0.3, 2500, 0.5, 0.7)};
  auto add = [&](Vec3 x, Vec3 vel, bool fixed) {
    world::ParticleInit p;
    p.radius = R;
    p.position = x;
    p.velocity = vel;
    p.fixed = fixed;
    p.density = 2500;
    return w.particles.add(p);
  };
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  if (shuffle) {  // spectators first, so the dragged spheres sit among them in slot order
    for (int k = 0; k < 60; ++k)
      add(Vec3(10e-3 + 3e-3 * (k % 4), 3e-3 * ((k / 4) % 5), 5e-3 + 3e-3 * (k / 20)),
          Vec3(5 * u(rng), 5 * u(rng), 5 * u(rng)), false);
  }
  const auto lower = add(Vec3(0, 0, 5e-3), Vec3::Zero(), true);
  const auto upper = add(Vec3(0, 0, 5e-3 + 2 * R - delta0), Vec3(v, 0, 0), true);
  const auto slider = add(Vec3(-10e-3, 0, R - delta0), Vec3(0, v, 0), true);
  world::Wall floor;
  floor.material = 1;
  w.walls.push_back(floor);
  engine::EngineOptions opt;
  opt.dt = 2e-7;
  opt.skin = shuffle ? 0.2 * R : 5 * R;  // reference: a skin so large the list never rebuilds
  opt.sort_every = shuffle ? 1 : 0;
  opt.domain_margin = 1.0;
  engine::Engine e(w, opt);
  e.initialise();
  TangentialTrace tr;
  auto& p = w.particles;
  std::uint32_t last_slot = p.slot_of(upper);
  for (int k = 0; k < 4000; ++k) {  // 0.8 ms: sticking, then sliding (mu F_n reached ~0.35 ms)
    e.step();
    if (shuffle) e.neighbors_mutable().rebuild(p, w.walls, true, 1);  // forced rebuild + sort
    const auto iu = p.slot_of(upper), il = p.slot_of(lower), is = p.slot_of(slider);
    if (iu != last_slot) ++tr.slot_changes, last_slot = iu;
    const Vec3 n = (p.x[iu] - p.x[il]).normalized();
    const Vec3 f = p.f_contact[iu];
    tr.pair.push_back(f - f.dot(n) * n);
    const Vec3 fs = p.f_contact[is];
    tr.wall.push_back(fs - fs.z() * Vec3(0, 0, 1));
  }
  tr.builds = e.neighbors().builds;
  return tr;
}

TEST(ContactHistory, SurvivesRebuildAndReorder) {
  const auto ref = drag(false);
  const auto got = drag(true);
  ASSERT_EQ(ref.pair.size(), got.pair.size());
  EXPECT_EQ(ref.builds, 1);  // the reference never rebuilt after initialise
  double worst_pair = 0, worst_wall = 0, fmax_pair = 0, fmax_wall = 0, max_jump = 0;
  for (std::size_t k = 0; k < ref.pair.size(); ++k) {
    fmax_pair = std::max(fmax_pair, ref.pair[k].norm());
    fmax_wall = std::max(fmax_wall, ref.wall[k].norm());
  }
  for (std::size_t k = 0; k < ref.pair.size(); ++k) {
    worst_pair = std::max(worst_pair, (ref.pair[k] - got.pair[k]).norm() / fmax_pair);
    worst_wall = std::max(worst_wall, (ref.wall[k] - got.wall[k]).norm() / fmax_wall);
    if (k > 0) max_jump = std::max(max_jump, (got.pair[k] - got.pair[k - 1]).norm() / fmax_pair);
  }
  std::printf(
      "[history] %lld rebuilds, %d slot changes of the dragged sphere; peak |F_t| pair %.4e N,"
      " wall %.4e N; max rel difference pair %.2e, wall %.2e; largest step-to-step change %.2e\n",
      got.builds, got.slot_changes, fmax_pair, fmax_wall, worst_pair, worst_wall, max_jump);
  EXPECT_GE(got.builds, 4000);
  EXPECT_GE(got.slot_changes, 10);
  EXPECT_GT(fmax_pair, 0.0);
  EXPECT_LT(worst_pair, 1e-9);
  EXPECT_LT(worst_wall, 1e-9);
  // Continuity: F_t builds up over ~1750 steps, so no step may change it by more than 1e-2 of
  // its peak (a lost history would drop it to ~0 in one step).
  EXPECT_LT(max_jump, 1e-2);
}

}  // namespace
}  // namespace fragdem::verification
