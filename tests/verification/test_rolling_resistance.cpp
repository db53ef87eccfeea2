// Rolling resistance (contact/rolling_resistance.hpp: Ai, Chen, Rotter & Ooi 2011, type C)
// against its analytic consequences:
//  - a sphere rolling on a plane decelerates at a = 5 mu_r g / 7 (M = mu_r R F_n against
//    I + m R^2 = 7/5 m R^2): it stops after t = v0 / a and d = v0^2 / (2 a);
//  - the rolling moment never exceeds mu_r R* F_n;
//  - a sphere on a slope stays at rest while tan(angle) <= mu_r, and rolls away above it;
//  - the energy ledger closes with the rolling spring and its slip booked.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "contact_harness.hpp"
#include "fragdem/contact/rolling_resistance.hpp"
#include "fragdem/engine/engine.hpp"

using namespace fragdem;
using fragdem::verification::hertz_material;
using fragdem::verification::rigid_material;

namespace rolling_test {

constexpr double kSphereRadius = 5e-3;  // [m]
constexpr double kSphereYoung = 1e7, kSpherePoisson = 0.25, kSphereDensity = 2500;
constexpr double kGravity = 9.81;

struct RollingWorld {
  world::World world;
  double mass = 0;
};

// One sphere resting on the plane z = 0 at its static overlap under gravity `g`, with
// velocity v and spin w.
RollingWorld sphere_on_plane(double mu_r, double tilt, const Vec3& v, const Vec3& w,
                             double restitution = 0.5) {
  RollingWorld r;
  auto sphere =
      hertz_material("sphere", kSphereYoung, kSpherePoisson, kSphereDensity, 0.5, restitution);
  sphere.rolling_friction = mu_r;
  auto plane = rigid_material();
  plane.rolling_friction = 1e6;  // the sphere's mu_r governs (min)
  r.world.materials = {sphere, plane};
  r.world.gravity = kGravity * Vec3(std::sin(tilt), 0, -std::cos(tilt));
  r.mass = verification::sphere_mass(kSphereRadius, kSphereDensity);
  // Static Hertz overlap: (4/3) E* sqrt(R) delta^(3/2) = m g cos(tilt), E* = E / (1 - nu^2).
  const double e_star = kSphereYoung / (1 - kSpherePoisson * kSpherePoisson);
  const double delta = std::pow(
      3 * r.mass * kGravity * std::cos(tilt) / (4 * e_star * std::sqrt(kSphereRadius)), 2.0 / 3.0);
  world::ParticleInit p;
  p.radius = kSphereRadius;
  p.position = Vec3(0, 0, kSphereRadius - delta);
  p.velocity = v;
  p.angular_velocity = w;
  p.density = kSphereDensity;
  r.world.particles.add(p);
  world::Wall floor;
  floor.name = "floor";
  floor.shape = world::WallShape::kPlane;
  floor.normal = Vec3(0, 0, 1);
  floor.material = 1;
  r.world.walls.push_back(floor);
  return r;
}

engine::EngineOptions options() {
  engine::EngineOptions o;
  o.dt_safety = 0.1;
  return o;
}

}  // namespace rolling_test

using namespace rolling_test;

TEST(RollingResistance, RollingSphereStopsAfterTheAnalyticDistanceAndTime) {
  const double mu_r = 0.1, v0 = 0.1;
  // Rolling without slip: the contact point at -R z is at rest, v = w x (R z).
  auto r = sphere_on_plane(mu_r, 0, Vec3(v0, 0, 0), Vec3(0, v0 / kSphereRadius, 0));
  engine::Engine e(r.world, options());
  e.initialise();
  const double a = 5.0 * mu_r * kGravity / 7.0;
  const double t_expected = v0 / a, d_expected = v0 * v0 / (2 * a);
  const auto& p = r.world.particles;
  double t_stop = -1, d_stop = 0, worst_slip = 0, worst_residual = 0;
  while (r.world.time < 2 * t_expected) {
    const double vx_before = p.v[0].x();
    e.step();
    // The contact point stays at rest: the tangential force keeps the sphere rolling.
    worst_slip = std::max(worst_slip, std::abs(p.v[0].x() - kSphereRadius * p.w[0].y()));
    worst_residual = std::max(worst_residual, std::abs(e.energy().residual()));
    if (vx_before > 0 && p.v[0].x() <= 0) {
      // Interpolated to the instant v_x = 0.
      const double s = vx_before / (vx_before - p.v[0].x());
      t_stop = r.world.time - (1 - s) * e.dt();
      d_stop = p.x[0].x();
      break;
    }
  }
  ASSERT_GT(t_stop, 0) << "the sphere did not stop";
  EXPECT_NEAR(t_stop, t_expected, 0.01 * t_expected);
  EXPECT_NEAR(d_stop, d_expected, 0.01 * d_expected);
  EXPECT_LT(worst_slip, 0.01 * v0);
  // The kinetic energy went into the rolling limit, and the ledger accounts for all of it.
  const double ke0 = 0.7 * r.mass * v0 * v0;  // (m + I / R^2) v0^2 / 2
  EXPECT_NEAR(e.energy().rolling, ke0, 0.02 * ke0);
  EXPECT_LT(worst_residual, 1e-3 * ke0);
}

TEST(RollingResistance, FreeRollingWithoutTheModelKeepsItsSpeed) {
  // The same sphere with mu_r = 0 (NoRolling) rolls on: the deceleration above is the model's.
  const double v0 = 0.1;
  auto r = sphere_on_plane(0.0, 0, Vec3(v0, 0, 0), Vec3(0, v0 / kSphereRadius, 0));
  engine::Engine e(r.world, options());
  e.initialise();
  while (r.world.time < 0.1) e.step();
  EXPECT_NEAR(r.world.particles.v[0].x(), v0, 1e-3 * v0);
}

TEST(RollingResistance, MomentNeverExceedsTheLimit) {
  // The sub-model alone, driven by random relative spins, normals and normal forces.
  contact::PairParams pp;
  pp.rolling_friction = 0.3;
  pp.rolling_damping = 0.4;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  double history[3] = {0, 0, 0};
  Vec3 n(0, 0, 1);
  double worst = 0;
  int at_limit = 0;
  for (int step = 0; step < 20000; ++step) {
    n = (n + 0.01 * Vec3(u(rng), u(rng), u(rng))).normalized();
    const double fn = 1.0 + 0.5 * u(rng), r_eff = 1e-3;
    const contact::RollingInput in{
        n, 50 * Vec3(u(rng), u(rng), u(rng)), 1e-5, fn, r_eff, 1e5, 1e5, 1e-9};
    const auto m = contact::ElasticPlasticRolling::moment(pp, history, in);
    const double limit = pp.rolling_friction * r_eff * fn;
    worst = std::max(worst, m.moment.norm() / limit);
    at_limit += m.moment.norm() > 0.999 * limit;
    EXPECT_NEAR(m.moment.dot(n), 0.0, 1e-12 * limit);  // no twisting moment
  }
  EXPECT_LE(worst, 1.0 + 1e-12);
  EXPECT_GT(at_limit, 100);  // the limit was reached: the bound was tested
}

TEST(RollingResistance, SphereOnASlopeRestsBelowTheRollingAngleAndRollsAbove) {
  const double mu_r = 0.1;
  struct Motion {
    double travel, speed, acceleration;  // at 0.2 s; the mean acceleration over 0.1-0.2 s
  };
  auto release = [&](double tan_angle) {
    // Released from rest; the rolling dashpot damps the spring's first swing, which would
    // otherwise overshoot the limit below the rolling angle.
    auto r = sphere_on_plane(mu_r, std::atan(tan_angle), Vec3::Zero(), Vec3::Zero());
    r.world.materials[0].rolling_damping = 0.5;
    engine::Engine e(r.world, options());
    e.initialise();
    const auto& p = r.world.particles;
    double t_mid = 0, v_mid = 0;
    while (r.world.time < 0.2) {
      e.step();
      if (t_mid == 0 && r.world.time >= 0.1) t_mid = r.world.time, v_mid = p.v[0].x();
    }
    return Motion{std::abs(p.x[0].x()), std::abs(p.v[0].x()),
                  (p.v[0].x() - v_mid) / (r.world.time - t_mid)};
  };
  // At rest: the rolling spring's elastic turn only, mu_r R F_n / k_r ~ 3e-3 rad times R.
  for (double below : {0.5 * mu_r, 0.9 * mu_r}) {
    const auto m = release(below);
    EXPECT_LT(m.travel, 1e-2 * kSphereRadius) << below;
    EXPECT_LT(m.speed, 1e-6) << below;
  }
  // Above the rolling angle it rolls down at a = 5 g (sin - mu_r cos) / 7, and without the
  // model (mu_r -> 0) it would at 5 g sin / 7.
  const double tan_above = 2 * mu_r, angle = std::atan(tan_above);
  const double expected = 5.0 * kGravity * (std::sin(angle) - mu_r * std::cos(angle)) / 7.0;
  EXPECT_NEAR(release(tan_above).acceleration, expected, 0.01 * expected);
}

namespace rolling_test {

// A column of spheres released on a frictional floor slumps into a heap; its angle is the
// height over the radius within which 90 % of the spheres lie.
double heap_angle(double mu_r) {
  world::World w;
  world::Material grain;
  grain.name = "grain";
  grain.law = world::LawKind::kLinear;
  grain.kn = 2e4;
  grain.ks = 2e4;
  grain.density = kSphereDensity;
  grain.friction = 0.5;
  grain.restitution = 0.2;
  grain.rolling_friction = mu_r;
  grain.rolling_damping = 0.3;
  w.materials = {grain};
  w.gravity = Vec3(0, 0, -kGravity);
  const double r = 1e-3;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-0.05 * r, 0.05 * r);
  for (int k = 0; k < 16; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) {
        world::ParticleInit p;
        p.radius = r;
        p.position = Vec3((i - 1.5) * 2.05 * r + jitter(rng), (j - 1.5) * 2.05 * r + jitter(rng),
                          r * (1.02 + 2.05 * k));
        p.density = kSphereDensity;
        w.particles.add(p);
      }
  world::Wall floor;
  floor.name = "floor";
  floor.shape = world::WallShape::kPlane;
  floor.normal = Vec3(0, 0, 1);
  floor.material = 0;
  w.walls.push_back(floor);
  engine::EngineOptions o;
  o.dt_safety = 0.2;
  o.domain_margin = 100;  // without rolling resistance a sphere may roll on along the floor
  engine::Engine e(w, o);
  e.initialise();
  const auto& p = w.particles;
  while (w.time < 1.0) {
    e.step();
    if (w.time > 0.3 && e.energy().kinetic() < 1e-9 * p.size()) break;
  }
  std::vector<double> radial;
  double top = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    radial.push_back(std::hypot(p.x[i].x(), p.x[i].y()));
    top = std::max(top, p.x[i].z() + r);
  }
  std::sort(radial.begin(), radial.end());
  const double base = radial[radial.size() * 9 / 10] + r;
  return std::atan(top / base) * 180 / std::numbers::pi;
}

}  // namespace rolling_test

TEST(RollingResistance, PackingStandsSteeperWithRollingResistance) {
  const double free = heap_angle(0.0), resisted = heap_angle(0.3);
  std::printf("heap angle: %.1f deg without, %.1f deg with rolling resistance\n", free, resisted);
  EXPECT_GT(resisted, free + 5.0);
}
