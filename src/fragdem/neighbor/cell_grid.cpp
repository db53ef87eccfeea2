#include "fragdem/neighbor/cell_grid.hpp"

#include <algorithm>
#include <cmath>

namespace fragdem::neighbor {

void CellGrid::build(std::span<const Vec3> x, double cell_size) {
  const std::size_t n = x.size();
  Vec3 lo = Vec3::Constant(0), hi = Vec3::Constant(0);
  if (n > 0) {
    lo = hi = x[0];
    for (const auto& p : x) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  lo_ = lo;
  h_ = cell_size;
  const double max_cells = 2.0 * static_cast<double>(std::max<std::size_t>(n, 64));
  for (;;) {
    double total = 1;
    for (int d = 0; d < 3; ++d) {
      dims_[d] = std::max(1, static_cast<int>(std::floor((hi[d] - lo[d]) / h_)) + 1);
      total *= dims_[d];
    }
    if (total <= max_cells) break;
    h_ *= 1.26;  // ~2^(1/3): halves the cell count per try
  }
  const std::size_t ncell = static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2];
  start_.assign(ncell + 1, 0);
  cell_of_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = cell_coords(x[i]);
    cell_of_[i] = static_cast<std::uint32_t>(linear_index(c[0], c[1], c[2]));
    ++start_[cell_of_[i] + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) start_[c + 1] += start_[c];
  members_.resize(n);
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) members_[fill[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
}

std::array<int, 3> CellGrid::cell_coords(const Vec3& p) const {
  std::array<int, 3> c{};
  for (int d = 0; d < 3; ++d) {
    double t = std::floor((p[d] - lo_[d]) / h_);
    if (!std::isfinite(t)) t = 0.0;
    c[d] = static_cast<int>(std::clamp(t, 0.0, static_cast<double>(dims_[d] - 1)));
  }
  return c;
}

}  // namespace fragdem::neighbor
