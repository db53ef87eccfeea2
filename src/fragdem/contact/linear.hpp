// Linear spring-dashpot normal law (seed eq. 3.3; Cundall & Strack 1979):
//   F_n = k_n delta - eta_n v_n,   eta_n = 2 zeta sqrt(m* k_n)
//   U_n = k_n delta^2 / 2
// Tangential: a Coulomb-limited spring k_s (seed eq. 3.4), contact/coulomb_spring.hpp.
//
// Parameters: k_n, k_s [N/m] > 0, constant or from moduli, k = k0 + k_per_radius R*
// (contact/pair_table.hpp: 4 E R* and 4 G R*, seed eqs. 6.6-6.7); zeta [-] from the restitution e
// (contact/restitution.hpp). Per-contact state: the elastic tangential displacement (in
// coulomb_spring).
#pragma once
#include <cmath>

#include "fragdem/contact/contact_state.hpp"
#include "fragdem/contact/pair_table.hpp"

namespace fragdem::contact {

struct Linear {
  static NormalResponse normal(const PairParams& p, double overlap, double r_eff, double m_eff,
                               double vn) {
    const double kn = p.kn + p.kn_per_radius * r_eff;
    const double ks = p.ks + p.ks_per_radius * r_eff;
    const double eta_n = p.zeta > 0.0 ? 2.0 * p.zeta * std::sqrt(m_eff * kn) : 0.0;
    const double eta_t = eta_n * p.damping_ratio_t;
    return {kn * overlap, -eta_n * vn, 0.5 * kn * overlap * overlap, kn, ks, eta_t, eta_n};
  }
  // k_t does not depend on the overlap: the spring gains no energy from a change of overlap.
  static double tangential_stiffness(const PairParams& p, double /*overlap*/, double r_eff) {
    return p.ks + p.ks_per_radius * r_eff;
  }
};

}  // namespace fragdem::contact
