// Hertz normal law with Mindlin's no-slip tangential stiffness (the `law = "hertz-mindlin"`
// of a material).
//   a     = sqrt(R* delta)                       contact radius        (Johnson 1985, eq. 4.23)
//   F_n^e = (4/3) E* a delta = (4/3) E* sqrt(R*) delta^(3/2)           (Johnson 1985, eq. 4.23)
//   S_n   = dF_n^e/d delta = 2 E* a
//   U_n   = (2/5) F_n^e delta                    (integral of F_n^e)
//   k_t   = 8 G* a                               (Mindlin 1949, no-slip)
// Damping: contact/viscous_damping.hpp (Tsuji et al. 1992 form).  Tangential limit:
// contact/coulomb_spring.hpp.  Critical step: Rayleigh's, Li et al. (2005) form.
//
// Parameters: E, G, nu per material; E*, G* [Pa] > 0 from the mixing rules
// (contact/pair_table.hpp).
#pragma once
#include <cmath>
#include <numbers>

#include "fragdem/contact/contact_state.hpp"
#include "fragdem/contact/pair_table.hpp"
#include "fragdem/core/param_spec.hpp"

namespace fragdem::contact {

struct HertzMindlin {
  [[gnu::always_inline]] static ElasticResponse elastic(const PairParams& p, double overlap,
                                                        double r_eff) {
    const double a = std::sqrt(r_eff * overlap);
    const double fe = (4.0 / 3.0) * p.e_star * a * overlap;
    return {fe, 0.4 * fe * overlap, 2.0 * p.e_star * a, 8.0 * p.g_star * a};
  }
  // k_t at another overlap (the ledger's spring_stiffening term): zero out of contact.
  [[gnu::always_inline]] static double tangential_stiffness(const PairParams& p, double overlap,
                                                            double r_eff) {
    return overlap > 0.0 ? 8.0 * p.g_star * std::sqrt(r_eff * overlap) : 0.0;
  }
  // The Rayleigh-wave step of a sphere of this material: pi R sqrt(rho / G) / (0.1631 nu +
  // 0.8766) (Li, Xu & Thornton 2005), which bounds the Hertz contact's period.
  static double critical_step(const world::Material& m, double radius, double /*mass*/,
                              const PairParams& /*p*/) {
    return std::numbers::pi * radius * std::sqrt(m.density / m.shear_modulus) /
           (0.1631 * m.poisson + 0.8766);
  }
};

inline constexpr Param<world::Material> kHertzMindlinParams[] = {
    {"young", &world::Material::young, dimension::kPressure, interval::kPositive,
     "Young's modulus E (hertz-mindlin: young or shear_modulus required; linear: instead of kn, "
     "each ball gets k_n = 4 R E, seed eq. 6.6)."},
    {"shear_modulus", &world::Material::shear_modulus, dimension::kPressure, interval::kPositive,
     "Shear modulus G (hertz-mindlin; linear from moduli: k_s = 4 R G, seed eq. 6.7).",
     "young / (2 (1 + poisson))"},
    {"poisson", &world::Material::poisson, dimension::kDimensionless, interval::kPoisson,
     "Poisson's ratio nu."},
};

}  // namespace fragdem::contact
