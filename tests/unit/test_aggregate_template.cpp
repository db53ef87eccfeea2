// Aggregate templates: the hull's inside test against an independent ray-casting count over its
// triangles, volumes of known solids and by Monte Carlo, and the minimum bounding box.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "fragdem/genesis/aggregate_template.hpp"
#include "fragdem/genesis/synthetic_aggregates.hpp"

namespace fragdem::genesis {

namespace {

// Parity of the crossings of the ray p + t e_x, t > 0, with the triangles: odd = inside.
// Vertices are generic, so the ray meets no edge or vertex for almost every p.
bool inside_by_rays(const AggregateTemplate& t, const Vec3& p) {
  int crossings = 0;
  for (const auto& tri : t.triangles) {
    const Vec3 &a = t.vertices[tri[0]], &b = t.vertices[tri[1]], &c = t.vertices[tri[2]];
    // Barycentric coordinates of (p.y, p.z) in the triangle's projection on the y-z plane.
    const double d = (b.y() - a.y()) * (c.z() - a.z()) - (c.y() - a.y()) * (b.z() - a.z());
    if (d == 0) continue;  // edge-on to the ray
    const double u = ((p.y() - a.y()) * (c.z() - a.z()) - (c.y() - a.y()) * (p.z() - a.z())) / d;
    const double v = ((b.y() - a.y()) * (p.z() - a.z()) - (p.y() - a.y()) * (b.z() - a.z())) / d;
    if (u < 0 || v < 0 || u + v > 1) continue;
    const double x = a.x() + u * (b.x() - a.x()) + v * (c.x() - a.x());  // crossing point
    if (x > p.x()) ++crossings;
  }
  return crossings % 2 == 1;
}

double distance_to_planes(const AggregateTemplate& t, const Vec3& p) {
  double d = 1e300;
  for (std::size_t k = 0; k < t.plane_h.size(); ++k) {
    d = std::min(d, std::abs(t.plane_nx[k] * p.x() + t.plane_ny[k] * p.y() + t.plane_nz[k] * p.z() -
                             t.plane_h[k]));
  }
  return d;
}

std::vector<Vec3> box_points(const Vec3& edges, const Mat3& rot, const Vec3& shift) {
  std::vector<Vec3> p;
  for (int i = 0; i < 8; ++i) {
    const Vec3 s((i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5);
    p.push_back(rot * s.cwiseProduct(edges) + shift);
  }
  p.push_back(shift);  // an interior point: not on the hull
  return p;
}

const std::vector<SyntheticAggregate>& shapes() {
  static const auto s = synthetic_aggregates(6, 6);  // classes E, P, E, O, E, B
  return s;
}

}  // namespace

TEST(AggregateTemplate, InsideTestAgreesWithRayCasting) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const std::size_t k : {0u, 1u, 3u, 5u}) {  // equant, elongated, flat, bladed
    const AggregateTemplate& t = shapes()[k].shape;
    Vec3 lo = t.vertices[0], hi = t.vertices[0];
    for (const Vec3& v : t.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    const Vec3 mid = 0.5 * (lo + hi), half = 0.55 * (hi - lo);
    int inside = 0, checked = 0;
    for (int i = 0; i < 10000; ++i) {
      const Vec3 p = mid + Vec3(u(rng), u(rng), u(rng)).cwiseProduct(half);
      if (distance_to_planes(t, p) < 1e-7)
        continue;  // on a facet (within the merge band): either answer is right
      ++checked;
      const bool in = t.contains(p);
      inside += in ? 1 : 0;
      ASSERT_EQ(in, inside_by_rays(t, p)) << t.name << " point " << p.transpose();
    }
    EXPECT_GT(checked, 9990);
    EXPECT_GT(inside, 1000) << t.name;  // both answers exercised
    EXPECT_LT(inside, 9000) << t.name;
  }
}

TEST(AggregateTemplate, VerticesScaledInAndOut) {
  for (const auto& s : shapes()) {
    for (const Vec3& v : s.shape.vertices) {
      EXPECT_TRUE(s.shape.contains(0.999 * v));
      EXPECT_FALSE(s.shape.contains(1.001 * v));
    }
  }
}

TEST(AggregateTemplate, VolumeMatchesMonteCarlo) {
  // The volume comes from the hull's triangles (divergence theorem); the count from the
  // half-space test, which InsideTestAgreesWithRayCasting checks against the triangles.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const auto& s : shapes()) {
    const AggregateTemplate& t = s.shape;
    const double r = t.bounding_radius;
    const int n = 200000;
    int in = 0;
    for (int i = 0; i < n; ++i) in += t.contains(r * Vec3(u(rng), u(rng), u(rng))) ? 1 : 0;
    const double p = static_cast<double>(in) / n, cube = 8 * r * r * r;
    const double sigma = cube * std::sqrt(p * (1 - p) / n);
    EXPECT_NEAR(t.volume, cube * p, 4 * sigma) << t.name;
    EXPECT_LT(sigma, 0.01 * t.volume);
  }
}

TEST(AggregateTemplate, OctahedronAndRotatedBoxHaveExactVolume) {
  const Mat3 rot = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  std::vector<Vec3> octa;
  for (int a = 0; a < 3; ++a)
    for (const double s : {-1.0, 1.0}) octa.push_back(rot * (s * Vec3::Unit(a)) + Vec3(5, -2, 1));
  const AggregateTemplate o = make_aggregate_template(octa, "octahedron");
  EXPECT_NEAR(o.volume * std::pow(o.source_sieve_size, 3), 4.0 / 3.0, 1e-12);
  EXPECT_EQ(o.vertices.size(), 6u);
  EXPECT_EQ(o.plane_h.size(), 8u);
  EXPECT_NEAR(o.inscribed_radius * o.source_sieve_size, 1 / std::sqrt(3.0), 1e-12);  // centred

  // A 3 x 2 x 1 brick: sieve size 2, EI = 2/3, FI = 1/2, V / b^3 = 6 / 8.
  const AggregateTemplate b =
      make_aggregate_template(box_points({3, 2, 1}, rot, {1, 1, 1}), "brick");
  EXPECT_NEAR(b.source_sieve_size, 2, 1e-6);
  EXPECT_NEAR(b.elongation(), 2.0 / 3.0, 1e-6);
  EXPECT_NEAR(b.flatness(), 0.5, 1e-6);
  EXPECT_NEAR(b.volume, 0.75, 1e-6);
  EXPECT_EQ(b.vertices.size(), 8u);  // the interior point is not a hull vertex
  EXPECT_EQ(b.plane_h.size(), 6u);   // coplanar triangles merged
  EXPECT_NEAR(b.equivalent_diameter(), std::cbrt(6 * 0.75 / std::numbers::pi), 1e-6);
  EXPECT_DOUBLE_EQ(b.size(SizeMeasure::kSieve), 1.0);
  const Vec3 along_a = b.box_axes.col(2), along_c = b.box_axes.col(0);  // half-lengths 0.75, 0.25
  EXPECT_TRUE(b.contains(0.74 * along_a));
  EXPECT_FALSE(b.contains(0.76 * along_a));
  EXPECT_TRUE(b.contains(0.24 * along_c));
  EXPECT_FALSE(b.contains(0.26 * along_c));
}

TEST(AggregateTemplate, BadCloudsAreRejected) {
  std::vector<Vec3> flat;
  for (int i = 0; i < 20; ++i) flat.emplace_back(std::cos(i), std::sin(i * 1.3), 0);
  EXPECT_THROW(make_aggregate_template(flat, "flat"), std::invalid_argument);
  const std::vector<Vec3> three{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_THROW(make_aggregate_template(three, "three"), std::invalid_argument);
  std::vector<Vec3> line;
  for (int i = 0; i < 10; ++i) line.emplace_back(i, 2 * i, 3 * i);
  EXPECT_THROW(make_aggregate_template(line, "line"), std::invalid_argument);
}

}  // namespace fragdem::genesis
