#include "fragdem/genesis/concrete_specimen.hpp"

#include <fmt/format.h>

#include <cmath>

#include "fragdem/core/random.hpp"

namespace fragdem::genesis {

AggregateFit fit_aggregates(std::span<const Vec3> centres, std::span<const double> radii,
                            std::span<const AggregateTemplate> templates,
                            const ConcreteOptions& options, std::uint64_t seed) {
  const double target = options.target_fraction;
  if (!(target > 0 && target < 1))
    throw std::invalid_argument("aggregates: target fraction must be in (0, 1)");
  if (!(options.tolerance > 0)) throw std::invalid_argument("aggregates: tolerance must be > 0");
  if (options.max_iterations < 1)
    throw std::invalid_argument("aggregates: max_iterations must be >= 1");
  const double kbar = mean_volume_factor(templates, options.placement.size_measure);
  const double vt = region_volume(options.region);
  AggregateFit fit;
  double eta = target;
  for (int k = 0; k < options.max_iterations; ++k) {
    const auto fractions = fraction_counts(options.grading, vt, eta, kbar);
    const std::uint64_t s = mix_seed(seed + static_cast<std::uint64_t>(k));
    fit.aggregates = place_aggregates(options.region, fractions, templates, options.placement, s);
    fit.labels = label_spheres(centres, radii, fit.aggregates, templates);
    const double phi = fit.labels.volume_fraction();
    fit.steps.push_back(
        {eta, phi, fit.labels.count_fraction(), fit.aggregates.count(), fit.aggregates.failed});
    if (std::abs(phi - target) <= options.tolerance * target) return fit;
    const double next = phi > 0 ? eta * target / phi : 2 * eta;
    if (next > options.eta_max) {
      throw AggregateFitError(
          fmt::format(
              "aggregates: the fraction {:.4f} (target {:.4f}) needs eta = {:.3f} > eta_max = "
              "{:.3f}; the placement jammed ({} of {} aggregates given up): use a "
              "wider grading, gap = 0 or more max_attempts",
              phi, target, next, options.eta_max, fit.aggregates.failed,
              fit.aggregates.failed + fit.aggregates.count()),
          fit.steps);
    }
    eta = next;
  }
  const EtaStep& last = fit.steps.back();
  throw AggregateFitError(
      fmt::format("aggregates: fraction not within {:.2g} % of {:.4f} after {} iterations (last "
                  "eta = {:.4f}, fraction {:.4f}); raise max_iterations or the tolerance",
                  100 * options.tolerance, target, options.max_iterations, last.eta,
                  last.volume_fraction),
      fit.steps);
}

ConcreteSpecimen make_concrete(std::span<const Vec3> centres, std::span<const double> radii,
                               std::span<const std::uint32_t> bond_a,
                               std::span<const std::uint32_t> bond_b,
                               std::span<const AggregateTemplate> templates,
                               const ConcreteOptions& options, std::uint64_t seed) {
  ConcreteSpecimen c;
  c.fit = fit_aggregates(centres, radii, templates, options, seed);
  c.itz = itz_bonds(bond_a, bond_b, c.fit.labels.label, options.itz_contact_ratio, seed);
  const double ref = options.void_basis == VoidBasis::kSpecimenVolume
                         ? region_volume(options.region)
                         : c.fit.labels.sphere_volume;
  for (std::size_t i = 0; i < options.void_spared.size() && i < radii.size(); ++i)
    c.spared_mortar += options.void_spared[i] && c.fit.labels.label[i] < 0;
  c.voids =
      void_spheres(radii, c.fit.labels.label, options.void_ratio * ref, seed, options.void_spared);
  c.bond_keep = c.itz.keep;
  for (std::size_t j = 0; j < bond_a.size(); ++j) {
    if (c.voids.is_deleted[bond_a[j]] || c.voids.is_deleted[bond_b[j]]) c.bond_keep[j] = 0;
  }
  return c;
}

}  // namespace fragdem::genesis
