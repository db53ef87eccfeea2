#include "fragdem/genesis/aggregate_grading.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace fragdem::genesis {

double mean_volume_factor(std::span<const AggregateTemplate> templates, SizeMeasure measure) {
  if (templates.empty()) throw std::invalid_argument("aggregates: no templates");
  double sum = 0;
  for (const AggregateTemplate& t : templates) sum += t.volume / std::pow(t.size(measure), 3);
  return sum / static_cast<double>(templates.size());
}

std::vector<SizeFraction> fraction_counts(const GradingCurve& g, double specimen_volume, double eta,
                                          double kbar) {
  validate_grading(g);
  if (!(specimen_volume > 0) || !std::isfinite(specimen_volume))
    throw std::invalid_argument("aggregates: specimen volume must be finite and > 0");
  if (!(eta > 0 && eta < 1)) throw std::invalid_argument("aggregates: eta must be in (0, 1)");
  if (!(kbar > 0) || !std::isfinite(kbar))
    throw std::invalid_argument("aggregates: volume factor must be > 0");
  std::vector<SizeFraction> out;
  for (std::size_t k = 1; k < g.sieve.size(); ++k) {
    SizeFraction f;
    f.d1 = g.sieve[k - 1];
    f.d2 = g.sieve[k];
    f.share = (g.percent_passing[k] - g.percent_passing[k - 1]) / 100.0;
    f.mean_volume = kbar * (f.d1 + f.d2) * (f.d1 * f.d1 + f.d2 * f.d2) / 4.0;
    f.expected = specimen_volume * eta * f.share / f.mean_volume;  // seed eq. 6.11
    f.count = static_cast<std::size_t>(std::llround(f.expected));
    out.push_back(f);
  }
  return out;
}

}  // namespace fragdem::genesis
