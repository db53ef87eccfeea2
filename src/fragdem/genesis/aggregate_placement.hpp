// Sizes, positions and orientations of the coarse aggregates of a specimen (seed sec. 6.3.3,
// steps 2-3): for each size fraction of aggregate_grading.hpp, n_i sizes uniform in [d_1i, d_2i]
// and a template drawn uniformly for each; then, largest first, random sequential addition of
// their equivalent spheres (the sphere of the aggregate's volume) without overlap, as the seed's
// MATLAB step ("non-overlapping spheres ... Each sphere ... corresponds to an aggregate of
// specific volume"); each sphere then becomes its template, scaled and turned by a uniform random
// rotation (Shoemake 1992, "Uniform random rotations", Graphics Gems III pp. 124-132: the unit
// quaternion (sqrt(1-u1) sin 2 pi u2, sqrt(1-u1) cos 2 pi u2, sqrt(u1) sin 2 pi u3,
// sqrt(u1) cos 2 pi u3) of three uniforms is uniform on SO(3)).
//
// As in the seed, the shapes may then overlap a little (an elongated shape reaches beyond its
// equivalent sphere); a sphere of mortar in an overlap is given to the aggregate placed first
// (aggregate_labels.hpp counts them).
//
// Boundary (AggregateBoundary):
//   kCut    (seed: "some aggregate fractions may be outside of the boundary of the specimen")
//           the centre is uniform in the specimen region and the shape is cut by the boundary;
//   kInside the whole hull stays in the region: a region is convex and so is a hull, so all
//           its vertices inside suffice (tested per attempt, after the rotation).
// Draws: random_stream(seed, "aggregate sizes") for sizes and templates (fractions in order),
// random_stream(seed, "aggregate positions") for centres and rotations.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "fragdem/genesis/aggregate_grading.hpp"
#include "fragdem/genesis/aggregate_template.hpp"
#include "fragdem/genesis/random_fill.hpp"

namespace fragdem::genesis {

enum class AggregateBoundary { kCut, kInside };

struct PlacementOptions {
  AggregateBoundary boundary = AggregateBoundary::kCut;
  SizeMeasure size_measure = SizeMeasure::kSieve;  // what the grading's sizes mean
  double gap = 0;                                  // clearance between equivalent spheres [m], >= 0
  std::size_t max_attempts = 5000;  // position draws per aggregate before it is given up
};

// Aggregate k occupies { centre[k] + scale[k] * rotation[k] * p : template shape[k] contains p }.
struct AggregateSet {
  std::vector<Vec3> centre;          // [m]
  std::vector<Mat3> rotation;        // template frame -> specimen frame
  std::vector<double> scale;         // [m]: sieve size b (template lengths are in units of b)
  std::vector<double> size;          // d [m] drawn from the fraction (= scale for kSieve)
  std::vector<std::uint32_t> shape;  // template index
  std::vector<std::uint16_t> fraction;
  std::size_t failed = 0;    // aggregates given up after max_attempts
  double failed_volume = 0;  // their volume [m^3]
  double placed_volume = 0;  // sum of the placed aggregates' volumes [m^3]

  [[nodiscard]] std::size_t count() const { return centre.size(); }
};

// A uniform random rotation matrix (Shoemake 1992).
Mat3 random_rotation(std::mt19937_64& rng);

// Throws std::invalid_argument for an invalid region, option, empty template list, or more than
// 65535 fractions.
AggregateSet place_aggregates(const FillRegion& region, std::span<const SizeFraction> fractions,
                              std::span<const AggregateTemplate> templates,
                              const PlacementOptions& options, std::uint64_t seed);

}  // namespace fragdem::genesis
