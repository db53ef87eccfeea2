// Forces do not depend on the order in which particles were inserted: the same packing built
// in natural and in shuffled order gives, per physical sphere, the same force and torque to
// 1e-12 relative (only the summation order of a sphere's contacts may differ).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <random>

#include "verification/packing.hpp"

namespace fragdem::verification {
namespace {

void compare_orders(int sort_every) {
  BoxPackingSpec spec;
  spec.nx = spec.ny = spec.nz = 7;
  spec.spacing =
      1.72e-3;       // < 2 R_min + 0.12 mm: most neighbours overlap, and the walls are touched
  spec.speed = 0.2;  // dashpots and tangential springs act from the first evaluation
  spec.spin = 100;
  spec.seed = 3;
  const std::size_t n = static_cast<std::size_t>(spec.nx * spec.ny * spec.nz);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937_64(99));
  std::vector<std::uint32_t> ids_a, ids_b;
  auto wa = make_box_packing(spec, {}, &ids_a);
  auto wb = make_box_packing(spec, order, &ids_b);
  engine::EngineOptions opt;
  opt.sort_every = sort_every;
  engine::Engine ea(wa, opt), eb(wb, opt);
  ea.initialise();
  eb.initialise();
  ASSERT_EQ(ea.diagnostics().contacts, eb.diagnostics().contacts);
  ASSERT_GT(ea.diagnostics().contacts, 2 * n);
  // Per-sphere force scale: the sum of the magnitudes of its contact forces (from a brute-force
  // Hertz evaluation, elastic part), so that a sphere whose forces nearly cancel is not judged
  // relative to ~0.
  const auto& pa = wa.particles;
  const double e_star =
      spec.particle.young / (2 * (1 - spec.particle.poisson * spec.particle.poisson));
  std::vector<double> scale(n, 0.0);
  for (std::size_t s = 0; s < n; ++s) {
    const auto i = pa.slot_of(ids_a[s]);
    for (std::size_t t = 0; t < n; ++t) {
      const auto j = pa.slot_of(ids_a[t]);
      const double d = pa.radius[i] + pa.radius[j] - (pa.x[i] - pa.x[j]).norm();
      if (s == t || d <= 0) continue;
      const double r_eff = pa.radius[i] * pa.radius[j] / (pa.radius[i] + pa.radius[j]);
      scale[s] += 4.0 / 3.0 * e_star * std::sqrt(r_eff) * std::pow(d, 1.5);
    }
    scale[s] += pa.f_contact[i].norm();
  }
  double worst_f = 0, worst_t = 0;
  for (std::size_t s = 0; s < n; ++s) {
    const auto i = pa.slot_of(ids_a[s]);
    const auto j = wb.particles.slot_of(ids_b[s]);
    ASSERT_EQ(pa.x[i], wb.particles.x[j]);
    const double torque_scale = scale[s] * pa.radius[i];
    worst_f = std::max(worst_f, (pa.f[i] - wb.particles.f[j]).norm() / scale[s]);
    worst_t = std::max(worst_t, (pa.torque[i] - wb.particles.torque[j]).norm() / torque_scale);
  }
  const double de = std::abs(ea.energy().strain - eb.energy().strain) / ea.energy().strain;
  std::printf(
      "[order] sort_every %d: %zu spheres, %zu contacts; max rel difference force %.2e, torque "
      "%.2e,"
      " strain energy %.2e\n",
      sort_every, n, ea.diagnostics().contacts, worst_f, worst_t, de);
  EXPECT_LT(worst_f, 1e-12);
  EXPECT_LT(worst_t, 1e-12);
  EXPECT_LT(de, 1e-12);
}

TEST(ParticleOrder, ForcesIndependentOfInsertionOrder) { compare_orders(20); }
TEST(ParticleOrder, ForcesIndependentOfInsertionOrderUnsorted) { compare_orders(0); }

}  // namespace
}  // namespace fragdem::verification
