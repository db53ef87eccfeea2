#include "fragdem/genesis/itz_bonds.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "fragdem/core/random.hpp"

namespace fragdem::genesis {

ItzBonds itz_bonds(std::span<const std::uint32_t> bond_a, std::span<const std::uint32_t> bond_b,
                   std::span<const std::int32_t> labels, double alpha, std::uint64_t seed) {
  if (bond_a.size() != bond_b.size())
    throw std::invalid_argument("itz_bonds: bond_a and bond_b differ in length");
  if (!(alpha >= 0 && alpha <= 1))
    throw std::invalid_argument("itz_bonds: alpha must be in [0, 1]");
  ItzBonds out;
  out.zone.resize(bond_a.size());
  out.keep.assign(bond_a.size(), 1);
  std::vector<std::size_t> interface;
  for (std::size_t j = 0; j < bond_a.size(); ++j) {
    if (bond_a[j] >= labels.size() || bond_b[j] >= labels.size())
      throw std::invalid_argument("itz_bonds: bond " + std::to_string(j) +
                                  " names a sphere out of range");
    const std::int32_t la = labels[bond_a[j]], lb = labels[bond_b[j]];
    if (la < 0 && lb < 0) {
      out.zone[j] = BondZone::kMortar;
      ++out.mortar;
    } else if (la == lb) {
      out.zone[j] = BondZone::kAggregate;
      ++out.aggregate;
    } else {
      out.zone[j] = BondZone::kInterface;
      if (la >= 0 && lb >= 0) ++out.interface_between_aggregates;
      interface.push_back(j);
    }
  }
  out.interface = interface.size();
  out.interface_kept =
      static_cast<std::size_t>(std::llround(alpha * static_cast<double>(out.interface)));
  // The first interface_kept entries after a partial Fisher-Yates shuffle are a uniform subset;
  // the rest are removed.
  auto rng = random_stream(seed, "itz bonds");
  const std::size_t n = interface.size();
  for (std::size_t i = 0; i < out.interface_kept && i + 1 < n; ++i) {
    const auto j =
        i +
        std::min(static_cast<std::size_t>(uniform01(rng) * static_cast<double>(n - i)), n - i - 1);
    std::swap(interface[i], interface[j]);
  }
  for (std::size_t i = out.interface_kept; i < n; ++i) out.keep[interface[i]] = 0;
  return out;
}

}  // namespace fragdem::genesis
