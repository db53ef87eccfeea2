// Who carries the shear at a contact held by a displacement-softening bond (seed sec. 6.3.1):
// with bond_type[].contact_shear = "parallel" the contact law's tangential spring and friction
// act beside the bond's shear spring; with "off" the bond alone carries it until it breaks,
// and the contact's spring starts from zero at the break.  Two balls pressed together by an
// overlap delta, ball b spun about z so that its contact point slides along y at a known rate:
// the shear offset is u_s = a omega t exactly (a = R - delta / 2), and the expectations are
// closed forms: k_sl u_s for the bond (elastic), k_t u_s capped at mu k_n delta for the
// contact, the bond's brittle shear failure at F_max^s = k_sl u_s.
#include <gtest/gtest.h>

#include <limits>

#include "bond_harness.hpp"
#include "fragdem/bond/softening_bond.hpp"
#include "fragdem/contact/pair_table.hpp"

using namespace fragdem;

namespace {

constexpr double kR = 1e-3;           // ball radius [m]
constexpr double kOverlap = 2e-6;     // [m]
constexpr double kSlideSpeed = 0.01;  // of b's contact point [m/s]
constexpr double kDt = 1e-7;          // [s]: 1 nm of shear per step

struct ShearRun {
  world::World w;
  std::unique_ptr<engine::Engine> e;
  std::uint32_t a = 0, b = 0;     // stable ids of the fixed ball and the spun one
  double k_sl = 0, fs_max = 0;    // the bond's shear spring [N/m] and peak [N]
  double kn = 0, kt = 0, mu = 0;  // the contact's

  [[nodiscard]] double shear_force() const {
    return -w.particles.f_contact[w.particles.slot_of(b)].y();
  }
  [[nodiscard]] double normal_force() const {
    return w.particles.f_contact[w.particles.slot_of(b)].x();
  }
  [[nodiscard]] double offset() const { return kSlideSpeed * static_cast<double>(w.step) * kDt; }
  void step_to(double u_s) {
    while (offset() < u_s - 0.5 * kSlideSpeed * kDt) e->step();
  }
};

// The bond of make_run, with its contact_shear switch.
world::BondParams table_bond(bool contact_shear) {
  world::BondParams p;
  p.model = world::BondModel::kSoftening;
  p.radius = kR;
  const double area = bond::softening_bond_area(kR, kR);
  p.kn = 2.0 * 36.8e9 * 2.0 * kR;
  p.ks = p.kn / 6.0;
  p.tensile_strength = 3.85e6;
  p.shear_strength = 20.0 * p.tensile_strength;
  p.kn_soft = bond::softening_stiffness(area * p.tensile_strength, p.kn, 80.0 * area);
  p.ks_soft = std::numeric_limits<double>::infinity();
  p.contact_shear = contact_shear;
  return p;
}

ShearRun make_run(bool contact_shear, bool fast_ball = true) {
  ShearRun r;
  verification::BondCase c;
  c.radius = kR;
  c.contact_kn = 2e8;
  c.friction = 0.5;
  r.w.materials.push_back(c.material());
  const double a = kR - 0.5 * kOverlap;  // centre to contact point
  r.a = verification::add_ball(r.w, c, Vec3::Zero(), true);
  // Spin -w about z moves b's contact point (at -a x from its centre) by -a w along y.
  r.b = verification::add_ball(r.w, c, Vec3(2 * kR - kOverlap, 0, 0), true, Vec3::Zero(),
                               Vec3(0, 0, -kSlideSpeed / a));
  // A free ball far away, fast enough to rebuild the neighbour list every ~100 steps: the
  // switch must follow the bonded pair through rebuilds and particle sorts.
  if (fast_ball) verification::add_ball(r.w, c, Vec3(0.5, 0, 0), false, Vec3(10, 0, 0));
  // Seed table 6.2 mortar bond between 1 mm balls, brittle in shear so that it fails at its
  // peak F_max^s = 20 F_max.
  const world::BondParams p = table_bond(contact_shear);
  const double area = bond::softening_bond_area(kR, kR);
  const auto& ps = r.w.particles;
  r.w.bonds.add(r.a, r.b, p, ps.x[ps.slot_of(r.b)] - ps.x[ps.slot_of(r.a)]);
  r.k_sl = p.ks;
  r.fs_max = area * p.shear_strength;
  const contact::PairTable table(r.w);
  r.kn = table(0, 0).kn;
  r.kt = table(0, 0).ks;
  r.mu = table(0, 0).friction;
  r.e = std::make_unique<engine::Engine>(r.w, verification::serial_options(kDt));
  r.e->initialise();
  return r;
}

}  // namespace

TEST(SofteningBondContactShear, ParallelAddsTheSlidingContactToTheBondsShearSpring) {
  auto r = make_run(true);
  const double fn = r.kn * kOverlap;         // the bond carries no compression
  const double u = 0.5 * r.fs_max / r.k_sl;  // the contact's spring has slid long before
  ASSERT_GT(u, 3.0 * r.mu * fn / r.kt);
  r.step_to(u);
  EXPECT_NEAR(r.normal_force(), fn, 1e-9 * fn);
  const double expected = r.k_sl * r.offset() + r.mu * fn;
  EXPECT_NEAR(r.shear_force(), expected, 1e-6 * expected);
  EXPECT_GT(r.e->neighbors().builds, 10);
}

TEST(SofteningBondContactShear, OffLeavesTheShearToTheBondThenTheContactStartsFromZero) {
  auto r = make_run(false);
  const double fn = r.kn * kOverlap;
  const double u_break = r.fs_max / r.k_sl;
  // Intact: the bond's elastic shear spring alone.
  r.step_to(0.5 * u_break);
  EXPECT_NEAR(r.normal_force(), fn, 1e-9 * fn);
  EXPECT_NEAR(r.shear_force(), r.k_sl * r.offset(), 1e-6 * r.k_sl * r.offset());
  // Brittle shear failure at F_max^s: within one step's increment of u_break.
  while (!r.w.bonds.empty()) r.e->step();
  ASSERT_EQ(r.w.bond_breaks.size(), 1u);
  EXPECT_FALSE(r.w.bond_breaks[0].tensile);
  const double u0 = r.offset();
  EXPECT_NEAR(u0, u_break, 2.0 * kSlideSpeed * kDt);
  // Broken: the contact's spring, loaded from the break on, then sliding at mu F_n.
  const double slip = r.mu * fn / r.kt;
  r.step_to(u0 + 0.5 * slip);
  EXPECT_NEAR(r.shear_force(), r.kt * (r.offset() - u0), 0.01 * r.mu * fn);
  r.step_to(u0 + 3.0 * slip);
  EXPECT_NEAR(r.shear_force(), r.mu * fn, 1e-9 * r.mu * fn);
  EXPECT_GT(r.e->neighbors().builds, 10);
}

// A bond replaced between steps by one of the other switch, the bond count unchanged and no
// neighbour-list rebuild to refresh what the engine keeps of the switches: the contact must
// take up the shear at once.  The new bond starts unloaded, the contact's spring from zero.
TEST(SofteningBondContactShear, ABondReplacedBetweenStepsTakesItsOwnSwitch) {
  auto r = make_run(false, /*fast_ball=*/false);
  const double fn = r.kn * kOverlap;
  const double slip = r.mu * fn / r.kt;
  r.step_to(0.1 * r.fs_max / r.k_sl);
  const auto builds = r.e->neighbors().builds;
  const std::uint8_t gone[] = {1};
  r.w.bonds.remove(gone);
  const auto& ps = r.w.particles;
  r.w.bonds.add(r.a, r.b, table_bond(true), ps.x[ps.slot_of(r.b)] - ps.x[ps.slot_of(r.a)]);
  ASSERT_EQ(r.w.bonds.size(), 1u);
  const double u0 = r.offset();
  r.step_to(u0 + 3.0 * slip);
  ASSERT_EQ(r.e->neighbors().builds, builds);
  ASSERT_LT(r.offset() - u0, 0.5 * r.fs_max / r.k_sl);
  const double expected = r.k_sl * (r.offset() - u0) + r.mu * fn;
  EXPECT_NEAR(r.shear_force(), expected, 1e-6 * expected);
}
