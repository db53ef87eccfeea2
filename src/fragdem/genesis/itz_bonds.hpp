// The interfacial transition zone (ITZ) as missing bonds (seed sec. 6.4.2: "we removed 20 % of
// the displacement softening contact bonds between aggregate particles and mortar particles";
// sec. 6.5.1: the contact ratio alpha = bonds kept at the interfaces / interfacial contacts,
// calibrated at alpha = 0.8).
//
// Zones, from the sphere labels of aggregate_labels.hpp (-1 = mortar):
//   kMortar     both spheres mortar;
//   kAggregate  both in the same aggregate (the aggregate's own bonds);
//   kInterface  mortar-aggregate, and aggregate-aggregate between two different aggregates
//               (two aggregates touching is still a cement-paste interface, not rock).
// Only interface bonds are removed.  Exactly round(alpha N_I) of the N_I interface bonds are
// kept, a uniformly random subset (partial Fisher-Yates shuffle).  Bernoulli draws would make
// the kept ratio itself random (standard deviation sqrt(alpha (1 - alpha) / N_I), 0.6 % for
// N_I = 4000), and alpha is the parameter of the seed's sensitivity study (figs. 6.21-6.22): every
// replica of a given alpha should have that alpha, with only the positions of the gaps random.
// Draws: random_stream(seed, "itz bonds").
#pragma once
#include <cstdint>
#include <span>
#include <vector>

namespace fragdem::genesis {

enum class BondZone : std::uint8_t { kMortar, kAggregate, kInterface };

struct ItzBonds {
  std::vector<BondZone> zone;      // per bond
  std::vector<std::uint8_t> keep;  // per bond: 1 kept, 0 removed (interface bonds only)
  std::size_t mortar = 0, aggregate = 0, interface = 0;
  std::size_t interface_between_aggregates = 0;  // of `interface`: two different aggregates
  std::size_t interface_kept = 0;                // round(alpha * interface)
};

// bond_a[j], bond_b[j]: sphere indices into `labels`.  alpha in [0, 1].
// Throws std::invalid_argument for unequal lengths, an index out of range, or a bad alpha.
ItzBonds itz_bonds(std::span<const std::uint32_t> bond_a, std::span<const std::uint32_t> bond_b,
                   std::span<const std::int32_t> labels, double alpha, std::uint64_t seed);

}  // namespace fragdem::genesis
