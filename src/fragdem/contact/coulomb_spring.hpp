// Tangential spring with dashpot and Coulomb limit, shared by all laws (seed eq. 3.4):
//   s  <- s rotated into the current tangent plane (magnitude kept), then s += v_t dt
//   F_t = -k_t s - eta_t v_t,   |F_t| <= mu max(F_n, 0)
// When the limit is reached the contact slides: F_t = mu F_n along the trial direction, the
// spring is reset to s = -F_t / k_t and the dashpot is inactive.  The energy dissipated is
// what the spring force put in over the step less what the spring kept.  In velocity Verlet a
// force F(n) does work on the kinetic energy as the trapezoid dt/2 (F(n) + F(n+1)) . v(n+1/2),
// and the spring force is F = -k_t s at both ends of the step, so the slip s_trial - s of a
// sliding step dissipates exactly
//   D = k_t/2 (s_before + s) . (s_trial - s)          (s_before: the spring before the step).
// mu F_n |s_trial - s| = k_t s . (s_trial - s), the continuum form, over-counts when a contact
// starts to slide from a short spring: a residual of -1.3 % of the work in the oedometer of
// docs/validation/chapter5.md, where fragments slide to rest within a few steps.
// When only the dashpot takes the trial force over
// the limit (k_t |s| <= mu F_n) the force is capped the same way but the spring keeps s: the
// contact does not slip, and the capped dashpot carries F_t + k_t s.
//
// State: s, the elastic tangential displacement [m] (3 doubles per contact).
#pragma once
#include <cmath>

#include "fragdem/contact/contact_state.hpp"
#include "fragdem/core/param_spec.hpp"
#include "fragdem/world/material.hpp"

namespace fragdem::contact {

struct TangentialResult {
  Vec3 force;          // on the second body [N]
  double strain;       // k_t |s|^2 / 2 [J]
  Vec3 damping_force;  // the dashpot's share of `force` [N]: its power is booked by the engine
  double slip;         // dissipated by sliding this step [J]
};

// Called once per contact per step: always inlined so the kernel keeps its values in registers.
[[gnu::always_inline]] inline TangentialResult coulomb_spring(Vec3& s, const Vec3& n,
                                                              const Vec3& vt, double dt, double kt,
                                                              double eta_t, double mu,
                                                              double fn_total) {
  const double sn = s.dot(n);
  if (sn != 0.0) {
    // Keep the spring in the tangent plane as the contact normal turns, magnitude preserved:
    // the exact factor sqrt(|s|^2 / |p|^2) = 1 + eps/2 + O(eps^2), eps = (s.n)^2 / |p|^2, where
    // eps is the squared rotation of the normal in one step (~1e-8); one division, no sqrt.
    const Vec3 proj = s - sn * n;
    const double p2 = proj.squaredNorm();
    if (p2 > 0.0) {
      const double eps = sn * sn / p2;
      // Rounding noise in a spring of ~zero length can make eps large: use the exact factor
      // there, the series (error eps^2/8 < 1e-17) for the ordinary small rotation.
      s = proj * (eps < 1e-8 ? 1.0 + 0.5 * eps : std::sqrt(1.0 + eps));
    } else {
      s.setZero();
    }
  }
  const Vec3 s_before = s;
  s += vt * dt;
  if (kt <= 0.0) {
    s.setZero();
    return {Vec3::Zero(), 0.0, Vec3::Zero(), 0.0};
  }
  Vec3 f = -kt * s - eta_t * vt;
  const double fmax = mu * (fn_total > 0.0 ? fn_total : 0.0);
  const double f2 = f.squaredNorm();
  if (f2 > fmax * fmax) {
    const double fnorm = std::sqrt(f2);
    f *= fmax / fnorm;
    if (kt * kt * s.squaredNorm() <= fmax * fmax) {
      // Verification-suite fix: the dashpot alone takes the trial force over the limit (the
      // first steps of an impact, where F_n ~ 0 but v_t is large).  The spring itself has not
      // reached the limit, so nothing slips: keep s and let the dashpot carry the rest of the
      // capped force; its power is what the reduced dashpot dissipates.  Resetting s to
      // -F_t/k_t here stretched the spring beyond its trial extension, which created elastic
      // energy from nothing and booked the same amount again as slip (a 2.7 % KE0 ledger
      // residual in a 60 deg, e = 0.5, mu = 0.3 impact).
      return {f, 0.5 * kt * s.squaredNorm(), f + kt * s, 0.0};
    }
    const Vec3 s_new = -f / kt;
    const double slip = 0.5 * kt * (s_before + s_new).dot(s - s_new);
    s = s_new;
    return {f, 0.5 * kt * s.squaredNorm(), Vec3::Zero(), slip};
  }
  return {f, 0.5 * kt * s.squaredNorm(), -eta_t * vt, 0.0};
}

// Mixing: mu = min(mu1, mu2) (contact/pair_table.hpp).
inline constexpr Param<world::Material> kCoulombSpringParams[] = {
    {"friction",
     &world::Material::friction,
     dimension::kDimensionless,
     interval::kNonNegative,
     "Coulomb friction coefficient mu.",
     {},
     false,
     true},
};

}  // namespace fragdem::contact
