#include "fragdem/theory/energy_estimate.hpp"

#include <stdexcept>

#include "fragdem/theory/comminution_surface.hpp"

namespace fragdem::theory {

double work_input(std::span<const double> displacement, std::span<const double> force) {
  if (displacement.size() != force.size())
    throw std::invalid_argument("work_input: displacement and force differ in length");
  if (force.size() < 2) throw std::invalid_argument("work_input: at least two points are needed");
  double w = 0;
  for (std::size_t k = 0; k + 1 < force.size(); ++k)
    w += 0.5 * (force[k] + force[k + 1]) * (displacement[k + 1] - displacement[k]);  // eq. 5.20
  return w;
}

double surface_per_mass(const std::function<double(double)>& passing, double r_min, double r_max,
                        int bins, double density) {
  // eq. 5.18 for a unit mass: M_T = 1 kg.
  return sample_surface(passing, r_min, r_max, bins, 1.0, density).surface;
}

double breakage_energy(double surface_increase, double gamma) { return gamma * surface_increase; }

double fit_energy_per_surface(double total_energy, double total_surface) {
  if (!(total_surface > 0))
    throw std::invalid_argument("fit_energy_per_surface: the particle surface must be > 0");
  return total_energy / total_surface;
}

double elastic_with_removed(double psi_kept, double kept_fraction, double c,
                            double removed_surface) {
  if (!(kept_fraction > 0 && kept_fraction <= 1))
    throw std::invalid_argument("elastic_with_removed: the kept mass fraction must be in (0, 1]");
  return kept_fraction * psi_kept + c * removed_surface;
}

EnergyBalance energy_balance(double input, double elastic, double breakage) {
  return {input, elastic, breakage, input - elastic - breakage};  // eq. 5.14
}

double mean(std::span<const double> values) {
  if (values.empty()) throw std::invalid_argument("mean: no values");
  double s = 0;
  for (double v : values) s += v;
  return s / static_cast<double>(values.size());
}

}  // namespace fragdem::theory
