#include "fragdem/lab/bond_factory.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "fragdem/bond/softening_bond.hpp"
#include "fragdem/core/error.hpp"
#include "fragdem/core/random.hpp"

namespace fragdem::lab {

BondFactory::BondFactory(const io::BondTypeConfig& type, int type_index, std::uint64_t seed)
    : t_(type), index_(type_index), rng_(random_stream(seed, "bond_strength." + type.name)) {}

double BondFactory::draw(double mean) {
  switch (t_.distribution) {
    case io::StrengthDistribution::kConstant:
      return mean;
    case io::StrengthDistribution::kNormal: {
      // Potyondy & Cundall (2004) scatter strengths normally; a non-positive strength has no
      // meaning, so draws below 1 % of the mean are redrawn (a truncated normal).
      std::normal_distribution<double> n(mean, t_.strength_cv * mean);
      for (;;) {
        const double s = n(rng_);
        if (s >= 0.01 * mean) return s;
      }
    }
    case io::StrengthDistribution::kWeibull: {
      // Scale lambda = mean / Gamma(1 + 1/m), so the distribution's mean is the stated strength.
      const double m = t_.weibull_modulus;
      std::weibull_distribution<double> w(m, mean / std::tgamma(1.0 + 1.0 / m));
      return w(rng_);
    }
  }
  return mean;
}

world::BondParams BondFactory::make(double ra, double rb) {
  if (t_.model == world::BondModel::kSoftening) return make_softening(ra, rb);
  world::BondParams p;
  p.radius = t_.radius_multiplier * std::min(ra, rb);
  if (t_.kn) {
    p.kn = *t_.kn;
    p.ks = t_.ks.value_or(*t_.kn);
  } else {
    // Stiffness from moduli (seed ch. 4): kn = E / (R_a + R_b), ks = G / (R_a + R_b); G defaults
    // to E / 2.5, an isotropic solid with Poisson's ratio 0.25.
    const double young = t_.young.value_or(0.0);
    p.kn = young / (ra + rb);
    p.ks = t_.shear_modulus.value_or(young / 2.5) / (ra + rb);
  }
  p.tensile_strength = draw(t_.tensile_strength);
  p.shear_strength = draw(t_.shear_strength.value_or(t_.tensile_strength));
  p.type = index_;
  return p;
}

// The shear branch's softening stiffness k_ss; infinite makes the shear spring brittle (the
// envelope drops to zero past its peak, bond/softening_bond.hpp).
double BondFactory::shear_softening_stiffness(const world::BondParams& p, double area,
                                              double fracture_energy) const {
  constexpr double kBrittle = std::numeric_limits<double>::infinity();
  switch (t_.shear_softening) {
    case io::ShearSoftening::kShape:
      return p.kn_soft * p.ks / p.kn;  // similar triangles: u_f / u_p as in the normal mode
    case io::ShearSoftening::kEnergy: {
      const double k =
          bond::softening_stiffness(area * p.shear_strength, p.ks, area * fracture_energy);
      return k > 0 ? k : kBrittle;
    }
    case io::ShearSoftening::kBrittle:
      return kBrittle;
  }
  return kBrittle;
}

// Seed sec. 6.3.1: k_nl is the mean of the two balls' k_n = 4 R E (eq. 6.6), k_sl = k_nl /
// (k_nl / k_sl), F_max = A0 sigma_t (eq. 6.3), F_max^s = (tau / sigma_t) F_max, and the
// softening stiffnesses from eq. 6.9, the shear one for the same shape (u_f / u_p).
world::BondParams BondFactory::make_softening(double ra, double rb) {
  world::BondParams p;
  p.model = world::BondModel::kSoftening;
  p.radius = 0.5 * (ra + rb);
  const double area = bond::softening_bond_area(ra, rb);
  p.kn = 2.0 * t_.young.value_or(0.0) * (ra + rb);
  p.ks = p.kn / t_.stiffness_ratio;
  p.tensile_strength = draw(t_.tensile_strength);
  p.shear_strength = t_.strength_ratio ? *t_.strength_ratio * p.tensile_strength
                                       : draw(t_.shear_strength.value_or(t_.tensile_strength));
  const double fracture_energy = t_.fracture_energy
                                     ? *t_.fracture_energy
                                     : 0.5 * p.tensile_strength * t_.ultimate_opening.value_or(0.0);
  const double f_max = area * p.tensile_strength;
  p.kn_soft = bond::softening_stiffness(f_max, p.kn, fracture_energy * area);
  if (p.kn_soft < 0)
    throw ScenarioError(
        {{t_.where, "bond_type." + t_.name,
          fmt::format("the fracture energy {:.4g} N/m is too small for a softening branch between "
                      "balls of radii {:.4g} and {:.4g} m: the elastic part alone stores "
                      "sigma_t^2 A0 / (2 k_nl) = {:.4g} N/m per unit area; expected G_f above that "
                      "(seed eq. 6.9)",
                      fracture_energy, ra, rb, f_max * f_max / (2.0 * p.kn * area))}});
  p.ks_soft = shear_softening_stiffness(p, area, fracture_energy);
  p.contact_shear = t_.contact_shear;
  p.type = index_;
  return p;
}

}  // namespace fragdem::lab
