#include "fragdem/genesis/aggregate_placement.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

#include "fragdem/core/random.hpp"

namespace fragdem::genesis {
namespace {

struct Bounds {
  Vec3 lo, hi;
};

Bounds bounds_of(const FillRegion& region) {
  if (const auto* c = std::get_if<FillCylinder>(&region)) {
    if (!(c->radius > 0) || !(c->height > 0))
      throw std::invalid_argument("aggregates: cylinder radius and height must be > 0");
    return {c->base_centre - Vec3(c->radius, c->radius, 0),
            c->base_centre + Vec3(c->radius, c->radius, c->height)};
  }
  const auto& b = std::get<FillBox>(region);
  if (!((b.hi - b.lo).array() > 0).all())
    throw std::invalid_argument("aggregates: box hi must exceed lo on every axis");
  return {b.lo, b.hi};
}

bool inside(const FillRegion& region, const Vec3& p) {
  if (const auto* c = std::get_if<FillCylinder>(&region)) {
    const Vec3 d = p - c->base_centre;
    return d.head<2>().squaredNorm() <= c->radius * c->radius && d.z() >= 0 && d.z() <= c->height;
  }
  const auto& b = std::get<FillBox>(region);
  return (p.array() >= b.lo.array()).all() && (p.array() <= b.hi.array()).all();
}

Vec3 random_point(const FillRegion& region, const Bounds& bb, std::mt19937_64& rng) {
  for (;;) {  // rejection from the bounding box (pi/4 acceptance for a cylinder)
    const Vec3 p(bb.lo.x() + (bb.hi.x() - bb.lo.x()) * uniform01(rng),
                 bb.lo.y() + (bb.hi.y() - bb.lo.y()) * uniform01(rng),
                 bb.lo.z() + (bb.hi.z() - bb.lo.z()) * uniform01(rng));
    if (inside(region, p)) return p;
  }
}

// Incremental uniform grid of the equivalent spheres placed so far.
class SphereGrid {
 public:
  SphereGrid(const Bounds& bb, double cell) : lo_(bb.lo), h_(cell) {
    const Vec3 ext = bb.hi - bb.lo;
    while ((ext / h_).array().floor().prod() > 4e6) h_ *= 1.26;  // memory cap; wider is correct
    for (int a = 0; a < 3; ++a) n_[a] = static_cast<int>(std::floor(ext[a] / h_)) + 1;
    cells_.resize(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2]);
  }
  // True if a sphere (p, r) keeps `gap` clear of every sphere in the grid.
  bool clear(const Vec3& p, double r, double gap) const {
    std::array<int, 3> c = coords(p);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const std::array<int, 3> q{c[0] + dx, c[1] + dy, c[2] + dz};
          if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= n_[0] || q[1] >= n_[1] || q[2] >= n_[2])
            continue;
          for (const std::uint32_t j : cells_[linear(q)]) {
            const double s = r + r_[j] + gap;
            if ((p - x_[j]).squaredNorm() < s * s) return false;
          }
        }
    return true;
  }
  void add(const Vec3& p, double r) {
    cells_[linear(coords(p))].push_back(static_cast<std::uint32_t>(x_.size()));
    x_.push_back(p);
    r_.push_back(r);
  }

 private:
  std::array<int, 3> coords(const Vec3& p) const {
    std::array<int, 3> c{};
    for (int a = 0; a < 3; ++a)
      c[a] = std::clamp(static_cast<int>(std::floor((p[a] - lo_[a]) / h_)), 0, n_[a] - 1);
    return c;
  }
  std::size_t linear(const std::array<int, 3>& q) const {
    return (static_cast<std::size_t>(q[2]) * n_[1] + q[1]) * n_[0] + q[0];
  }
  Vec3 lo_;
  double h_;
  std::array<int, 3> n_{};
  std::vector<std::vector<std::uint32_t>> cells_;
  std::vector<Vec3> x_;
  std::vector<double> r_;
};

}  // namespace

Mat3 random_rotation(std::mt19937_64& rng) {
  const double u1 = uniform01(rng), u2 = uniform01(rng), u3 = uniform01(rng);
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1), tau = 2 * std::numbers::pi;
  const Eigen::Quaterniond q(b * std::cos(tau * u3), a * std::sin(tau * u2), a * std::cos(tau * u2),
                             b * std::sin(tau * u3));  // (w, x, y, z), unit by construction
  return q.toRotationMatrix();
}

AggregateSet place_aggregates(const FillRegion& region, std::span<const SizeFraction> fractions,
                              std::span<const AggregateTemplate> templates,
                              const PlacementOptions& options, std::uint64_t seed) {
  const Bounds bb = bounds_of(region);
  if (templates.empty()) throw std::invalid_argument("aggregates: no templates");
  if (fractions.size() > 65535)
    throw std::invalid_argument("aggregates: more than 65535 fractions");
  if (!(options.gap >= 0) || !std::isfinite(options.gap))
    throw std::invalid_argument("aggregates: gap must be >= 0");
  if (options.max_attempts < 1)
    throw std::invalid_argument("aggregates: max_attempts must be >= 1");

  // Sizes and templates, fraction by fraction.
  AggregateSet all;
  auto sizes_rng = random_stream(seed, "aggregate sizes");
  for (std::size_t i = 0; i < fractions.size(); ++i) {
    for (std::size_t j = 0; j < fractions[i].count; ++j) {
      const double d = fractions[i].d1 + (fractions[i].d2 - fractions[i].d1) * uniform01(sizes_rng);
      const auto t = std::min(static_cast<std::size_t>(uniform01(sizes_rng) * templates.size()),
                              templates.size() - 1);
      all.size.push_back(d);
      all.shape.push_back(static_cast<std::uint32_t>(t));
      all.scale.push_back(d / templates[t].size(options.size_measure));
      all.fraction.push_back(static_cast<std::uint16_t>(i));
    }
  }
  const std::size_t n = all.size.size();
  std::vector<double> r_eq(n);
  double r_max = 0;
  for (std::size_t k = 0; k < n; ++k) {
    r_eq[k] = 0.5 * all.scale[k] * templates[all.shape[k]].equivalent_diameter();
    r_max = std::max(r_max, r_eq[k]);
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return r_eq[a] > r_eq[b]; });

  AggregateSet out;
  SphereGrid grid(bb, std::max(2 * r_max + options.gap, 1e-12));
  auto pos_rng = random_stream(seed, "aggregate positions");
  for (const std::size_t k : order) {
    const AggregateTemplate& t = templates[all.shape[k]];
    const double volume = t.volume * std::pow(all.scale[k], 3);
    bool placed = false;
    for (std::size_t attempt = 0; attempt < options.max_attempts && !placed; ++attempt) {
      const Vec3 c = random_point(region, bb, pos_rng);
      const Mat3 rot = random_rotation(pos_rng);
      if (!grid.clear(c, r_eq[k], options.gap)) continue;
      if (options.boundary == AggregateBoundary::kInside) {
        const bool all_in = std::all_of(t.vertices.begin(), t.vertices.end(), [&](const Vec3& v) {
          return inside(region, c + all.scale[k] * (rot * v));
        });
        if (!all_in) continue;
      }
      grid.add(c, r_eq[k]);
      out.centre.push_back(c);
      out.rotation.push_back(rot);
      out.scale.push_back(all.scale[k]);
      out.size.push_back(all.size[k]);
      out.shape.push_back(all.shape[k]);
      out.fraction.push_back(all.fraction[k]);
      out.placed_volume += volume;
      placed = true;
    }
    if (!placed) {
      ++out.failed;
      out.failed_volume += volume;
    }
  }
  return out;
}

}  // namespace fragdem::genesis
