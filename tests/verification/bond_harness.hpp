// Small bonded systems for the parallel-bond verification tests: equal balls of one linear
// material, parallel bonds from explicit parameters, stepped by the Engine.  The worked numbers
// of REFERENCES.md sec. 3 (R = 1 mm, kn = 5e12 N/m^3, ks = 2e12 N/m^3, strengths 100 MPa) are
// the defaults.
#pragma once
#include <cmath>
#include <numbers>

#include "fragdem/engine/engine.hpp"
#include "fragdem/world/world.hpp"

namespace fragdem::verification {

struct BondCase {
  double radius = 1e-3;     // ball radius [m]
  double density = 2500;    // [kg/m^3]
  double contact_kn = 1e5;  // ball contact stiffness [N/m]
  double friction = 0.5;
  double local_damping = 0.0;
  world::BondParams bond{1e-3, 5e12, 2e12, 100e6, 100e6, 0};

  [[nodiscard]] double area() const { return std::numbers::pi * std::pow(bond.radius, 2); }
  [[nodiscard]] double inertia() const {
    return 0.25 * std::numbers::pi * std::pow(bond.radius, 4);
  }
  [[nodiscard]] double polar() const { return 0.5 * std::numbers::pi * std::pow(bond.radius, 4); }
  [[nodiscard]] double mass() const {
    return density * 4.0 / 3.0 * std::numbers::pi * std::pow(radius, 3);
  }

  world::Material material() const {
    world::Material m;
    m.name = "ball";
    m.law = world::LawKind::kLinear;
    m.kn = contact_kn;
    m.ks = contact_kn;
    m.density = density;
    m.friction = friction;
    m.local_damping = local_damping;
    return m;
  }
};

// Adds a ball and returns its stable id.
inline std::uint32_t add_ball(world::World& w, const BondCase& c, const Vec3& x, bool fixed = false,
                              const Vec3& v = Vec3::Zero(), const Vec3& omega = Vec3::Zero()) {
  return w.particles.add({c.radius, x, v, omega, 0, fixed, c.density});
}

inline void bond(world::World& w, const BondCase& c, std::uint32_t a, std::uint32_t b) {
  const auto& p = w.particles;
  w.bonds.add(a, b, c.bond, p.x[p.slot_of(b)] - p.x[p.slot_of(a)]);
}

inline engine::EngineOptions serial_options(double dt) {
  engine::EngineOptions o;
  o.dt = dt;
  o.threads = 1;
  return o;
}

}  // namespace fragdem::verification
