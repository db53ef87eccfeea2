// Energy ledger closure: residual = boundary_work + gravity_work + initial
//                                  - (kinetic + strain + dissipated)   (engine/energy_ledger.hpp)
// must stay small at every step, relative to the energy exchanged in the collision.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "verification/contact_harness.hpp"

namespace fragdem::verification {
namespace {

// Elastic (e = 1) Hertz head-on collision of two glass spheres (Chung & Ooi test 1).  Velocity
// Verlet conserves a shadow energy; the true energy oscillates by ~(omega dt)^2/4 of the
// exchanged energy, omega^2 = S_n/m* with S_n the peak tangent stiffness (omega t_c ~ 4.0):
// 2.5e-5 at dt = t_c/400, inside the 1e-4 bound.
TEST(EnergyLedger, ElasticHertzCollisionClosesEveryStep) {
  const double t_c = 4.0339e-5, v = 10.0, R = 0.01, rho = 2800;
  const double dt = t_c / 400;
  const double gap = 0.3 * 2 * v * dt;
  Body a{R, Vec3(-R - gap / 2, 0, 0), Vec3(v, 0, 0), Vec3::Zero(), 0, rho};
  Body b{R, Vec3(R + gap / 2, 0, 0), Vec3(-v, 0, 0), Vec3::Zero(), 0, rho};
  auto h =
      ContactHarness::sphere_sphere({hertz_material("glass", 4.8e10, 0.2, rho, 0.35, 1.0)}, a, b);
  double peak_strain = 0, worst = 0;
  h.on_step = [&](engine::Engine& e) {
    peak_strain = std::max(peak_strain, e.energy().strain);
    worst = std::max(worst, std::abs(e.energy().residual()));
  };
  const auto r = h.run(dt);
  const double ke0 = 2 * 0.5 * sphere_mass(R, rho) * v * v;
  EXPECT_NEAR(r.initial_energy, ke0, 1e-12 * ke0);
  std::printf(
      "[energy] elastic: max |residual| / KE0 = %.2e (peak strain / KE0 = %.4f), final %.2e\n",
      worst / ke0, peak_strain / ke0, std::abs(r.ledger.residual()) / ke0);
  EXPECT_GT(peak_strain, 0.99 * ke0);  // the energy really passed through the contact
  EXPECT_LT(worst, 1e-4 * ke0);
  EXPECT_LT(r.ledger.dissipated(), 1e-12 * ke0);
}

// Damped, frictional oblique sphere-wall impacts (Al oxide, R = 2.5 mm, 3.9 m/s, e = 0.5,
// mu = 0.3), in gross sliding (60 deg) and micro-slip (15 deg).  The total-form tangential
// spring F_t = -k_t(delta) s is not path independent: when k_t changes at fixed s,
// 0.5 s^2 dk_t appears in the stored energy without work (REFERENCES section 2; the LIGGGHTS
// audit measured up to 0.75 % KE0 created).  The ledger books it as spring_stiffening; here
// it is computed independently from the engine's spring s and k_t = 8 G* a(delta) from the
// geometry.  Checks: that term agrees with the independent one to 1 %, and with it the
// residual stays below 1e-3 KE0 at every step (dashpots booked per half-kick, exact slip).
TEST(EnergyLedger, DampedFrictionalImpactResidual) {
  const double R = 0.0025, rho = 4000, V = 3.9, E = 3.8e11, nu = 0.23;
  const double g_star = E / (2 * (1 + nu)) / (2 - nu);  // rigid wall
  for (double theta : {60.0, 15.0}) {
    const double th = theta * std::numbers::pi / 180;
    const double v_n = V * std::cos(th), v_t = V * std::sin(th);
    const double dt = 6.1045e-6 / 400;
    Body a{
        R,  Vec3(0, 0, R + ContactHarness::wall_gap(v_n, dt)), Vec3(v_t, 0, -v_n), Vec3::Zero(), 0,
        rho};
    auto h = ContactHarness::sphere_wall(
        {hertz_material("Al oxide", E, nu, rho, 0.3, 0.5), rigid_material()}, a, 1);
    double phantom = 0, kt_prev = 0, s2_prev = 0, booked = 0;
    h.on_step = [&](engine::Engine& e) {
      const auto& p = e.world().particles;
      const double overlap = p.radius[0] - p.x[0].z();
      const double kt = overlap > 0 ? 8 * g_star * std::sqrt(R * overlap) : 0.0;
      if (overlap > 0) phantom += 0.5 * s2_prev * (kt - kt_prev);
      const auto& wp = e.neighbors().wall_pairs;
      s2_prev = wp.size() ? wp.history.shear(0).squaredNorm() : 0.0;
      kt_prev = kt;
      booked = e.energy().spring_stiffening;
    };
    const auto r = h.run(dt);
    ASSERT_TRUE(r.separated);
    const double ke0 = r.initial_energy;
    const auto& l = r.ledger;
    std::printf(
        "[energy] theta %.0f: lost %.4f KE0 (viscous %.4f, friction %.4f); max |residual| %.2e KE0,"
        " k_t stiffening energy %.3e KE0 (booked %.3e KE0)\n",
        theta, (ke0 - l.kinetic()) / ke0, l.viscous / ke0, l.friction / ke0,
        r.max_abs_residual / ke0, phantom / ke0, booked / ke0);
    EXPECT_GT(l.viscous, 0.1 * ke0);  // both mechanisms were active
    EXPECT_GT(l.friction, 0.0);
    EXPECT_GT(phantom, 1e-3 * ke0);  // the term matters at this level
    EXPECT_NEAR(booked, phantom, 1e-2 * phantom) << theta;
    EXPECT_LT(r.max_abs_residual, 1e-3 * ke0) << theta;
  }
}

}  // namespace
}  // namespace fragdem::verification
