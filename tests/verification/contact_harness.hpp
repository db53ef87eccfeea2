// Single-contact harness for the verification tests: builds a two-sphere or a sphere-wall
// World, steps the Engine until the bodies separate and records what the analytic solutions
// predict: contact start/end (interpolated to the instant the overlap crosses zero), duration,
// peak normal force, maximum overlap, rebound velocities and spins, and the energy ledger
// (largest |residual| over every step).
//
// Conventions: body 0 is always a free sphere.  Body 1 is a sphere or the plane z = 0 with
// normal +z (a rigid wall: its material has an effectively infinite modulus, so E*, G* are
// those of the sphere alone).  The overlap is recomputed here from the positions, not read
// from the engine, so the force law can be checked against it independently.
#pragma once
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "fragdem/engine/engine.hpp"
#include "fragdem/world/world.hpp"

namespace fragdem::verification {

// A Hertz-Mindlin material from E, nu, rho (G from isotropy).
inline world::Material hertz_material(const std::string& name, double young, double poisson,
                                      double density, double friction, double restitution) {
  world::Material m;
  m.name = name;
  m.law = world::LawKind::kHertzMindlin;
  m.young = young;
  m.poisson = poisson;
  m.shear_modulus = young / (2.0 * (1.0 + poisson));
  m.density = density;
  m.friction = friction;
  m.restitution = restitution;
  return m;
}

// A wall material that is rigid for the mixing rules ((1-nu^2)/E and (2-nu)/G vanish next to
// the sphere's terms to ~1e-28 relative) and does not limit friction or restitution.
inline world::Material rigid_material(world::LawKind law = world::LawKind::kHertzMindlin) {
  world::Material m;
  m.name = "rigid";
  m.law = law;
  m.young = 1e40;
  m.poisson = 0.0;
  m.shear_modulus = 1e40;
  m.kn = 1e40;
  m.ks = 1e40;
  m.density = 1.0;
  m.friction = 1e6;
  m.restitution = 1.0;
  return m;
}

inline double sphere_mass(double radius, double density) {
  return density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
}

struct Body {
  double radius = 0;
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
  int material = 0;
  double density = 0;
  bool fixed = false;
};

// One sample per step while the bodies overlap.
struct ContactSample {
  double time;            // [s]
  double overlap;         // delta from the geometry [m]
  double normal_force;    // contact force on body 1 (sphere) or body 0 (wall) along the normal [N]
  Vec3 tangential_force;  // the rest of that contact force [N]
};

struct ContactRun {
  bool touched = false, separated = false;
  double t_start = 0, t_end = 0;  // interpolated zero crossings of the overlap [s]
  double duration = 0;            // t_end - t_start [s]
  double max_overlap = 0;         // [m]
  double peak_force = 0;          // largest normal force [N]
  std::vector<ContactSample> samples;
  Vec3 v0_before = Vec3::Zero(), w0_before = Vec3::Zero(), v1_before = Vec3::Zero(),
       w1_before = Vec3::Zero();
  Vec3 v0_after = Vec3::Zero(), w0_after = Vec3::Zero(), v1_after = Vec3::Zero(),
       w1_after = Vec3::Zero();
  double initial_energy = 0;    // ledger.initial [J]
  double max_abs_residual = 0;  // max over steps of |ledger residual| [J]
  engine::EnergyLedger ledger;  // at the end
  long long steps = 0;
};

class ContactHarness {
 public:
  world::World world;
  bool wall = false;
  std::uint32_t id0 = 0, id1 = 0;
  engine::EngineOptions options;
  // Called after every step with the engine (e.g. to record extra quantities).
  std::function<void(engine::Engine&)> on_step;

  // Two spheres; `materials` must already be in world.materials.
  static ContactHarness sphere_sphere(std::vector<world::Material> materials, const Body& a,
                                      const Body& b) {
    ContactHarness h;
    h.world.materials = std::move(materials);
    h.id0 = h.add(a);
    h.id1 = h.add(b);
    return h;
  }

  // One sphere above the plane z = 0 (normal +z) made of material `wall_material`.
  static ContactHarness sphere_wall(std::vector<world::Material> materials, const Body& a,
                                    int wall_material) {
    ContactHarness h;
    h.world.materials = std::move(materials);
    h.wall = true;
    h.id0 = h.add(a);
    world::Wall w;
    w.name = "floor";
    w.shape = world::WallShape::kPlane;
    w.point = Vec3::Zero();
    w.normal = Vec3(0, 0, 1);
    w.material = wall_material;
    h.world.walls.push_back(w);
    return h;
  }

  // Places body 0 so that it first touches after `lead` of a step at its current velocity
  // (sphere-wall: centre height R + gap).  Call before run().
  static double wall_gap(double approach_speed, double dt, double lead = 0.3) {
    return lead * approach_speed * dt;
  }

  // Overlap of the pair from the current positions.
  [[nodiscard]] double overlap(const world::ParticleStore& p, Vec3* normal) const {
    const std::size_t s0 = p.slot_of(id0);
    if (wall) {
      *normal = Vec3(0, 0, 1);
      return p.radius[s0] - p.x[s0].z();
    }
    const std::size_t s1 = p.slot_of(id1);
    const Vec3 d = p.x[s1] - p.x[s0];
    const double dist = d.norm();
    *normal = d / dist;
    return p.radius[s0] + p.radius[s1] - dist;
  }

  ContactRun run(double dt, long long max_steps = 100'000'000) {
    options.dt = dt;
    engine::Engine e(world, options);
    e.initialise();
    ContactRun r;
    auto& p = world.particles;
    auto grab = [&](Vec3& v0, Vec3& w0, Vec3& v1, Vec3& w1) {
      const std::size_t s0 = p.slot_of(id0);
      v0 = p.v[s0];
      w0 = p.w[s0];
      if (!wall) {
        const std::size_t s1 = p.slot_of(id1);
        v1 = p.v[s1];
        w1 = p.w[s1];
      }
    };
    grab(r.v0_before, r.w0_before, r.v1_before, r.w1_before);
    r.initial_energy = e.energy().initial;
    Vec3 n;
    double prev = overlap(p, &n);
    double t_prev = world.time;
    for (long long k = 0; k < max_steps; ++k) {
      e.step();
      ++r.steps;
      if (on_step) on_step(e);
      r.max_abs_residual = std::max(r.max_abs_residual, std::abs(e.energy().residual()));
      const double d = overlap(p, &n);
      const double t = world.time;
      if (d > 0) {
        if (!r.touched) {
          r.touched = true;
          r.t_start = prev <= 0 ? t_prev + (t - t_prev) * (-prev) / (d - prev) : t_prev;
        }
        // Contact force on body 1 (sphere) along n from 0 to 1, or on body 0 for a wall.
        const Vec3 f = wall ? p.f_contact[p.slot_of(id0)] : p.f_contact[p.slot_of(id1)];
        const double fn = f.dot(n);
        r.samples.push_back({t, d, fn, f - fn * n});
        r.max_overlap = std::max(r.max_overlap, d);
        r.peak_force = std::max(r.peak_force, fn);
      } else if (r.touched) {
        r.separated = true;
        r.t_end = t_prev + (t - t_prev) * prev / (prev - d);
        r.duration = r.t_end - r.t_start;
        // One more step: the force at the separated positions is zero, velocities are final.
        e.step();
        ++r.steps;
        r.max_abs_residual = std::max(r.max_abs_residual, std::abs(e.energy().residual()));
        break;
      }
      prev = d;
      t_prev = t;
    }
    grab(r.v0_after, r.w0_after, r.v1_after, r.w1_after);
    r.ledger = e.energy();
    return r;
  }

 private:
  std::uint32_t add(const Body& b) {
    world::ParticleInit init;
    init.radius = b.radius;
    init.position = b.position;
    init.velocity = b.velocity;
    init.angular_velocity = b.angular_velocity;
    init.material = b.material;
    init.fixed = b.fixed;
    init.density = b.density;
    return world.particles.add(init);
  }
};

// Hertz reference values for a head-on impact (Johnson 1985; REFERENCES.md section 2).
struct HertzImpact {
  double e_star, r_star, m_star, v;
  [[nodiscard]] double k() const { return 4.0 / 3.0 * e_star * std::sqrt(r_star); }
  [[nodiscard]] double max_overlap() const {
    return std::pow(15.0 * m_star * v * v / (16.0 * e_star * std::sqrt(r_star)), 0.4);
  }
  [[nodiscard]] double max_force() const { return k() * std::pow(max_overlap(), 1.5); }
  [[nodiscard]] double duration() const {
    return 2.868 * std::pow(m_star * m_star / (r_star * e_star * e_star * v), 0.2);
  }
};

}  // namespace fragdem::verification
