#include "fragdem/genesis/convex_hull.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <stdexcept>
#include <string>

namespace fragdem::genesis {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

}  // namespace

ConvexHull convex_hull(std::span<const Vec3> points) {
  if (points.size() < 4) {
    throw std::invalid_argument("a closed surface needs at least 4 points, got " +
                                std::to_string(points.size()));
  }
  std::vector<Point> pts;
  pts.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      throw std::invalid_argument("point " + std::to_string(i + 1) + " is not finite");
    }
    pts.emplace_back(points[i].x(), points[i].y(), points[i].z());
  }
  Mesh mesh;
  CGAL::convex_hull_3(pts.begin(), pts.end(), mesh);
  if (!CGAL::is_closed(mesh) || mesh.number_of_faces() < 4) {
    throw std::invalid_argument(
        "the points span no volume (all on one plane or line): expected a 3-D cloud");
  }
  ConvexHull hull;
  hull.vertices.reserve(mesh.number_of_vertices());
  std::vector<std::uint32_t> index(mesh.num_vertices(), 0);
  for (const auto v : mesh.vertices()) {
    index[v.idx()] = static_cast<std::uint32_t>(hull.vertices.size());
    const Point& p = mesh.point(v);
    hull.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  hull.triangles.reserve(mesh.number_of_faces());
  for (const auto f : mesh.faces()) {
    std::array<std::uint32_t, 3> t{};
    int k = 0;
    for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      if (k == 3) throw std::logic_error("convex_hull: CGAL returned a non-triangular facet");
      t[static_cast<std::size_t>(k++)] = index[v.idx()];
    }
    hull.triangles.push_back(t);
  }
  // Coplanar or collinear input comes back as a flat or empty mesh: reject it by its volume
  // relative to the cube of the cloud's extent (a slab 1e-9 of its size thick is flat).
  Vec3 lo = points[0], hi = points[0];
  for (const Vec3& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double extent = (hi - lo).maxCoeff();
  double six_volume = 0;
  for (const auto& t : hull.triangles) {
    six_volume += hull.vertices[t[0]].dot(hull.vertices[t[1]].cross(hull.vertices[t[2]]));
  }
  if (!(extent > 0) || !(six_volume > 6e-9 * extent * extent * extent)) {
    throw std::invalid_argument(
        "the points span no volume (all on one plane or line): expected a 3-D cloud");
  }
  return hull;
}

}  // namespace fragdem::genesis
