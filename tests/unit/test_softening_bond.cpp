// The displacement-softening contact bond (bond/softening_bond.hpp, seed sec. 6.3.1), one bond
// driven by prescribed displacements of ball b (ball a at the origin, at rest).  The
// expectations are the seed's closed forms: the peak F_max = A0 sigma_t (eq. 6.3), the area
// G_f A0 under the curve (eq. 6.9), and the documented unloading rule (secant to the origin).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fragdem/bond/softening_bond.hpp"
#include "fragdem/lab/bond_factory.hpp"
#include "fragdem/world/bond_store.hpp"

namespace fragdem {
namespace {

using bond::detail::V3;

// Seed table 6.2 mortar, balls of R = 1 mm: k_nl = 2 E (R_a + R_b), A0 = pi (2R)^2 / 4.
struct Mortar {
  double r = 1e-3, young = 36.8e9, sigma_t = 3.85e6, gf = 80.0, ratio_k = 6.0, ratio_s = 20.0;
  double area() const { return bond::softening_bond_area(r, r); }
  double kn() const { return 2.0 * young * 2.0 * r; }
  double fmax() const { return area() * sigma_t; }
  double kn_soft() const { return bond::softening_stiffness(fmax(), kn(), gf * area()); }
};

// Drives one bond through a sequence of states: b's centre at (2R + u_n, 0, 0), and a shear
// offset u_s of the contact point along y made by spinning b about z, so that the normal never
// turns (a sliding centre would turn it, and the seed's shear openings reach millimetres).
class Driver {
 public:
  explicit Driver(const Mortar& m) : m_(m) {
    in_.ra = in_.rb = m.r;
    in_.n0 = {1, 0, 0};
    in_.us = {0, 0, 0};
    in_.un0 = 0;
    in_.damage = 0;
    in_.shear_damage = 0;
    in_.kn = m.kn();
    in_.ks = m.kn() / m.ratio_k;
    in_.fn_max = m.fmax();
    in_.fs_max = m.ratio_s * m.fmax();
    in_.kn_soft = m.kn_soft();
    in_.ks_soft = in_.kn_soft / m.ratio_k;
    in_.wa = in_.wb = {0, 0, 0};
  }
  // A bond as the scenario's bond factory makes it (lab/bond_factory.cpp).
  Driver(const Mortar& m, const world::BondParams& p) : Driver(m) {
    const double area = bond::softening_bond_area(m.r, m.r);
    in_.kn = p.kn;
    in_.ks = p.ks;
    in_.fn_max = area * p.tensile_strength;
    in_.fs_max = area * p.shear_strength;
    in_.kn_soft = p.kn_soft;
    in_.ks_soft = p.ks_soft;
  }
  // One step to opening un and shear offset us.
  bond::SofteningBondLaneOut step(double un, double us) {
    const double dt = 1e-6;
    const V3 target{2 * m_.r + un, 0, 0};
    in_.dv = (1.0 / dt) * (target - pos_);
    in_.d = target;
    // The contact point of b sits ab = R + u_n / 2 from b's centre (halfway across the gap);
    // a spin w about z moves it by -ab w dt along y.
    const double ab = m_.r + 0.5 * un;
    in_.wb = {0, 0, -(us - us_) / (ab * dt)};
    const auto o = bond::softening_bond_lane(in_, dt);
    pos_ = target;
    us_ = us;
    in_.n0 = o.n;
    in_.us = o.us;
    in_.un0 = o.un;
    in_.damage = o.damage;
    in_.shear_damage = o.shear_damage;
    dissipated_ += o.broken ? o.released : o.dissipated;
    broken_ = broken_ || o.broken;
    return o;
  }
  double dissipated() const { return dissipated_; }
  bool broken() const { return broken_; }
  double damage() const { return in_.damage; }
  double shear_damage() const { return in_.shear_damage; }

 private:
  Mortar m_;
  bond::SofteningBondLaneIn in_{};
  V3 pos_{2e-3, 0, 0};
  double us_ = 0;
  double dissipated_ = 0;
  bool broken_ = false;
};

TEST(SofteningBond, EquationSixNineMakesTheAreaTheFractureEnergy) {
  const Mortar m;
  const bond::SofteningEnvelope env{m.kn(), m.fmax(), m.kn_soft()};
  // Closed form: the triangle F_max u_f / 2.
  EXPECT_NEAR(0.5 * m.fmax() * env.u_final(), m.gf * m.area(), 1e-9 * m.gf * m.area());
  // And by quadrature of the envelope (independent of the closed form).
  const int n = 200000;
  const double h = env.u_final() / n;
  double area = 0;
  for (int i = 0; i < n; ++i) area += 0.5 * h * (env.force(i * h) + env.force((i + 1) * h));
  EXPECT_NEAR(area, m.gf * m.area(), 1e-4 * m.gf * m.area());
  EXPECT_NEAR(env.force(env.u_peak()), m.fmax(), 1e-9 * m.fmax());
}

// D(u) is defined by (1 - D) k u = force(u).  The bond pass skips the division below half the
// peak (softening_bond.hpp); the shortcut must give the definition's value everywhere: zero
// below the peak opening, the secant's deficit past it, one past u_f, zero in compression.
TEST(SofteningBond, DamageIsTheSecantsDeficitOnBothSidesOfTheShortcut) {
  const Mortar m;
  const bond::SofteningEnvelope normal{m.kn(), m.fmax(), m.kn_soft()};
  const bond::SofteningEnvelope shear{m.kn() / m.ratio_k, m.ratio_s * m.fmax(),
                                      m.kn_soft() / m.ratio_k};
  for (const auto& env : {normal, shear}) {
    const double up = env.u_peak(), uf = env.u_final();
    int past_peak = 0;
    for (double u : {-up, 0.0, 0.25 * up, 0.4999 * up, 0.5 * up, 0.5001 * up, 0.9 * up, up,
                     1.0001 * up, 2 * up, 0.5 * uf, 0.99 * uf, uf, 1.5 * uf}) {
      const double expected = u > 0 ? 1.0 - env.force(u) / (env.k_load * u) : 0.0;
      EXPECT_NEAR(env.damage(u), expected, 1e-12) << "u / u_peak = " << u / up;
      if (u < up) {
        EXPECT_EQ(env.damage(u), 0.0) << "u / u_peak = " << u / up;
      }
      if (u > up) past_peak += env.damage(u) > 0.0;
    }
    EXPECT_EQ(past_peak, 6);               // every opening past the peak is damaged
    EXPECT_EQ(env.damage(1.5 * uf), 1.0);  // what breaks the bond
  }
}

TEST(SofteningBond, TooLittleFractureEnergyHasNoSofteningBranch) {
  const Mortar m;
  const double elastic = m.fmax() * m.fmax() / (2 * m.kn());  // the loading triangle's energy
  EXPECT_LT(bond::softening_stiffness(m.fmax(), m.kn(), 0.99 * elastic), 0.0);
  EXPECT_GT(bond::softening_stiffness(m.fmax(), m.kn(), 1.01 * elastic), 0.0);
}

TEST(SofteningBond, MonotonicPullDissipatesTheFractureEnergyAndPeaksAtFmax) {
  const Mortar m;
  Driver d(m);
  const bond::SofteningEnvelope env{m.kn(), m.fmax(), m.kn_soft()};
  const int steps = 4000;
  const double du = 1.05 * env.u_final() / steps;
  double peak = 0, work = 0, f_prev = 0;
  for (int i = 1; i <= steps && !d.broken(); ++i) {
    const auto o = d.step(i * du, 0);
    const double f = o.broken ? 0.0 : -o.force_b.x;  // tension on b points to a (-x)
    peak = std::max(peak, f);
    work += 0.5 * (f + f_prev) * du;  // work done on the bond by the pulling hand
    f_prev = f;
  }
  ASSERT_TRUE(d.broken());
  EXPECT_NEAR(peak, m.fmax(), 0.005 * m.fmax());
  const double gfa = m.gf * m.area();
  EXPECT_NEAR(d.dissipated(), gfa, 0.005 * gfa) << "booked dissipation";
  EXPECT_NEAR(work, gfa, 0.005 * gfa) << "work of the force-opening curve";
}

TEST(SofteningBond, UnloadingInTheSofteningBranchFollowsTheSecantAndKeepsTheDamage) {
  const Mortar m;
  Driver d(m);
  const bond::SofteningEnvelope env{m.kn(), m.fmax(), m.kn_soft()};
  const double u1 = env.u_peak() + 0.4 * (env.u_final() - env.u_peak());
  const int steps = 2000;
  for (int i = 1; i <= steps; ++i) d.step(u1 * i / steps, 0);
  const double d1 = d.damage();
  EXPECT_NEAR(d1, 1.0 - env.force(u1) / (m.kn() * u1), 1e-9);
  // Unload to half the opening: the force is the secant's, the damage stays.
  const double u2 = 0.5 * u1;
  bond::SofteningBondLaneOut o{};
  for (int i = 1; i <= steps; ++i) o = d.step(u1 + (u2 - u1) * i / steps, 0);
  EXPECT_NEAR(-o.force_b.x, (1.0 - d1) * m.kn() * u2, 1e-6 * m.fmax());
  EXPECT_DOUBLE_EQ(d.damage(), d1);
  // Closing the gap entirely leaves no bond force (compression is the contact law's).
  o = d.step(-1e-7, 0);
  EXPECT_EQ(o.force_b.x, 0.0);
  // Reloading back to u1 meets the envelope where it left it, then follows it.
  for (int i = 1; i <= steps; ++i) o = d.step(u2 + (u1 - u2) * i / steps, 0);
  EXPECT_NEAR(-o.force_b.x, env.force(u1), 1e-6 * m.fmax());
  const double u3 = u1 + 0.2 * (env.u_final() - env.u_peak());
  for (int i = 1; i <= steps; ++i) o = d.step(u1 + (u3 - u1) * i / steps, 0);
  EXPECT_NEAR(-o.force_b.x, env.force(u3), 1e-6 * m.fmax());
}

TEST(SofteningBond, ShearBranchHasTheSameShapeScaledByTheRatios) {
  const Mortar m;
  Driver d(m);
  const double ks = m.kn() / m.ratio_k, fs_max = m.ratio_s * m.fmax();
  // Same shape: u_f / u_p equal in both modes, so the shear envelope is the normal one scaled.
  const bond::SofteningEnvelope normal{m.kn(), m.fmax(), m.kn_soft()};
  const double us_peak = fs_max / ks, us_final = us_peak * normal.u_final() / normal.u_peak();
  const int steps = 6000;
  const double du = 1.05 * us_final / steps;
  double peak = 0, work = 0, f_prev = 0;
  // Shear at zero opening (the normal part stays out).
  for (int i = 1; i <= steps && !d.broken(); ++i) {
    const auto o = d.step(0, i * du);
    const double f = o.broken ? 0.0 : -o.force_b.y;
    if (i == 10) {
      EXPECT_NEAR(f / (i * du), ks, 1e-6 * ks) << "initial shear stiffness k_nl / ratio";
    }
    peak = std::max(peak, f);
    work += 0.5 * (f + f_prev) * du;
    f_prev = f;
  }
  ASSERT_TRUE(d.broken());
  EXPECT_NEAR(peak, fs_max, 0.005 * fs_max);
  const double area = 0.5 * fs_max * us_final;
  EXPECT_NEAR(work, area, 0.005 * area);
  EXPECT_NEAR(d.dissipated(), area, 0.005 * area);
}

TEST(SofteningBond, EachModeKeepsItsOwnDamageUntilTheBondFails) {
  const Mortar m;
  Driver d(m);
  const bond::SofteningEnvelope env{m.kn(), m.fmax(), m.kn_soft()};
  const double u1 = env.u_peak() + 0.5 * (env.u_final() - env.u_peak());
  for (int i = 1; i <= 1000; ++i) d.step(u1 * i / 1000, 0);
  const double damage = d.damage();
  ASSERT_GT(damage, 0.5);
  EXPECT_EQ(d.shear_damage(), 0.0);
  // Unload in tension to zero opening, then shear a little: the shear spring is intact (seed
  // sec. 6.3.1: shear does not take part in the breakage), the normal damage stays.
  for (int i = 1; i <= 1000; ++i) d.step(u1 * (1.0 - i / 1000.0), 0);
  const double s = 1e-8;
  const auto o = d.step(0, s);
  EXPECT_NEAR(-o.force_b.y / s, m.kn() / m.ratio_k, 1e-6 * m.kn());
  EXPECT_DOUBLE_EQ(d.damage(), damage);
  // Pulled on past u_f while sheared: the bond fails in tension and carries nothing in shear.
  bond::SofteningBondLaneOut last{};
  for (int i = 1; i <= 1000 && !d.broken(); ++i) last = d.step(1.01 * env.u_final() * i / 1000, s);
  ASSERT_TRUE(d.broken());
  EXPECT_TRUE(last.tensile);
  EXPECT_NEAR(std::hypot(last.force_b.x, last.force_b.y), 0.0, 0.0);
}

TEST(SofteningBond, RigidRotationOfThePairLeavesTheShearDisplacementUnchanged) {
  bond::SofteningBondLaneIn in{};
  const Mortar mm;
  in.ra = in.rb = mm.r;
  in.kn = mm.kn();
  in.ks = mm.kn() / 6;
  in.fn_max = mm.fmax();
  in.fs_max = 20 * mm.fmax();
  in.kn_soft = mm.kn_soft();
  in.ks_soft = in.kn_soft / 6;
  // The pair spins about z at omega: b's centre moves on the circle, both balls spin alike.
  const double omega = 50.0, dt = 1e-6, dist = 2 * mm.r;
  in.n0 = {1, 0, 0};
  in.us = {0, 1e-7, 0};
  double angle = 0;
  for (int i = 0; i < 1000; ++i) {
    const double a1 = angle + omega * dt;
    in.d = {dist * std::cos(a1), dist * std::sin(a1), 0};
    const double am = angle + 0.5 * omega * dt;  // mid-step velocity of b relative to a
    in.dv = {-dist * omega * std::sin(am), dist * omega * std::cos(am), 0};
    in.wa = in.wb = {0, 0, omega};
    const auto o = bond::softening_bond_lane(in, dt);
    in.n0 = o.n;
    in.us = o.us;
    angle = a1;
  }
  // The stored displacement turned with the pair and kept its length.
  const double len = std::sqrt(bond::detail::dot(in.us, in.us));
  EXPECT_NEAR(len, 1e-7, 1e-12);
  EXPECT_NEAR(in.us.x, -1e-7 * std::sin(angle), 1e-11);
  EXPECT_NEAR(in.us.y, 1e-7 * std::cos(angle), 1e-11);
}

// Shears a factory-made bond at zero opening until it fails; returns the peak shear force
// and the work done on it.
struct ShearPull {
  double peak = 0, work = 0;
  bool broken = false;
};
ShearPull pull_in_shear(const Mortar& m, const world::BondParams& p, double us_final) {
  Driver d(m, p);
  ShearPull r;
  const int steps = 6000;
  const double du = 1.05 * us_final / steps;
  double f_prev = 0;
  for (int i = 1; i <= steps && !d.broken(); ++i) {
    const auto o = d.step(0, i * du);
    const double f = o.broken ? 0.0 : -o.force_b.y;
    r.peak = std::max(r.peak, f);
    r.work += 0.5 * (f + f_prev) * du;
    f_prev = f;
  }
  r.broken = d.broken();
  return r;
}

io::BondTypeConfig mortar_type(const Mortar& m, io::ShearSoftening mode, double ratio_k,
                               double ratio_s) {
  io::BondTypeConfig t;
  t.name = "mortar";
  t.model = world::BondModel::kSoftening;
  t.young = m.young;
  t.tensile_strength = m.sigma_t;
  t.fracture_energy = m.gf;
  t.stiffness_ratio = ratio_k;
  t.strength_ratio = ratio_s;
  t.shear_softening = mode;
  return t;
}

TEST(SofteningBond, ShearBranchWithTheFractureEnergyHoldsGfA0) {
  // shear_softening = "energy" with ratios that leave room for a branch (k_nl / k_sl = 1.2,
  // tau / sigma_t = 2: the elastic shear triangle holds 4.8 times the normal one, ~1 % of G_f A0).
  const Mortar m;
  lab::BondFactory f(mortar_type(m, io::ShearSoftening::kEnergy, 1.2, 2.0), 0, 1);
  const auto p = f.make(m.r, m.r);
  const double area = m.area(), fs_max = 2.0 * m.fmax();
  ASSERT_GT(p.ks_soft, 0.0);
  ASSERT_TRUE(std::isfinite(p.ks_soft));
  // The branch ends where the triangle's area is G_f A0: u_f = 2 G_f A0 / F_max^s.
  const double us_final = 2.0 * m.gf * area / fs_max;
  const auto r = pull_in_shear(m, p, us_final);
  ASSERT_TRUE(r.broken);
  EXPECT_NEAR(r.peak, fs_max, 0.005 * fs_max);
  EXPECT_NEAR(r.work, m.gf * area, 0.005 * m.gf * area);
  // The normal branch is the same as with the default shear shape.
  lab::BondFactory shape(mortar_type(m, io::ShearSoftening::kShape, 1.2, 2.0), 0, 1);
  EXPECT_DOUBLE_EQ(shape.make(m.r, m.r).kn_soft, p.kn_soft);
}

TEST(SofteningBond, ShearBranchTooSmallForTheFractureEnergyIsBrittle) {
  // Table 6.2's ratios: the elastic shear triangle, (20 F_max)^2 / (2 k_nl / 6), holds 2,400
  // times the normal one, more than G_f A0 (~380 times): "energy" leaves no softening branch,
  // and the bond fails at F_max^s having taken only the elastic work, as "brittle" does.
  const Mortar m;
  const double fs_max = 20.0 * m.fmax(), ks = m.kn() / 6.0, elastic = fs_max * fs_max / (2.0 * ks);
  ASSERT_GT(elastic, m.gf * m.area());
  for (const auto mode : {io::ShearSoftening::kEnergy, io::ShearSoftening::kBrittle}) {
    lab::BondFactory f(mortar_type(m, mode, 6.0, 20.0), 0, 1);
    const auto p = f.make(m.r, m.r);
    EXPECT_TRUE(std::isinf(p.ks_soft));
    const auto r = pull_in_shear(m, p, fs_max / ks);
    ASSERT_TRUE(r.broken);
    EXPECT_NEAR(r.peak, fs_max, 0.005 * fs_max);
    EXPECT_NEAR(r.work, elastic, 0.005 * elastic);
  }
}

}  // namespace
}  // namespace fragdem

namespace fragdem {
namespace {

TEST(SofteningBond, ContactShearChoiceTravelsFromTheBondTypeToTheStoredBond) {
  // bond_type[].contact_shear = "off" must reach every bond the factory makes, survive the
  // store's copy (the concrete re-typing) and its removal of other bonds (breakage), because
  // the engine reads it per bond (engine/bond_shear_mask.cpp).
  const Mortar m;
  for (const bool on : {true, false}) {
    auto t = mortar_type(m, io::ShearSoftening::kShape, 6.0, 20.0);
    t.contact_shear = on;
    lab::BondFactory f(t, 0, 1);
    world::BondStore store;
    const auto p = f.make(m.r, m.r);
    EXPECT_EQ(p.contact_shear, on);
    auto q = p;
    q.contact_shear = !on;
    store.add(0, 1, q, Vec3(2 * m.r, 0, 0));
    store.add(1, 2, p, Vec3(2 * m.r, 0, 0));
    const std::uint8_t drop_first[] = {1, 0};
    store.remove(drop_first);
    ASSERT_EQ(store.size(), 1u);
    EXPECT_EQ(store.params(0).contact_shear, on);
    world::BondStore copy;
    copy.add_copy(store, 0, 5, 6, Vec3(2 * m.r, 0, 0));
    EXPECT_EQ(copy.contact_shear[0] != 0, on);
  }
}

}  // namespace
}  // namespace fragdem
