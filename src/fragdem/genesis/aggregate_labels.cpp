#include "fragdem/genesis/aggregate_labels.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace fragdem::genesis {
namespace {

// Aggregates binned into a uniform grid over the spheres' bounding box (CSR layout).
class AggregateGrid {
 public:
  AggregateGrid(const Vec3& lo, const Vec3& hi, double cell, std::span<const Vec3> c,
                std::span<const double> r)
      : lo_(lo), h_(cell) {
    const Vec3 ext = hi - lo;
    while ((ext / h_).array().floor().prod() > 4.0 * static_cast<double>(c.size()) + 4096)
      h_ *= 1.26;
    for (int a = 0; a < 3; ++a) n_[a] = static_cast<int>(std::floor(ext[a] / h_)) + 1;
    start_.assign(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2] + 1, 0);
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<std::uint32_t> fill;
      if (pass == 1) {
        for (std::size_t q = 1; q < start_.size(); ++q) start_[q] += start_[q - 1];
        members_.resize(start_.back());
        fill.assign(start_.begin(), start_.end() - 1);
      }
      for (std::size_t k = 0; k < c.size(); ++k) {
        const auto a = coords(c[k] - Vec3::Constant(r[k])), b = coords(c[k] + Vec3::Constant(r[k]));
        for (int z = a[2]; z <= b[2]; ++z)
          for (int y = a[1]; y <= b[1]; ++y)
            for (int x = a[0]; x <= b[0]; ++x) {
              const std::size_t l = linear({x, y, z});
              if (pass == 0)
                ++start_[l + 1];
              else
                members_[fill[l]++] = static_cast<std::uint32_t>(k);
            }
      }
    }
  }
  // Candidates of the cell holding p (p inside the grid's box).
  [[nodiscard]] std::span<const std::uint32_t> candidates(const Vec3& p) const {
    const std::size_t l = linear(coords(p));
    return {members_.data() + start_[l], members_.data() + start_[l + 1]};
  }

 private:
  [[nodiscard]] std::array<int, 3> coords(const Vec3& p) const {
    std::array<int, 3> q{};
    for (int a = 0; a < 3; ++a)
      q[a] = static_cast<int>(
          std::clamp(std::floor((p[a] - lo_[a]) / h_), 0.0, static_cast<double>(n_[a] - 1)));
    return q;
  }
  [[nodiscard]] std::size_t linear(const std::array<int, 3>& q) const {
    return (static_cast<std::size_t>(q[2]) * n_[1] + q[1]) * n_[0] + q[0];
  }
  Vec3 lo_;
  double h_;
  std::array<int, 3> n_{};
  std::vector<std::uint32_t> start_, members_;
};

}  // namespace

AggregateLabels label_spheres(std::span<const Vec3> centres, std::span<const double> radii,
                              const AggregateSet& aggregates,
                              std::span<const AggregateTemplate> templates) {
  if (centres.size() != radii.size())
    throw std::invalid_argument("label_spheres: centres and radii differ in length");
  const std::size_t m = aggregates.count();
  // Per aggregate: world bounding sphere and the map to the template frame, p = A (x - c).
  std::vector<double> bound(m);
  std::vector<Mat3> to_local(m);
  double mean_bound = 0;
  for (std::size_t k = 0; k < m; ++k) {
    if (aggregates.shape[k] >= templates.size())
      throw std::invalid_argument("label_spheres: shape index out of range");
    bound[k] = aggregates.scale[k] * templates[aggregates.shape[k]].bounding_radius;
    to_local[k] = aggregates.rotation[k].transpose() / aggregates.scale[k];
    mean_bound += bound[k] / static_cast<double>(m);
  }
  AggregateLabels out;
  out.label.assign(centres.size(), -1);
  out.spheres_in.assign(m, 0);
  if (centres.empty()) return out;
  Vec3 lo = centres[0], hi = centres[0];
  for (const Vec3& x : centres) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const AggregateGrid grid(lo, hi, std::max(2 * mean_bound, 1e-12), aggregates.centre, bound);
  for (std::size_t i = 0; i < centres.size(); ++i) {
    const Vec3& x = centres[i];
    const double v = 4.0 / 3.0 * std::numbers::pi * radii[i] * radii[i] * radii[i];
    out.sphere_volume += v;
    int hits = 0;
    for (const std::uint32_t k : grid.candidates(x)) {
      const Vec3 d = x - aggregates.centre[k];
      if (d.squaredNorm() > bound[k] * bound[k]) continue;
      if (!templates[aggregates.shape[k]].contains(to_local[k] * d)) continue;
      if (hits++ == 0)
        out.label[i] = static_cast<std::int32_t>(k);
      else
        break;
    }
    if (hits > 1) ++out.contested;
    if (hits > 0) {
      ++out.aggregate_spheres;
      ++out.spheres_in[static_cast<std::size_t>(out.label[i])];
      out.aggregate_volume += v;
    }
  }
  return out;
}

}  // namespace fragdem::genesis
