// Mixing rules of contact/pair_table (documented in its header and docs/model-reference.md).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fragdem/contact/pair_table.hpp"
#include "fragdem/contact/restitution.hpp"

namespace fragdem::contact {
namespace {

world::Material hertz(double e, double nu, double mu, double rest) {
  world::Material m;
  m.law = world::LawKind::kHertzMindlin;
  m.young = e;
  m.poisson = nu;
  m.shear_modulus = e / (2 * (1 + nu));
  m.friction = mu;
  m.restitution = rest;
  m.density = 1000;
  return m;
}

TEST(PairTable, HertzMixingRules) {
  world::World w;
  w.materials = {hertz(4.8e10, 0.2, 0.3, 0.9), hertz(2.0e10, 0.25, 0.5, 0.6)};
  const PairTable t(w);
  const auto& p = t(0, 1);
  // 1/E* = (1-nu1^2)/E1 + (1-nu2^2)/E2 ; 1/G* = (2-nu1)/G1 + (2-nu2)/G2
  const double e_star = 1 / ((1 - 0.04) / 4.8e10 + (1 - 0.0625) / 2.0e10);
  const double g_star = 1 / ((2 - 0.2) / (4.8e10 / 2.4) + (2 - 0.25) / (2.0e10 / 2.5));
  EXPECT_NEAR(p.e_star, e_star, 1e-12 * e_star);
  EXPECT_NEAR(p.g_star, g_star, 1e-12 * g_star);
  EXPECT_EQ(p.friction, 0.3);     // min
  EXPECT_EQ(p.restitution, 0.6);  // min
  EXPECT_NEAR(hertz_restitution(p.zeta), 0.6, 1e-9);
  // Symmetric, and identical materials give E* = E / (2 (1 - nu^2)) (Chung & Ooi test 1 glass).
  EXPECT_EQ(t(1, 0).e_star, p.e_star);
  EXPECT_NEAR(t(0, 0).e_star, 2.5e10, 1.0);
}

TEST(PairTable, LinearSeriesAndOverride) {
  world::World w;
  world::Material a;
  a.law = world::LawKind::kLinear;
  a.kn = 3e6;
  a.ks = 1e6;
  a.restitution = 0.5;
  world::Material b = a;
  b.kn = 6e6;
  b.ks = 2e6;
  w.materials = {a, b};
  {
    const PairTable t(w);
    EXPECT_NEAR(t(0, 1).kn, 2e6, 1e-6);  // 3e6 * 6e6 / 9e6
    EXPECT_NEAR(t(0, 1).ks, 2e6 / 3, 1e-6);
    EXPECT_NEAR(t(0, 1).zeta, linear_damping_ratio(0.5), 1e-15);
    // e = exp(-pi zeta / sqrt(1 - zeta^2)) inverts the closed form.
    const double z = t(0, 1).zeta;
    EXPECT_NEAR(std::exp(-std::numbers::pi * z / std::sqrt(1 - z * z)), 0.5, 1e-12);
  }
  world::InteractionOverride o;
  o.material_a = 1;
  o.material_b = 0;
  o.kn = 5e7;
  o.restitution = 0.8;
  o.rolling_friction = 0.3;
  w.overrides.push_back(o);
  const PairTable t(w);
  for (const auto* p : {&t(0, 1), &t(1, 0)}) {  // both orders
    EXPECT_EQ(p->kn, 5e7);
    EXPECT_NEAR(p->ks, 2e6 / 3, 1e-6);  // not overridden
    EXPECT_EQ(p->restitution, 0.8);
    EXPECT_NEAR(p->zeta, linear_damping_ratio(0.8), 1e-15);
    EXPECT_EQ(p->rolling_friction, 0.3);  // the materials have none: the pair alone rolls hard
    EXPECT_EQ(p->rolling_damping, 0.0);   // not overridden: mixed
  }
  EXPECT_EQ(t(0, 0).kn, 1.5e6);  // other pairs untouched
  EXPECT_EQ(t(0, 0).rolling_friction, 0.0);
}

}  // namespace
}  // namespace fragdem::contact
