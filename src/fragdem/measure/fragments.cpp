#include "fragdem/measure/fragments.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>
#include <stdexcept>

namespace fragdem::measure {
namespace {

// Disjoint-set forest over particle slots (Tarjan 1975).
class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n), size_(n, 1) {
    for (std::size_t i = 0; i < n; ++i) parent_[i] = static_cast<std::uint32_t>(i);
  }

  std::uint32_t find(std::uint32_t i) {
    std::uint32_t root = i;
    while (parent_[root] != root) root = parent_[root];
    while (parent_[i] != root) {  // path compression: every visited slot points at the root
      const std::uint32_t next = parent_[i];
      parent_[i] = root;
      i = next;
    }
    return root;
  }

  void unite(std::uint32_t i, std::uint32_t j) {
    i = find(i);
    j = find(j);
    if (i == j) return;
    if (size_[i] < size_[j]) std::swap(i, j);  // union by size keeps the trees shallow
    parent_[j] = i;
    size_[i] += size_[j];
  }

 private:
  std::vector<std::uint32_t> parent_;
  std::vector<std::uint32_t> size_;
};

void check_inputs(std::size_t n, std::span<const double> radius, std::span<const double> mass,
                  std::span<const std::uint32_t> a, std::span<const std::uint32_t> b,
                  double solid_fraction, std::span<const std::uint8_t> include) {
  if (radius.size() != n || mass.size() != n)
    throw std::invalid_argument(fmt::format(
        "find_fragments: x, radius and mass must have one entry per particle (got {}, {}, {})", n,
        radius.size(), mass.size()));
  if (!include.empty() && include.size() != n)
    throw std::invalid_argument(
        fmt::format("find_fragments: include has {} entries for {} particles", include.size(), n));
  if (a.size() != b.size())
    throw std::invalid_argument(fmt::format(
        "find_fragments: bond ends a and b differ in length ({} vs {})", a.size(), b.size()));
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k] >= n || b[k] >= n)
      throw std::invalid_argument(fmt::format(
          "find_fragments: bond {} joins slots {}-{}, beyond the {} particles", k, a[k], b[k], n));
  if (!(solid_fraction > 0.0 && solid_fraction <= 1.0))
    throw std::invalid_argument(
        fmt::format("find_fragments: solid_fraction {} outside (0, 1]", solid_fraction));
}

}  // namespace

double FragmentSet::largest_mass_fraction() const {
  if (fragments.empty() || !(total_mass > 0.0)) return 0.0;
  return fragments.front().mass / total_mass;
}

FragmentSet find_fragments(std::span<const Vec3> x, std::span<const double> radius,
                           std::span<const double> mass, std::span<const std::uint32_t> a,
                           std::span<const std::uint32_t> b, double solid_fraction,
                           std::span<const std::uint8_t> include) {
  const std::size_t n = x.size();
  check_inputs(n, radius, mass, a, b, solid_fraction, include);
  auto included = [&](std::uint32_t i) { return include.empty() || include[i] != 0; };

  UnionFind sets(n);
  for (std::size_t k = 0; k < a.size(); ++k)
    if (included(a[k]) && included(b[k])) sets.unite(a[k], b[k]);

  // Provisional fragments in order of their smallest member slot, which is the tie-break below.
  struct Accumulator {
    Fragment f;
    Vec3 mass_moment = Vec3::Zero();   // sum m_i x_i [kg m]
    Vec3 position_sum = Vec3::Zero();  // sum x_i [m], for massless fragments
    std::uint32_t first_slot = 0;
  };
  std::vector<Accumulator> acc;
  std::vector<std::int32_t> provisional(n, -1);  // root slot -> provisional index
  FragmentSet out;
  out.label_of.assign(n, -1);
  for (std::uint32_t i = 0; i < n; ++i) {
    if (!included(i)) continue;
    const std::uint32_t root = sets.find(i);
    if (provisional[root] < 0) {
      provisional[root] = static_cast<std::int32_t>(acc.size());
      acc.push_back({});
      acc.back().first_slot = i;
    }
    Accumulator& c = acc[static_cast<std::size_t>(provisional[root])];
    c.f.balls += 1;
    c.f.mass += mass[i];
    c.f.solid_volume += 4.0 / 3.0 * std::numbers::pi * radius[i] * radius[i] * radius[i];
    c.mass_moment += mass[i] * x[i];
    c.position_sum += x[i];
    out.label_of[i] = provisional[root];
    out.total_mass += mass[i];
  }

  // Largest mass first; equal masses keep the smallest-member-slot order (stable sort).
  std::vector<std::int32_t> order(acc.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<std::int32_t>(k);
  std::stable_sort(order.begin(), order.end(), [&](std::int32_t p, std::int32_t q) {
    return acc[static_cast<std::size_t>(p)].f.mass > acc[static_cast<std::size_t>(q)].f.mass;
  });
  std::vector<std::int32_t> final_label(acc.size());
  out.fragments.reserve(acc.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    Accumulator& c = acc[static_cast<std::size_t>(order[k])];
    final_label[static_cast<std::size_t>(order[k])] = static_cast<std::int32_t>(k);
    c.f.label = static_cast<std::int32_t>(k);
    c.f.centroid = c.f.mass > 0.0 ? Vec3(c.mass_moment / c.f.mass)
                                  : Vec3(c.position_sum / static_cast<double>(c.f.balls));
    c.f.equivalent_diameter =
        std::cbrt(6.0 * c.f.solid_volume / (std::numbers::pi * solid_fraction));
    out.fragments.push_back(c.f);
  }
  for (auto& label : out.label_of)
    if (label >= 0) label = final_label[static_cast<std::size_t>(label)];
  return out;
}

std::string fragments_csv(const FragmentSet& s) {
  std::string out = "label,balls,mass,solid_volume,equivalent_diameter,cx,cy,cz\n";
  auto inserter = std::back_inserter(out);
  for (const Fragment& f : s.fragments)
    fmt::format_to(inserter, "{},{},{},{},{},{},{},{}\n", f.label, f.balls, f.mass, f.solid_volume,
                   f.equivalent_diameter, f.centroid.x(), f.centroid.y(), f.centroid.z());
  return out;
}

}  // namespace fragdem::measure
