// How many coarse aggregates of which sizes: seed eq. 6.11 per size fraction of a grading curve.
//
//   n_i = V_t eta (P_2i - P_1i) / V_i                                          (seed eq. 6.11)
//
// V_t the specimen volume [m^3], eta the aggregate volume fraction [-], P_1i < P_2i the percent
// passing (here as fractions, P / 100) at the sieves d_1i < d_2i bounding fraction i, V_i the mean
// volume of one aggregate of the fraction.  Sizes are uniform by number in [d_1i, d_2i] (seed:
// "Within each size fraction, the size of an aggregate is assumed to follow a uniform
// distribution"), and a template is picked uniformly, independently of the size, so
//   V_i = kbar E[d^3] = kbar (d_1i + d_2i)(d_1i^2 + d_2i^2) / 4,
// kbar the mean over templates of V / size^3 (AggregateTemplate::volume for the sieve size; see
// SizeMeasure).  n_i is rounded to the nearest integer; the eta iteration (concrete_specimen.hpp)
// absorbs the rounding together with overlaps and boundary cuts.
//
// The curve is the grading of the COARSE aggregates alone, by mass (one density: = by volume):
// P_0 = 0 at the smallest modelled size, P_n = 100.  A full grading is cut at the smallest
// size the mortar spheres can resolve and rescaled; finer aggregate belongs to the mortar.
#pragma once
#include <cstddef>
#include <span>
#include <vector>

#include "fragdem/genesis/aggregate_template.hpp"
#include "fragdem/genesis/grading_curve.hpp"

namespace fragdem::genesis {

struct SizeFraction {
  double d1 = 0, d2 = 0;   // [m] sizes bounding the fraction
  double share = 0;        // (P_2i - P_1i) / 100 [-]
  double mean_volume = 0;  // V_i [m^3]
  double expected = 0;     // V_t eta share / V_i, before rounding [-]
  std::size_t count = 0;   // n_i
};

// kbar for `measure`: mean over the templates of volume / size(measure)^3 [-].
double mean_volume_factor(std::span<const AggregateTemplate> templates, SizeMeasure measure);

// Seed eq. 6.11 for each interval of `g` (an interval with P_2 = P_1 gives count 0).
// specimen_volume V_t [m^3] > 0, eta in (0, 1), kbar > 0.
std::vector<SizeFraction> fraction_counts(const GradingCurve& g, double specimen_volume, double eta,
                                          double kbar);

}  // namespace fragdem::genesis
