// Elastic-plastic spring-dashpot rolling resistance (Ai, Chen, Rotter & Ooi 2011, Powder
// Technol. 206:269, model type C; LIGGGHTS' `rolling_friction epsd`, PFC's rrlinear).  A
// rolling spring resists the relative rotation of two bodies about an axis in the contact plane
// and is limited by a rolling friction coefficient, as the tangential spring is by mu:
//   w_r      = (w_1 - w_2) - ((w_1 - w_2) . n) n       relative rolling (twist removed)
//   theta   <- theta rotated into the tangent plane, then theta += w_r dt
//   M_r      = -k_r theta - C_r w_r,   |M_r| <= M_max = mu_r R* F_n         (Ai eqs. 12-15)
//   k_r      = 2.25 mu_r^2 R*^2 S_n   (Ai eq. 16; S_n the law's tangent normal stiffness)
//   C_r      = eta_r 2 sqrt(I_r k_r), I_r = 1/(1/(I_1 + m_1 r_1^2) + 1/(I_2 + m_2 r_2^2))
// At the limit the spring slides (theta = -M_r / k_r) and the dashpot is off (Ai's f = 0).
// The update is the tangential spring's (contact/coulomb_spring.hpp) with theta for s, w_r for
// v_t, k_r, C_r and mu_r R* for mu, so its energy bookkeeping is exact in the same way: the
// stored energy k_r |theta|^2 / 2 enters ledger.strain, the slip of a sliding step
// ledger.rolling, the dashpot ledger.viscous, and the change of k_r with the overlap
// ledger.spring_stiffening.
//
// A steadily rolling sphere feels M_max, which decelerates a sphere rolling on a plane by
// a = 5 mu_r g / 7 (I = 2/5 m R^2), and a sphere rests on a slope while tan(angle) <= mu_r.
//
// Parameters per material: rolling_friction mu_r (0: no rolling resistance), rolling_damping
// eta_r.  Mixing: mu_r = min (the weaker surface governs, as for mu), eta_r = max (the more
// dissipative material governs, as for the restitution).  State: theta [rad], 3 doubles.
#pragma once
#include <algorithm>
#include <cmath>

#include "fragdem/contact/coulomb_spring.hpp"
#include "fragdem/contact/rolling_slot.hpp"

namespace fragdem::contact {

inline constexpr Param<world::Material> kRollingResistanceParams[] = {
    {"rolling_friction", &world::Material::rolling_friction, dimension::kDimensionless,
     interval::kNonNegative,
     "Rolling friction coefficient mu_r: the rolling moment is limited to mu_r R* F_n (Ai et "
     "al. 2011, type C); 0 = no rolling resistance."},
    {"rolling_damping", &world::Material::rolling_damping, dimension::kDimensionless,
     interval::kNonNegative,
     "Rolling dashpot as a fraction of its critical value 2 sqrt(I_r k_r) (used with "
     "rolling_friction > 0)."},
};

struct ElasticPlasticRolling {
  static constexpr bool active = true;
  static constexpr std::size_t history_size = 3;
  static constexpr ParamList<world::Material> params = kRollingResistanceParams;

  static void mix(const world::Material& a, const world::Material& b, PairParams& p) {
    p.rolling_friction = std::min(a.rolling_friction, b.rolling_friction);
    p.rolling_damping = std::max(a.rolling_damping, b.rolling_damping);
  }
  static bool used_by(const PairParams& p) { return p.rolling_friction > 0; }

  static double stiffness(const PairParams& p, double normal_stiffness, double r_eff) {
    return 2.25 * p.rolling_friction * p.rolling_friction * r_eff * r_eff * normal_stiffness;
  }

  static RollingResult moment(const PairParams& p, double* h, const RollingInput& in) {
    Vec3 theta(h[0], h[1], h[2]);
    const double kr = stiffness(p, in.normal_stiffness, in.r_eff);
    const double stiffening =
        0.5 * theta.squaredNorm() * (kr - stiffness(p, in.normal_stiffness_before, in.r_eff));
    const Vec3 w_roll = in.w_rel - in.w_rel.dot(in.normal) * in.normal;
    const double c_r = p.rolling_damping * 2.0 * std::sqrt(in.inertia_eff * kr);
    const auto r = coulomb_spring(theta, in.normal, w_roll, in.dt, kr, c_r,
                                  p.rolling_friction * in.r_eff, in.fn);
    Vec3::Map(h) = theta;
    return {r.force, r.damping_force, r.strain, r.slip, kr, stiffening};
  }

  static double strain(const PairParams& p, const double* h, double normal_stiffness,
                       double r_eff) {
    const Vec3 theta(h[0], h[1], h[2]);
    return 0.5 * stiffness(p, normal_stiffness, r_eff) * theta.squaredNorm();
  }

  // The spin of a sphere on a rolling spring, sqrt(k_r / I) with I = 2/5 m R^2 and R* <= R,
  // is at most sqrt(5.625) mu_r times its normal frequency sqrt(S_n / m): the law's step is
  // shortened by that factor when it exceeds 1 (mu_r > 0.42).
  static double critical_step_ratio(const PairParams& p) {
    return 1.0 / std::max(1.0, std::sqrt(5.625) * p.rolling_friction);
  }
};

}  // namespace fragdem::contact
