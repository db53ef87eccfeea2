// Internal flaws of a crushable-grain cluster, made by deleting elementary balls (seed sec. 3.4).
//
// PorosityFlaws (sec. 3.4.1, 3.4.4): "porosity was created by removing randomly 10 % of the
//   elementary balls": exactly round(porosity * N) balls, chosen uniformly without replacement.
// ClusteredFlaws (sec. 3.4.2, 3.4.3): `count` flaws of n = balls_per_flaw balls each. For each flaw
//   a centre ball ("centroid ball") is drawn uniformly among the balls not yet removed, then
//   n <= 10: the centre and n - 1 of the remaining balls touching it, drawn at random ("deleting
//            (n - 1) balls in contact with each centroid ball"); if fewer than n - 1 touching balls
//            remain, all of them plus the nearest other remaining balls make up the n;
//   n > 10:  the n remaining balls nearest the centre, the centre included ("a spherical control
//            volume around the centroid balls ... increased until it contained the desired number
//            of elementary balls"); equal distances are broken by the lower index.
//   "Touching" means centres within 2r (1 + 1e-6): exact contacts of a lattice up to rounding,
//   far below the next HCP shell at 2 sqrt(2) r.
//   Flaws never share balls, so the total removed is always count * n.
// Porosity is reported as in sec. 3.4.4: "the percentage of elementary balls deleted".
//
// Draws come from random_stream(seed, "genesis.flaws") and an own unbiased bounded-integer rule
// (not std::uniform_int_distribution, whose algorithm differs between standard libraries), so a
// seed gives the same flaws on every platform.
#pragma once
#include <cstdint>
#include <span>
#include <variant>
#include <vector>

#include "fragdem/core/vec3.hpp"

namespace fragdem::genesis {

struct PorosityFlaws {
  double porosity = 0;  // [-] in [0, 1): fraction of the N balls removed, uniformly at random
};

struct ClusteredFlaws {
  int count = 0;           // number of flaws, >= 0
  int balls_per_flaw = 1;  // n >= 1: balls removed per flaw (n = 1: isolated single-ball voids)
};

using FlawSpec = std::variant<PorosityFlaws, ClusteredFlaws>;

struct FlawResult {
  std::vector<std::uint32_t> removed;  // sorted indices into the input
  double porosity = 0;                 // removed.size() / N (0 for an empty input)
};

// x: ball centres; ball_radius: r [m] of the (equal) balls, > 0 for ClusteredFlaws.
// Deterministic for a given seed. Throws std::invalid_argument when the target cannot be met:
// porosity outside [0, 1), count < 0, balls_per_flaw < 1, count * n > N, r <= 0 (clustered).
FlawResult make_flaws(std::span<const Vec3> x, double ball_radius, const FlawSpec& spec,
                      std::uint64_t seed);

// The kept centres in their original order. removed_sorted must be strictly increasing and < N.
std::vector<Vec3> remove_indices(std::span<const Vec3> x,
                                 std::span<const std::uint32_t> removed_sorted);

}  // namespace fragdem::genesis
