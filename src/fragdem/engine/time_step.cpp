#include "fragdem/engine/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace fragdem::engine {

double critical_step(const world::World& world, const contact::PairTable& table) {
  const auto& p = world.particles;
  const int nmat = table.size();
  // Materials that particles or walls can meet.
  std::vector<char> present(static_cast<std::size_t>(nmat), 0);
  for (int m : p.material) present[static_cast<std::size_t>(m)] = 1;
  for (const auto& w : world.walls) present[static_cast<std::size_t>(w.material)] = 1;
  double best = std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.fixed[i]) continue;
    const int mi = p.material[i];
    const auto& mat = world.materials[static_cast<std::size_t>(mi)];
    for (int mj = 0; mj < nmat; ++mj) {
      if (!present[static_cast<std::size_t>(mj)]) continue;
      const auto& pp = table(mi, mj);
      if (pp.law == world::LawKind::kHertzMindlin) {
        const double g = mat.shear_modulus;
        const double t = std::numbers::pi * p.radius[i] * std::sqrt(mat.density / g) /
                         (0.1631 * mat.poisson + 0.8766);
        best = std::min(best, t);
      } else {
        best = std::min(best, std::sqrt(p.mass[i] / std::max(pp.kn, pp.ks)));
      }
    }
  }
  return best == std::numeric_limits<double>::max() ? 1e-6 : best;
}

}  // namespace fragdem::engine
