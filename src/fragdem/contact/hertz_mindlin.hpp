// Hertz normal law with Mindlin's no-slip tangential stiffness and a Coulomb limit.
//   a     = sqrt(R* delta)                       contact radius        (Johnson 1985, eq. 4.23)
//   F_n^e = (4/3) E* a delta = (4/3) E* sqrt(R*) delta^(3/2)           (Johnson 1985, eq. 4.23)
//   S_n   = dF_n^e/d delta = 2 E* a
//   U_n   = (2/5) F_n^e delta                    (integral of F_n^e)
//   k_t   = 8 G* a                               (Mindlin 1949, no-slip)
//   F_n^d = -2 zeta sqrt(m* S_n) v_n,  F_t^d = -2 zeta sqrt(m* k_t) v_t
//           (Tsuji et al. 1992 form; zeta from contact/restitution.hpp so e is exact)
//
// Parameters: E*, G* [Pa] > 0 from the mixing rules; zeta [-].  State: tangential spring.
#pragma once
#include <cmath>

#include "fragdem/contact/contact_state.hpp"
#include "fragdem/contact/pair_table.hpp"

namespace fragdem::contact {

struct HertzMindlin {
  static NormalResponse normal(const PairParams& p, double overlap, double r_eff, double m_eff,
                               double vn) {
    const double a = std::sqrt(r_eff * overlap);
    const double fe = (4.0 / 3.0) * p.e_star * a * overlap;
    const double sn = 2.0 * p.e_star * a;
    const double kt = 8.0 * p.g_star * a;
    // eta_t / eta_n = sqrt(k_t / S_n) = sqrt(4 G* / E*), a constant of the pair.
    const double eta_n = p.zeta > 0.0 ? 2.0 * p.zeta * std::sqrt(m_eff * sn) : 0.0;
    const double eta_t = eta_n * p.damping_ratio_t;
    return {fe, -eta_n * vn, 0.4 * fe * overlap, sn, kt, eta_t, eta_n};
  }
  // k_t at another overlap (the ledger's spring_stiffening term): zero out of contact.
  static double tangential_stiffness(const PairParams& p, double overlap, double r_eff) {
    return overlap > 0.0 ? 8.0 * p.g_star * std::sqrt(r_eff * overlap) : 0.0;
  }
};

}  // namespace fragdem::contact
