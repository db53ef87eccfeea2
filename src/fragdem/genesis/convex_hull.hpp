// Convex hull of a 3-D point set, the closed surface of an aggregate template.  The only
// translation unit of genesis that includes CGAL (its templates compile slowly, and CI builds the
// project three times on two cores): CGAL::convex_hull_3 with exact predicates
// (Exact_predicates_inexact_constructions_kernel), so the hull is robust for coplanar and nearly
// coplanar points, which scanned and cut aggregate faces produce in numbers.
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "fragdem/core/vec3.hpp"

namespace fragdem::genesis {

struct ConvexHull {
  std::vector<Vec3> vertices;                           // hull vertices (a subset of the input)
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from outside
};

// Throws std::invalid_argument (a message saying what was expected) for fewer than 4 points,
// non-finite coordinates, or points that span no volume (all on one plane or line).
ConvexHull convex_hull(std::span<const Vec3> points);

}  // namespace fragdem::genesis
