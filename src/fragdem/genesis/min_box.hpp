// Approximate minimum-volume bounding box of a convex point set (an aggregate template's hull
// vertices), for its sieve size and its Zingg ratios.
//
// A box that encloses a convex polyhedron with least volume has at least two adjacent faces
// flush with edges of the hull (O'Rourke 1985, Int. J. Comput. Inf. Sci. 14(3):183-199); the
// exact O(n^3) algorithm is not worth it for a size measure.  Instead: every hull facet normal in
// turn is taken as one box axis, with the other two from the least-area rectangle around the
// points projected on the facet's plane (exact: a side of that rectangle lies along an edge of
// the projected hull, Freeman & Shapira 1975) -- the best box with a face flush with a facet; the
// principal axes of the points are one more start; the best box is then refined by a pattern
// search over rotations (+-step about each box axis, step halved from 1 degree to 1e-7 rad while
// nothing improves).  Deterministic: no random starts.
// (measure/particle_shape.hpp has a CGAL-based search for clusters of spheres; genesis cannot use
// measure, a sibling module, and this one needs no CGAL.)
#pragma once
#include <span>

#include "fragdem/core/vec3.hpp"

namespace fragdem::genesis {

struct OrientedBox {
  Mat3 axes = Mat3::Identity();  // column k: unit direction of extents[k]
  Vec3 extents = Vec3::Zero();   // edge lengths, ascending: c <= b <= a (short, intermediate, long)
  Vec3 centre = Vec3::Zero();    // centre of the box
};

// `points`: at least 4, spanning a volume; `facet_normals`: unit normals of their hull (may be
// empty: the principal axes alone start the search).
OrientedBox min_volume_box(std::span<const Vec3> points, std::span<const Vec3> facet_normals);

}  // namespace fragdem::genesis
