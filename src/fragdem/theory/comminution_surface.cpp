#include "fragdem/theory/comminution_surface.hpp"

#include <numbers>
#include <stdexcept>

namespace fragdem::theory {

SampleSurface sample_surface(const std::function<double(double)>& passing, double r_min,
                             double r_max, int bins, double mass, double density) {
  if (!(r_min > 0 && r_max > r_min))
    throw std::invalid_argument("sample_surface: need 0 < r_min < r_max");
  if (bins < 1) throw std::invalid_argument("sample_surface: bins must be >= 1");
  if (!(mass > 0 && density > 0))
    throw std::invalid_argument("sample_surface: mass and density must be > 0");
  SampleSurface s;
  const double width = (r_max - r_min) / bins;
  for (int n = 1; n <= bins; ++n) {
    const double r1 = r_min + (n - 1) * width, r2 = r_min + n * width;
    const double bin_mass = mass * (passing(r2) - passing(r1));
    const double r = 0.5 * (r1 + r2);
    s.surface += bin_mass * 3.0 / (density * r);                                     // eq. 5.18
    s.particles += 3.0 * bin_mass / (4.0 * std::numbers::pi * density * r * r * r);  // eq. 5.19
  }
  return s;
}

}  // namespace fragdem::theory
