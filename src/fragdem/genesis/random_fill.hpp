// Random loose placement of spheres without overlap: the first step of the oedometer specimen
// (seed sec. 4.5.1: "Particles are initially randomly generated in a cylinder that is 15 mm in
// diameter and 30 mm in height, and then subjected to free falling movement to the bottom of the
// cylinder"). Only the placement lives here; the deposition under gravity is a simulation stage.
//
// Method: random sequential addition (RSA). The diameters are drawn first, then sorted largest
// first, then placed one after another: each sphere's centre is drawn uniformly over the positions
// that keep it wholly inside the region, and kept at the first draw that overlaps no sphere placed
// before it; after max_attempts rejected draws the sphere is dropped and counted in `failed`.
// Largest first, because a big sphere needs a big hole: placed late, it finds almost none left,
// while small spheres still fit between big ones. This makes fills near RSA's jamming density
// (about 38 % for equal spheres in a large box) reachable; a loose fill for deposition (the seed's
// 15 x 30 mm cylinder holds about 23 % solid) places everything in a few draws per sphere.
// Overlap tests use a uniform grid of cells at least one maximal diameter plus the gap wide, so a
// candidate is tested against the spheres of its 27 neighbouring cells only (O(1) per draw).
//
// Clearance: with min_gap = g >= 0 every pair keeps |x_i - x_j| >= r_i + r_j + g, and every sphere
// keeps g from the region boundary (so a deposition stage starts with no contact at all).
//
// Reproducible: all draws (diameters, then positions) come from random_stream(seed, "random fill")
// through own transforms of the raw engine output, the same on every platform.
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <variant>
#include <vector>

#include "fragdem/core/vec3.hpp"
#include "fragdem/genesis/size_distribution.hpp"

namespace fragdem::genesis {

struct FillCylinder {               // axis along +z
  Vec3 base_centre = Vec3::Zero();  // [m] centre of the bottom face
  double radius = 0;                // R [m], > 0
  double height = 0;                // H [m], > 0
};

struct FillBox {
  Vec3 lo = Vec3::Zero();  // [m]
  Vec3 hi = Vec3::Zero();  // [m], > lo on every axis
};

using FillRegion = std::variant<FillCylinder, FillBox>;

// How many grains to draw from a distribution.
struct GrainCount {
  std::size_t count = 0;
};
// Draw until the drawn solid volume first reaches fraction * region volume; the grain that
// crosses the target is kept only if that leaves the total nearer the target.
struct SolidFraction {
  double fraction = 0;  // [-] in (0, 1)
};
using FillTarget = std::variant<GrainCount, SolidFraction>;

struct FillOptions {
  double min_gap = 0;               // g [m], >= 0: clearance between spheres and to the boundary
  std::size_t max_attempts = 1000;  // K >= 1: centre draws per sphere before it is given up
};

struct RandomFillResult {
  std::vector<Vec3> centres;  // [m] placed spheres, in placement order (largest first)
  std::vector<double> radii;  // [m] matching centres
  std::size_t failed = 0;     // spheres given up after K draws (or too big for the region)
  double solid_fraction = 0;  // [-] sum of placed sphere volumes / region volume
};

// Volume of the region [m^3]: pi R^2 H, or the box's product of edge lengths.
double region_volume(const FillRegion& region);

// Places the given diameters [m] (any order; each finite and > 0).
// Throws std::invalid_argument for an invalid region, diameter or option, or more than
// 2^32 - 1 spheres.
RandomFillResult random_fill(const FillRegion& region, std::span<const double> diameters,
                             const FillOptions& options, std::uint64_t seed);

// Draws the diameters from `sizes` (validated first) to meet `target`, then places them as above.
RandomFillResult random_fill(const FillRegion& region, const SizeDistribution& sizes,
                             const FillTarget& target, const FillOptions& options,
                             std::uint64_t seed);

}  // namespace fragdem::genesis
