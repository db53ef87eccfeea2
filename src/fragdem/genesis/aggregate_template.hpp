// One aggregate shape (seed sec. 6.3.3: "20 representative aggregates" scanned by X-ray, their
// point clouds simplified): the convex hull of a point cloud, normalised so that aggregates of
// any size are this shape scaled.
//
// Surface: the convex hull (genesis/convex_hull.hpp).  Crushed-rock aggregates are close to
// convex; the hull fills the shallow surface pits of a scan, which a mortar sphere of ~1 mm could
// not resolve anyway.  A non-convex surface (e.g. an alpha shape or a Poisson reconstruction)
// would cost a point-in-mesh test (ray casting or winding numbers, O(facets) per query with no
// early exit, and robustness work for rays through edges) and a reconstruction parameter per scan;
// it is not offered.
//
// Normalisation: the hull's centroid is moved to the origin and lengths are divided by the
// template's sieve size, so a template has unit sieve size and every quantity below is a shape
// factor.  An aggregate of sieve size d is the template scaled by d.
//
// Size measure (what a grading curve's sieve size means for one particle): the intermediate edge
// b of the minimum-volume bounding box (genesis/min_box.hpp).  A particle passes a square sieve
// opening when its cross-section perpendicular to the longest axis fits through, and that cross-
// section is governed by b; the long axis a can pass lengthwise.  The equivalent-sphere diameter
// is kept as well (SizeMeasure::kEquivalentDiameter) for gradings stated by volume.
//
// Inside test, in the template's own frame: outside if |p| > R_out (bounding sphere), inside if
// |p| < R_in (the inscribed sphere about the centroid), else p is inside iff n_k . p <= h_k for
// every facet plane k (planes of coplanar hull triangles merged).  Planes are stored as four
// arrays (SoA); no allocation per query.
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "fragdem/core/vec3.hpp"

namespace fragdem::genesis {

enum class SizeMeasure {
  kSieve,               // intermediate edge b of the minimum bounding box (default)
  kEquivalentDiameter,  // diameter of the sphere of equal volume
};

struct AggregateTemplate {
  std::string name;                                     // source file stem, or generator name
  std::vector<Vec3> vertices;                           // hull vertices, normalised frame [-]
  std::vector<std::array<std::uint32_t, 3>> triangles;  // outward (counter-clockwise) triangles
  std::vector<double> plane_nx, plane_ny, plane_nz;     // unit outward facet normals n_k
  std::vector<double> plane_h;                          // h_k = n_k . x on facet k (> 0) [-]
  double bounding_radius = 0;                           // R_out = max |vertex| [-]
  double inscribed_radius = 0;                          // R_in = min h_k [-]
  double volume = 0;                                    // V / b^3: volume shape factor [-]
  Vec3 box_extents = Vec3::Zero();   // (c, b, a) / b of the minimum bounding box, b = 1 [-]
  Mat3 box_axes = Mat3::Identity();  // columns: directions of c, b, a
  double source_sieve_size = 0;      // b in the units of the source file

  [[nodiscard]] double equivalent_diameter() const;  // (6 V / pi)^(1/3) / b [-]
  [[nodiscard]] double size(SizeMeasure m) const;    // the size measure of the unit shape [-]
  [[nodiscard]] double elongation() const { return box_extents[1] / box_extents[2]; }  // b/a
  [[nodiscard]] double flatness() const { return box_extents[0] / box_extents[1]; }    // c/b

  // p in the normalised frame; points on the surface count as inside.
  [[nodiscard]] bool contains(const Vec3& p) const {
    const double r2 = p.squaredNorm();
    if (r2 > bounding_radius * bounding_radius) return false;
    if (r2 < inscribed_radius * inscribed_radius) return true;
    const std::size_t n = plane_h.size();
    for (std::size_t k = 0; k < n; ++k) {
      if (plane_nx[k] * p.x() + plane_ny[k] * p.y() + plane_nz[k] * p.z() > plane_h[k])
        return false;
    }
    return true;
  }
};

// Builds the template of a point cloud (any units).  Throws std::invalid_argument, saying what
// was expected, for fewer than 4 points, non-finite points, or a cloud without volume.
AggregateTemplate make_aggregate_template(std::span<const Vec3> points, std::string name);

}  // namespace fragdem::genesis
