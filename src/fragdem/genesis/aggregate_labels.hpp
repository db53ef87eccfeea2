// Which mortar spheres become aggregate (seed sec. 6.3.3, step 4: "loop through all spherical
// elements ... and check whether they belong to an aggregate or not"): sphere i belongs to
// aggregate k when its centre x_i lies in the aggregate's hull,
//   p = R_k^T (x_i - c_k) / s_k  inside template shape_k   (AggregateTemplate::contains).
// The aggregates are binned once into a uniform grid by their bounding spheres (each into every
// cell its bounding box touches); a query visits the candidates of its own cell only, in
// aggregate order, so an overlap goes to the aggregate placed first (the largest).  No allocation
// per query.
//
// Volume fraction: (volume of the spheres inside aggregates) / (volume of all spheres).  The seed
// uses the ratio of sphere COUNTS; with a size ratio of 1.66 (volumes 1 : 4.6) the two agree only
// if sizes are spread alike in mortar and aggregates, which compaction near walls and the
// boundary cut need not give, while the volume ratio is the quantity eta stands for.  Both are
// reported.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "fragdem/genesis/aggregate_placement.hpp"

namespace fragdem::genesis {

struct AggregateLabels {
  std::vector<std::int32_t> label;        // per sphere: aggregate index, -1 = mortar
  std::vector<std::uint32_t> spheres_in;  // per aggregate: number of spheres it took
  std::size_t aggregate_spheres = 0;      // spheres with label >= 0
  std::size_t contested = 0;              // spheres whose centre lies in two or more aggregates
  double sphere_volume = 0;               // sum 4/3 pi r^3 over all spheres [m^3]
  double aggregate_volume = 0;            // the same over spheres with label >= 0 [m^3]

  [[nodiscard]] double volume_fraction() const {
    return sphere_volume > 0 ? aggregate_volume / sphere_volume : 0;
  }
  [[nodiscard]] double count_fraction() const {
    return label.empty()
               ? 0
               : static_cast<double>(aggregate_spheres) / static_cast<double>(label.size());
  }
};

// Throws std::invalid_argument if centres and radii differ in length, or a shape index is out of
// range of `templates`.
AggregateLabels label_spheres(std::span<const Vec3> centres, std::span<const double> radii,
                              const AggregateSet& aggregates,
                              std::span<const AggregateTemplate> templates);

}  // namespace fragdem::genesis
