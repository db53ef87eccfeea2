// Linear spring normal law (seed eq. 3.3; Cundall & Strack 1979), the `law = "linear"` of a
// material:
//   F_n^e = k_n delta,   U_n = k_n delta^2 / 2,   tangential stiffness k_s (seed eq. 3.4)
// Damping: contact/viscous_damping.hpp.  Tangential limit: contact/coulomb_spring.hpp.
//
// Parameters: k_n, k_s [N/m] > 0, constant or from moduli, k = k0 + k_per_radius R*
// (contact/pair_table.hpp: 4 E R* and 4 G R*, seed eqs. 6.6-6.7).
#pragma once
#include <algorithm>
#include <cmath>

#include "fragdem/contact/contact_state.hpp"
#include "fragdem/contact/pair_table.hpp"
#include "fragdem/core/param_spec.hpp"

namespace fragdem::contact {

struct Linear {
  [[gnu::always_inline]] static ElasticResponse elastic(const PairParams& p, double overlap,
                                                        double r_eff) {
    const double kn = p.kn + p.kn_per_radius * r_eff;
    const double ks = p.ks + p.ks_per_radius * r_eff;
    return {kn * overlap, 0.5 * kn * overlap * overlap, kn, ks};
  }
  // k_t does not depend on the overlap: the spring gains no energy from a change of overlap.
  [[gnu::always_inline]] static double tangential_stiffness(const PairParams& p, double /*overlap*/,
                                                            double r_eff) {
    return p.ks + p.ks_per_radius * r_eff;
  }
  // sqrt(m / k) with the larger spring; from moduli, k grows with R* <= R_i (a wall: R* = R_i).
  static double critical_step(const world::Material& /*m*/, double radius, double mass,
                              const PairParams& p) {
    return std::sqrt(mass /
                     std::max(p.kn + p.kn_per_radius * radius, p.ks + p.ks_per_radius * radius));
  }
};

inline constexpr Param<world::Material> kLinearParams[] = {
    {"kn", &world::Material::kn, dimension::kStiffness, interval::kPositive,
     "Normal contact stiffness (linear law: kn or young required)."},
    {"ks", &world::Material::ks, dimension::kStiffness, interval::kNonNegative,
     "Tangential contact stiffness (linear law).", "kn"},
};

}  // namespace fragdem::contact
