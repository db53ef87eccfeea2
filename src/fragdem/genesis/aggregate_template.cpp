#include "fragdem/genesis/aggregate_template.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

#include "fragdem/genesis/convex_hull.hpp"
#include "fragdem/genesis/min_box.hpp"

namespace fragdem::genesis {
namespace {

// Facets whose normals differ by under kSameNormal in 1 - cos(angle) and whose offsets differ by
// under kSameOffset (lengths in units of the bounding radius) are one plane.  The points of a
// flat face lie a rounding error off it, so the exact hull splits the face into sliver triangles
// whose computed normals scatter by ~1e-8; a 1e-7 band is far below the mortar sphere scale.
constexpr double kSameNormal = 1e-12;  // angle ~1.4e-6 rad
constexpr double kSameOffset = 1e-7;
constexpr std::size_t kBoxCandidates = 64;

// Volume and centroid of a closed triangulated surface (divergence theorem: a sum of signed
// tetrahedra from a reference point o inside, here the vertex mean).
void volume_centroid(const ConvexHull& h, double& volume, Vec3& centroid) {
  Vec3 o = Vec3::Zero();
  for (const Vec3& v : h.vertices) o += v;
  o /= static_cast<double>(h.vertices.size());
  volume = 0;
  Vec3 moment = Vec3::Zero();
  for (const auto& t : h.triangles) {
    const Vec3 a = h.vertices[t[0]] - o, b = h.vertices[t[1]] - o, c = h.vertices[t[2]] - o;
    const double v = a.dot(b.cross(c)) / 6.0;
    volume += v;
    moment += v * (a + b + c) / 4.0;
  }
  centroid = o + moment / volume;
}

// Facet planes, coplanar triangles merged, largest area first: a point outside is most likely
// beyond a large facet, so the half-space loop of contains() exits early.
void add_planes(AggregateTemplate& t) {
  std::vector<Vec3> normal;
  std::vector<double> offset, area;
  for (const auto& tri : t.triangles) {
    const Vec3& a = t.vertices[tri[0]];
    const Vec3 c = (t.vertices[tri[1]] - a).cross(t.vertices[tri[2]] - a);
    const Vec3 n = c.normalized();
    const double h = n.dot(a);
    std::size_t k = 0;
    while (k < normal.size() &&
           !(n.dot(normal[k]) > 1.0 - kSameNormal && std::abs(h - offset[k]) < kSameOffset))
      ++k;
    if (k == normal.size()) {
      normal.push_back(n);
      offset.push_back(h);
      area.push_back(0);
    }
    area[k] += 0.5 * c.norm();
  }
  std::vector<std::size_t> order(normal.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t i, std::size_t j) { return area[i] > area[j]; });
  for (const std::size_t k : order) {
    t.plane_nx.push_back(normal[k].x());
    t.plane_ny.push_back(normal[k].y());
    t.plane_nz.push_back(normal[k].z());
    t.plane_h.push_back(offset[k]);
  }
}

}  // namespace

double AggregateTemplate::equivalent_diameter() const {
  return std::cbrt(6.0 * volume / std::numbers::pi);
}

double AggregateTemplate::size(SizeMeasure m) const {
  return m == SizeMeasure::kSieve ? 1.0 : equivalent_diameter();
}

AggregateTemplate make_aggregate_template(std::span<const Vec3> points, std::string name) {
  ConvexHull hull = convex_hull(points);
  double volume = 0;
  Vec3 centroid = Vec3::Zero();
  volume_centroid(hull, volume, centroid);
  // Centred and scaled to unit bounding radius first, so the plane-merge tolerance is relative.
  double r0 = 0;
  for (Vec3& v : hull.vertices) {
    v -= centroid;
    r0 = std::max(r0, v.norm());
  }
  for (Vec3& v : hull.vertices) v /= r0;
  volume /= r0 * r0 * r0;

  AggregateTemplate t;
  t.name = std::move(name);
  t.vertices = std::move(hull.vertices);
  t.triangles = std::move(hull.triangles);
  add_planes(t);
  // The 64 largest facets (planes are sorted by area) as box candidates: a box face flush with
  // a small facet of a curved part is rarely the best, and the pattern search refines anyway.
  std::vector<Vec3> normals(std::min<std::size_t>(t.plane_h.size(), kBoxCandidates));
  for (std::size_t k = 0; k < normals.size(); ++k) {
    normals[k] = Vec3(t.plane_nx[k], t.plane_ny[k], t.plane_nz[k]);
  }
  const OrientedBox box = min_volume_box(t.vertices, normals);
  const double b = box.extents[1];
  t.source_sieve_size = b * r0;
  for (Vec3& v : t.vertices) v /= b;
  for (double& h : t.plane_h) h /= b;
  t.volume = volume / (b * b * b);
  t.box_extents = box.extents / b;
  t.box_axes = box.axes;
  t.bounding_radius = 0;
  for (const Vec3& v : t.vertices) t.bounding_radius = std::max(t.bounding_radius, v.norm());
  t.inscribed_radius = *std::min_element(t.plane_h.begin(), t.plane_h.end());
  return t;
}

}  // namespace fragdem::genesis
