#include "fragdem/lab/bond_factory.hpp"

#include <algorithm>
#include <cmath>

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

world::ParallelBondParams BondFactory::make(double ra, double rb) {
  world::ParallelBondParams p;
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

}  // namespace fragdem::lab
