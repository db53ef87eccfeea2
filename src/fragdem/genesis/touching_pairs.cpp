#include "fragdem/genesis/touching_pairs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "fragdem/genesis/cell_hash.hpp"

namespace fragdem::genesis {

std::vector<std::pair<std::uint32_t, std::uint32_t>> touching_pairs(std::span<const Vec3> x,
                                                                    std::span<const double> r,
                                                                    double gap) {
  if (x.size() != r.size()) {
    throw std::invalid_argument("touching_pairs: " + std::to_string(x.size()) + " centres but " +
                                std::to_string(r.size()) + " radii");
  }
  if (x.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw std::invalid_argument("touching_pairs: more than 2^32 - 1 spheres");
  }
  if (!std::isfinite(gap)) throw std::invalid_argument("touching_pairs: gap must be finite");
  double r_max = 0;
  for (double ri : r) {
    if (!(ri >= 0) || !std::isfinite(ri)) {
      throw std::invalid_argument("touching_pairs: radii must be finite and >= 0");
    }
    r_max = std::max(r_max, ri);
  }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  if (x.empty()) return pairs;

  // Two spheres can only be within `gap` if their centres are within 2 r_max + gap, so with cells
  // at least that wide every candidate lies in the 27 cells around a sphere's own cell.
  const CellHash hash(x, 2 * r_max + gap);
  for (std::uint32_t i = 0; i < x.size(); ++i) {
    const auto c = hash.coords(x[i]);
    for (int ring = 0; ring <= 1; ++ring) {
      hash.visit_ring(c, ring, [&](std::uint32_t j) {
        if (j <= i) return;
        const double reach = r[i] + r[j] + gap;
        if (reach >= 0 && (x[i] - x[j]).squaredNorm() <= reach * reach) pairs.emplace_back(i, j);
      });
    }
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace fragdem::genesis
