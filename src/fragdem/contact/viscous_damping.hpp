// Viscous damping of a contact, set by the coefficient of restitution (the damping sub-model):
//   F_n^d = -eta_n v_n,   eta_n = 2 zeta sqrt(m* S_n)
//   F_t^d = -eta_t v_t,   eta_t = 2 zeta sqrt(m* k_t) = eta_n sqrt(k_t / S_n)
// S_n is the law's tangent normal stiffness, so the Hertz dashpot grows with delta^(1/4) (Tsuji,
// Tanaka & Ishida 1992) and e does not depend on the impact velocity.  zeta is the damping ratio
// that returns the pair's restitution e exactly for its law (contact/restitution.hpp); the ratio
// sqrt(k_t / S_n) is a constant of the pair for both laws (sqrt(4 G* / E*), sqrt(k_s / k_n)).
#pragma once
#include <cmath>

#include "fragdem/contact/pair_table.hpp"
#include "fragdem/contact/restitution.hpp"
#include "fragdem/core/param_spec.hpp"

namespace fragdem::contact {

struct ViscousDamping {
  struct Coefficients {
    double eta_n, eta_t;  // [N s/m]
  };
  [[gnu::always_inline]] static Coefficients coefficients(const PairParams& p, double m_eff,
                                                          double normal_stiffness) {
    const double eta_n = p.zeta > 0.0 ? 2.0 * p.zeta * std::sqrt(m_eff * normal_stiffness) : 0.0;
    return {eta_n, eta_n * p.damping_ratio_t};
  }
  // zeta and eta_t / eta_n of a pair whose law, stiffnesses and restitution are set.
  static void mix(PairParams& p) {
    p.zeta = p.law == world::LawKind::kLinear ? linear_damping_ratio(p.restitution)
                                              : hertz_damping_ratio(p.restitution);
    if (p.law == world::LawKind::kHertzMindlin)
      p.damping_ratio_t = p.e_star > 0 ? std::sqrt(4.0 * p.g_star / p.e_star) : 0.0;
    else if (p.kn_per_radius > 0)
      p.damping_ratio_t = std::sqrt(p.ks_per_radius / p.kn_per_radius);
    else
      p.damping_ratio_t = p.kn > 0 ? std::sqrt(p.ks / p.kn) : 0.0;
  }
};

inline constexpr Param<world::Material> kViscousDampingParams[] = {
    {"restitution", &world::Material::restitution, dimension::kDimensionless,
     interval::kUnitOpenClosed, "Normal coefficient of restitution (1 = no viscous damping)."},
};

}  // namespace fragdem::contact
