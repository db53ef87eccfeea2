// The parallel bond against the two-ball analytic solutions of REFERENCES.md sec. 3 (derived
// from Potyondy & Cundall 2004 eqs. 6-8; seed eqs. 3.6-3.7): axial, bending and twisting
// stiffness k_n A, k_n I, k_s J, and the loads at which the bond fails, sigma_c A in tension and
// sigma_c I / R in bending.  The motions are imposed (both balls fixed, velocities given), so
// the relative displacement and rotation are known exactly at every step.
#include <gtest/gtest.h>

#include "bond_harness.hpp"

using namespace fragdem;
using verification::BondCase;

namespace {

struct PairRun {
  world::World w;
  std::unique_ptr<engine::Engine> e;
};

// Balls A at the origin and B at 2R along x, both with imposed velocities and spins.
PairRun make_pair(const BondCase& c, const Vec3& va, const Vec3& wa, const Vec3& vb, const Vec3& wb,
                  double dt) {
  PairRun r;
  r.w.materials.push_back(c.material());
  const auto a = verification::add_ball(r.w, c, Vec3::Zero(), true, va, wa);
  const auto b = verification::add_ball(r.w, c, Vec3(2 * c.radius, 0, 0), true, vb, wb);
  verification::bond(r.w, c, a, b);
  r.e = std::make_unique<engine::Engine>(r.w, verification::serial_options(dt));
  r.e->initialise();
  return r;
}

}  // namespace

TEST(ParallelBond, AxialStiffnessAndTensileFailure) {
  BondCase c;
  const double v = 0.01, dt = 2e-7;  // [m/s], [s]: 1e4 increments to failure
  auto r = make_pair(c, Vec3::Zero(), Vec3::Zero(), Vec3(v, 0, 0), Vec3::Zero(), dt);
  const double expected_k = c.bond.kn * c.area();                    // 1.5708e7 N/m
  const double expected_break = c.bond.tensile_strength * c.area();  // 314.16 N
  double last_force = 0;
  long long steps = 0;
  while (r.w.bonds.size() == 1 && steps < 100000) {
    last_force = -r.w.particles.f_contact[r.w.particles.slot_of(1)].x();  // tension pulls B back
    r.e->step();
    ++steps;
    if (steps == 2000) {
      const double stretch =
          (r.w.particles.x[r.w.particles.slot_of(1)] - r.w.particles.x[r.w.particles.slot_of(0)])
              .norm() -
          2 * c.radius;
      const double force = -r.w.particles.f_contact[r.w.particles.slot_of(1)].x();
      EXPECT_NEAR(force / stretch, expected_k, 0.005 * expected_k);
    }
  }
  ASSERT_EQ(r.w.bonds.size(), 0u) << "the bond never failed";
  ASSERT_EQ(r.w.bond_breaks.size(), 1u);
  const double increment = expected_k * v * dt;
  EXPECT_NEAR(last_force, expected_break, 0.005 * expected_break + increment);
  EXPECT_TRUE(r.w.bond_breaks[0].tensile);
  // The break log holds the energy F^2 / (2 k) stored at failure.
  const double stored = expected_break * expected_break / (2 * expected_k);
  EXPECT_NEAR(r.w.bond_breaks[0].energy, stored, 0.01 * stored);
  // After failure nothing pulls: the balls have separated, and the contact law is inactive.
  r.e->step();
  EXPECT_EQ(r.w.particles.f_contact[r.w.particles.slot_of(1)].norm(), 0.0);
}

TEST(ParallelBond, CompressionNeverBreaksAndAddsToTheContact) {
  BondCase c;
  const double v = 0.01, dt = 2e-7;
  auto r = make_pair(c, Vec3::Zero(), Vec3::Zero(), Vec3(-v, 0, 0), Vec3::Zero(), dt);
  for (int s = 0; s < 20000; ++s)
    r.e->step();  // 4e-5 m of overlap: twice the tensile failure strain
  EXPECT_EQ(r.w.bonds.size(), 1u);
  const double overlap = 2 * c.radius - (r.w.particles.x[1] - r.w.particles.x[0]).norm();
  // Bond and contact springs act in parallel; the contact pair stiffness is kn/2 (series rule).
  const double expected = (c.bond.kn * c.area() + 0.5 * c.contact_kn) * overlap;
  EXPECT_NEAR(r.w.particles.f_contact[1].x(), expected, 0.005 * expected);
}

TEST(ParallelBond, BendingStiffnessAndFailureMoment) {
  BondCase c;
  // Opposite spins about z: a pure relative rotation 2 w about an axis in the contact plane,
  // with no relative displacement at the contact point.
  const double omega = 0.5, dt = 2e-7;  // [rad/s]
  auto r = make_pair(c, Vec3::Zero(), Vec3(0, 0, -omega), Vec3::Zero(), Vec3(0, 0, omega), dt);
  const double k_bend = c.bond.kn * c.inertia();                                 // 3.927 N m/rad
  const double m_break = c.bond.tensile_strength * c.inertia() / c.bond.radius;  // 0.07854 N m
  double last_moment = 0;
  long long steps = 0;
  while (r.w.bonds.size() == 1 && steps < 1000000) {
    last_moment = r.w.bonds.ms[0].norm();
    r.e->step();
    ++steps;
    if (steps == 5000) {
      const double theta = 2 * omega * dt * steps;
      EXPECT_NEAR(r.w.bonds.ms[0].z() / -theta, k_bend, 0.005 * k_bend);
      EXPECT_LT(r.w.bonds.fs[0].norm(), 1e-9) << "pure bending must not load the bond in shear";
    }
  }
  ASSERT_EQ(r.w.bonds.size(), 0u);
  EXPECT_NEAR(last_moment, m_break, 0.005 * m_break + k_bend * 2 * omega * dt);
  EXPECT_TRUE(r.w.bond_breaks[0].tensile);
}

TEST(ParallelBond, TwistingStiffnessAndShearFailure) {
  BondCase c;
  const double omega = 0.5, dt = 2e-7;
  auto r = make_pair(c, Vec3::Zero(), Vec3(-omega, 0, 0), Vec3::Zero(), Vec3(omega, 0, 0), dt);
  const double k_twist = c.bond.ks * c.polar();                              // 3.1416 N m/rad
  const double t_break = c.bond.shear_strength * c.polar() / c.bond.radius;  // 0.15708 N m
  double last = 0;
  long long steps = 0;
  while (r.w.bonds.size() == 1 && steps < 1000000) {
    last = std::abs(r.w.bonds.mn[0]);
    r.e->step();
    ++steps;
    if (steps == 5000) {
      const double theta = 2 * omega * dt * steps;
      EXPECT_NEAR(-r.w.bonds.mn[0] / theta, k_twist, 0.005 * k_twist);
      // The torque on B is the twisting moment about the axis.
      EXPECT_NEAR(r.w.particles.torque[1].x(), r.w.bonds.mn[0], 1e-12);
    }
  }
  ASSERT_EQ(r.w.bonds.size(), 0u);
  EXPECT_NEAR(last, t_break, 0.005 * t_break + k_twist * 2 * omega * dt);
  EXPECT_FALSE(r.w.bond_breaks[0].tensile) << "twist fails the bond in shear";
}

TEST(ParallelBond, RigidRotationOfABondedPairLeavesItUnloaded) {
  // A free bonded pair spinning about z: the bond must follow the pair's frame (rotation of the
  // stored shear force and moment), so no force builds up and the kinetic energy is conserved.
  BondCase c;
  world::World w;
  w.materials.push_back(c.material());
  const double omega = 20.0;  // [rad/s]
  const auto a = verification::add_ball(w, c, Vec3(-c.radius, 0, 0), false,
                                        Vec3(0, -omega * c.radius, 0), Vec3(0, 0, omega));
  const auto b = verification::add_ball(w, c, Vec3(c.radius, 0, 0), false,
                                        Vec3(0, omega * c.radius, 0), Vec3(0, 0, omega));
  verification::bond(w, c, a, b);
  engine::Engine e(w, verification::serial_options(2e-7));
  e.initialise();
  const double k0 = e.energy().kinetic();
  for (int s = 0; s < 200000; ++s) e.step();  // a quarter turn and more: 0.8 rad
  EXPECT_EQ(w.bonds.size(), 1u);
  const double turned = std::atan2(w.particles.x[1].y() - w.particles.x[0].y(),
                                   w.particles.x[1].x() - w.particles.x[0].x());
  EXPECT_NEAR(std::abs(turned), omega * 200000 * 2e-7, 0.01);
  // Centripetal stretch F = m w^2 R is the only load; it is tiny next to the strength.
  const double centripetal = c.mass() * omega * omega * c.radius;
  EXPECT_LT(std::abs(w.bonds.fn[0]), 2.05 * centripetal);
  EXPECT_LT(w.bonds.fs[0].norm(), 1e-3 * centripetal + 1e-12);
  EXPECT_NEAR(e.energy().kinetic(), k0, 1e-6 * k0);
}
