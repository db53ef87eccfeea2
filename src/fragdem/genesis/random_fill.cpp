#include "fragdem/genesis/random_fill.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

#include "fragdem/core/random.hpp"

namespace fragdem::genesis {

namespace {

void validate_region(const FillRegion& region) {
  if (const auto* c = std::get_if<FillCylinder>(&region)) {
    if (!c->base_centre.allFinite() || !(std::isfinite(c->radius) && c->radius > 0) ||
        !(std::isfinite(c->height) && c->height > 0)) {
      throw std::invalid_argument(
          "random_fill: the cylinder needs a finite base centre, radius > 0 and height > 0");
    }
  } else {
    const auto& b = std::get<FillBox>(region);
    if (!b.lo.allFinite() || !b.hi.allFinite() || !(b.hi.array() > b.lo.array()).all()) {
      throw std::invalid_argument(
          "random_fill: the box needs finite corners with hi > lo on every axis");
    }
  }
}

void validate_options(const FillOptions& o) {
  if (!(std::isfinite(o.min_gap) && o.min_gap >= 0)) {
    throw std::invalid_argument("random_fill: min_gap must be finite and >= 0, got " +
                                std::to_string(o.min_gap));
  }
  if (o.max_attempts < 1) throw std::invalid_argument("random_fill: max_attempts must be >= 1");
}

double sphere_volume(double d) { return std::numbers::pi / 6 * d * d * d; }

// Centre draws uniform over the positions where a sphere of radius r keeps clearance g inside the
// region. Returns false (and draws nothing) when no such position exists.
class CentreSampler {
 public:
  CentreSampler(const FillRegion& region, double r, double g) : region_(region), inset_(r + g) {}

  [[nodiscard]] bool fits() const {
    if (const auto* c = std::get_if<FillCylinder>(&region_)) {
      return c->radius >= inset_ && c->height >= 2 * inset_;
    }
    const auto& b = std::get<FillBox>(region_);
    return ((b.hi - b.lo).array() >= 2 * inset_).all();
  }

  Vec3 draw(std::mt19937_64& rng) const {
    if (const auto* c = std::get_if<FillCylinder>(&region_)) {
      // Uniform over a disc: rho = R' sqrt(u) makes the area below rho proportional to u.
      const double rho = (c->radius - inset_) * std::sqrt(uniform01(rng));
      const double theta = 2 * std::numbers::pi * uniform01(rng);
      const double z = inset_ + (c->height - 2 * inset_) * uniform01(rng);
      return c->base_centre + Vec3(rho * std::cos(theta), rho * std::sin(theta), z);
    }
    const auto& b = std::get<FillBox>(region_);
    Vec3 x;
    for (int a = 0; a < 3; ++a) {
      x[a] = b.lo[a] + inset_ + (b.hi[a] - b.lo[a] - 2 * inset_) * uniform01(rng);
    }
    return x;
  }

 private:
  const FillRegion& region_;
  double inset_;  // r + g [m]
};

// Grid of cells over the region's bounding box, at least `min_cell` wide, filled as spheres are
// placed (a per-cell linked list). Spheres closer than min_cell lie in neighbouring cells.
class GrowingCellGrid {
 public:
  GrowingCellGrid(const Vec3& lo, const Vec3& hi, double min_cell, std::size_t expected) : lo_(lo) {
    const Vec3 extent = hi - lo;
    double h = std::max(min_cell, 1e-12 * extent.maxCoeff());
    // Cap the cell count near 4 per sphere: a huge region with few spheres costs no memory.
    const double max_cells = 4.0 * static_cast<double>(expected) + 64.0;
    for (;;) {
      std::array<double, 3> n{};
      for (int a = 0; a < 3; ++a) n[a] = std::max(1.0, std::floor(extent[a] / h));
      if (n[0] * n[1] * n[2] <= max_cells) {
        for (int a = 0; a < 3; ++a) {
          dims_[a] = static_cast<int>(n[a]);
          width_[a] = extent[a] / n[a];  // >= h >= min_cell
        }
        break;
      }
      h *= 1.26;  // ~2^(1/3): halves the cell count per step
    }
    head_.assign(static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2], kNone);
  }

  void insert(const Vec3& x, std::uint32_t i) {
    const std::size_t l = linear(coords(x));
    next_.resize(std::max<std::size_t>(next_.size(), i + 1), kNone);
    next_[i] = head_[l];
    head_[l] = i;
  }

  // True if f(j) is true for some sphere j in the 27 cells around x's cell.
  template <class F>
  [[nodiscard]] bool any_near(const Vec3& x, F&& f) const {
    const auto c = coords(x);
    for (int dz = -1; dz <= 1; ++dz) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const std::array<int, 3> q{c[0] + dx, c[1] + dy, c[2] + dz};
          if (!inside(q)) continue;
          for (std::uint32_t j = head_[linear(q)]; j != kNone; j = next_[j]) {
            if (f(j)) return true;
          }
        }
      }
    }
    return false;
  }

 private:
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

  [[nodiscard]] std::array<int, 3> coords(const Vec3& x) const {
    std::array<int, 3> c{};
    for (int a = 0; a < 3; ++a) {
      const double f = std::floor((x[a] - lo_[a]) / width_[a]);
      c[a] = static_cast<int>(std::clamp(f, 0.0, static_cast<double>(dims_[a] - 1)));
    }
    return c;
  }
  [[nodiscard]] bool inside(const std::array<int, 3>& q) const {
    for (int a = 0; a < 3; ++a) {
      if (q[a] < 0 || q[a] >= dims_[a]) return false;
    }
    return true;
  }
  [[nodiscard]] std::size_t linear(const std::array<int, 3>& q) const {
    return (static_cast<std::size_t>(q[2]) * dims_[1] + static_cast<std::size_t>(q[1])) * dims_[0] +
           static_cast<std::size_t>(q[0]);
  }

  Vec3 lo_;
  std::array<int, 3> dims_{1, 1, 1};
  std::array<double, 3> width_{1, 1, 1};
  std::vector<std::uint32_t> head_;  // first sphere of each cell, or kNone
  std::vector<std::uint32_t> next_;  // next sphere in the same cell, or kNone
};

std::pair<Vec3, Vec3> bounding_box(const FillRegion& region) {
  if (const auto* c = std::get_if<FillCylinder>(&region)) {
    const Vec3 half(c->radius, c->radius, 0);
    return {c->base_centre - half, c->base_centre + half + Vec3(0, 0, c->height)};
  }
  const auto& b = std::get<FillBox>(region);
  return {b.lo, b.hi};
}

RandomFillResult place(const FillRegion& region, std::vector<double> diameters,
                       const FillOptions& options, std::mt19937_64& rng) {
  if (diameters.size() > std::numeric_limits<std::uint32_t>::max() - 1) {
    throw std::invalid_argument("random_fill: more than 2^32 - 2 spheres");
  }
  for (double d : diameters) {
    if (!(std::isfinite(d) && d > 0)) {
      throw std::invalid_argument("random_fill: diameters must be finite and > 0, got " +
                                  std::to_string(d));
    }
  }
  std::sort(diameters.begin(), diameters.end(), std::greater<>());  // largest first, see header

  const double g = options.min_gap;
  const double d_max = diameters.empty() ? 0.0 : diameters.front();
  const auto [lo, hi] = bounding_box(region);
  GrowingCellGrid grid(lo, hi, d_max + g, diameters.size());

  RandomFillResult out;
  out.centres.reserve(diameters.size());
  out.radii.reserve(diameters.size());
  double solid = 0;
  for (double d : diameters) {
    const double r = d / 2;
    const CentreSampler sampler(region, r, g);
    bool placed = false;
    if (sampler.fits()) {
      for (std::size_t attempt = 0; attempt < options.max_attempts && !placed; ++attempt) {
        const Vec3 x = sampler.draw(rng);
        const bool overlaps = grid.any_near(x, [&](std::uint32_t j) {
          const double reach = r + out.radii[j] + g;
          return (x - out.centres[j]).squaredNorm() < reach * reach;
        });
        if (overlaps) continue;
        grid.insert(x, static_cast<std::uint32_t>(out.centres.size()));
        out.centres.push_back(x);
        out.radii.push_back(r);
        solid += sphere_volume(d);
        placed = true;
      }
    }
    if (!placed) ++out.failed;
  }
  out.solid_fraction = solid / region_volume(region);
  return out;
}

std::vector<double> draw_diameters(const SizeDistribution& sizes, const FillTarget& target,
                                   double volume, std::mt19937_64& rng) {
  std::vector<double> d;
  if (const auto* n = std::get_if<GrainCount>(&target)) {
    if (n->count > std::numeric_limits<std::uint32_t>::max() - 1) {
      throw std::invalid_argument("random_fill: more than 2^32 - 2 spheres requested");
    }
    d.reserve(n->count);
    for (std::size_t i = 0; i < n->count; ++i) d.push_back(sizes.sample(rng));
    return d;
  }
  const double fraction = std::get<SolidFraction>(target).fraction;
  if (!(fraction > 0 && fraction < 1)) {
    throw std::invalid_argument("random_fill: target solid fraction must lie in (0, 1), got " +
                                std::to_string(fraction));
  }
  const double goal = fraction * volume;
  double total = 0;
  while (total < goal) {
    if (d.size() >= std::numeric_limits<std::uint32_t>::max() - 1) {
      throw std::invalid_argument(
          "random_fill: the solid fraction needs more than 2^32 - 2 spheres");
    }
    const double di = sizes.sample(rng);
    const double v = sphere_volume(di);
    if (total + v >= goal && (total + v - goal) > (goal - total)) break;  // nearer without it
    d.push_back(di);
    total += v;
  }
  return d;
}

}  // namespace

double region_volume(const FillRegion& region) {
  if (const auto* c = std::get_if<FillCylinder>(&region)) {
    return std::numbers::pi * c->radius * c->radius * c->height;
  }
  const auto& b = std::get<FillBox>(region);
  return (b.hi - b.lo).prod();
}

RandomFillResult random_fill(const FillRegion& region, std::span<const double> diameters,
                             const FillOptions& options, std::uint64_t seed) {
  validate_region(region);
  validate_options(options);
  std::mt19937_64 rng = random_stream(seed, "random fill");
  return place(region, std::vector<double>(diameters.begin(), diameters.end()), options, rng);
}

RandomFillResult random_fill(const FillRegion& region, const SizeDistribution& sizes,
                             const FillTarget& target, const FillOptions& options,
                             std::uint64_t seed) {
  validate_region(region);
  validate_options(options);
  sizes.validate();
  std::mt19937_64 rng = random_stream(seed, "random fill");
  std::vector<double> d = draw_diameters(sizes, target, region_volume(region), rng);
  return place(region, std::move(d), options, rng);
}

}  // namespace fragdem::genesis
