#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "fragdem/measure/particle_shape.hpp"
#include "support/units.hpp"

namespace fragdem::measure {
namespace {

using test_support::kMm;

// An arbitrary proper rotation (no symmetry axis of the test bodies).
Mat3 arbitrary_rotation() {
  return (Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()) *
          Eigen::AngleAxisd(-1.3, Vec3(-2, 0.5, 1).normalized()))
      .toRotationMatrix();
}

// nx x ny x nz equal spheres of radius r touching along the grid lines, rotated and shifted.
struct Grid {
  std::vector<Vec3> c;
  std::vector<double> r;
  Vec3 centre;
};
Grid rotated_grid(int nx, int ny, int nz, double r, const Mat3& rot, const Vec3& shift) {
  Grid g;
  const Vec3 middle = r * Vec3(nx - 1, ny - 1, nz - 1);
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k) {
        g.c.push_back(rot * (2 * r * Vec3(i, j, k) - middle) + shift);
        g.r.push_back(r);
      }
  g.centre = shift;
  return g;
}

TEST(MinimumBoundingBox, SingleSphereIsACube) {
  const std::vector<Vec3> c{Vec3(1, 2, 3) * kMm};
  const std::vector<double> r{0.4 * kMm};
  const BoundingBox box = minimum_bounding_box(c, r);
  EXPECT_EQ(box.flatness(), 1.0);
  EXPECT_EQ(box.aspect(), 1.0);
  for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(box.extents[k], 0.8 * kMm);
  EXPECT_EQ(box.centre, c[0]);
}

TEST(MinimumBoundingBox, RotatedFourByTwoByOneGrid) {
  // Extents 2r n_i = 2r (1, 2, 4): FR = 1/2, AR = 4.  One flat layer: the centres alone are planar.
  const double r = 0.25 * kMm;
  const Grid g = rotated_grid(4, 2, 1, r, arbitrary_rotation(), Vec3(3, -1, 2) * kMm);
  const BoundingBox box = minimum_bounding_box(g.c, g.r);
  EXPECT_NEAR(box.extents[0] / (2 * r), 1.0, 1e-6);
  EXPECT_NEAR(box.extents[1] / (4 * r), 1.0, 1e-6);
  EXPECT_NEAR(box.extents[2] / (8 * r), 1.0, 1e-6);
  EXPECT_NEAR(box.flatness() / 0.5, 1.0, 1e-6);
  EXPECT_NEAR(box.aspect() / 4.0, 1.0, 1e-6);
  EXPECT_NEAR((box.centre - g.centre).norm() / r, 0.0, 1e-6);
  // The long edge follows the rotated grid's x axis (up to sign).
  EXPECT_NEAR(std::abs(box.axes.col(2).dot(arbitrary_rotation().col(0))), 1.0, 1e-9);
}

TEST(MinimumBoundingBox, RotatedThreeByThreeByTwoGrid) {
  // Extents 2r (2, 3, 3): FR = 2/3, AR = 3/2.
  const double r = 0.1 * kMm;
  const Mat3 rot = Eigen::AngleAxisd(2.1, Vec3(-1, 4, 2).normalized()).toRotationMatrix();
  const Grid g = rotated_grid(3, 3, 2, r, rot, Vec3(-5, 0, 1) * kMm);
  const BoundingBox box = minimum_bounding_box(g.c, g.r);
  EXPECT_NEAR(box.flatness() / (2.0 / 3.0), 1.0, 1e-6);
  EXPECT_NEAR(box.aspect() / 1.5, 1.0, 1e-6);
  EXPECT_NEAR(box.extents[0] / (4 * r), 1.0, 1e-6);
  EXPECT_NEAR(box.extents[2] / (6 * r), 1.0, 1e-6);
}

TEST(MinimumBoundingBox, TouchingDumbbell) {
  // Two touching spheres: box 2r x 2r x 4r, FR = 1, AR = 2.
  const double r = 0.3 * kMm;
  const Vec3 axis = Vec3(1, -2, 0.5).normalized();
  const std::vector<Vec3> c{-r * axis, r * axis};
  const std::vector<double> radii{r, r};
  const BoundingBox box = minimum_bounding_box(c, radii);
  EXPECT_NEAR(box.flatness(), 1.0, 1e-6);
  EXPECT_NEAR(box.aspect() / 2.0, 1.0, 1e-6);
  EXPECT_NEAR(box.extents[2] / (4 * r), 1.0, 1e-9);  // along the axis: exact extent
}

TEST(MinimumBoundingBox, RandomClusterBoxContainsItAndBeatsFixedFrames) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec3> c;
  std::vector<double> r;
  for (int i = 0; i < 12; ++i) {
    c.push_back(Vec3(2 * u(rng), u(rng), 0.5 * u(rng)) * kMm);
    r.push_back((0.3 + 0.1 * u(rng)) * kMm);
  }
  const BoundingBox box = minimum_bounding_box(c, r);
  // Every sphere lies inside the box (each box axis: the sphere's interval within the box's).
  for (std::size_t i = 0; i < c.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const double p = (c[i] - box.centre).dot(box.axes.col(k));
      EXPECT_LE(std::abs(p) + r[i], 0.5 * box.extents[k] * (1 + 1e-12));
    }
  EXPECT_NEAR((box.axes.transpose() * box.axes - Mat3::Identity()).norm(), 0.0, 1e-12);
  // Not larger than the box in the world frame or in 200 random frames.
  const auto volume_in = [&](const Mat3& axes) {
    double v = 1;
    for (int k = 0; k < 3; ++k) {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (std::size_t i = 0; i < c.size(); ++i) {
        lo = std::min(lo, c[i].dot(axes.col(k)) - r[i]);
        hi = std::max(hi, c[i].dot(axes.col(k)) + r[i]);
      }
      v *= hi - lo;
    }
    return v;
  };
  EXPECT_LE(box.volume(), volume_in(Mat3::Identity()) * (1 + 1e-12));
  for (int t = 0; t < 200; ++t) {
    const Mat3 q = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
    EXPECT_LE(box.volume(), volume_in(q) * (1 + 1e-12));
  }
  // Rotating and moving the cluster leaves the shape ratios unchanged.
  const Mat3 rot = arbitrary_rotation();
  std::vector<Vec3> moved;
  for (const Vec3& x : c) moved.push_back(rot * x + Vec3(1, 1, 1) * kMm);
  const BoundingBox again = minimum_bounding_box(moved, r);
  EXPECT_NEAR(again.volume() / box.volume(), 1.0, 1e-6);
  EXPECT_NEAR(again.flatness() / box.flatness(), 1.0, 1e-6);
  EXPECT_NEAR(again.aspect() / box.aspect(), 1.0, 1e-6);
}

TEST(EquivalentEllipsoid, SphereGivesItsDiameter) {
  const std::vector<Vec3> c{Vec3(0.5, -1, 2) * kMm};
  const std::vector<double> r{0.68 * kMm};
  const EquivalentEllipsoid e = equivalent_ellipsoid(c, r);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(e.diameters[k] / (1.36 * kMm), 1.0, 1e-12);
  EXPECT_NEAR(e.intermediate_diameter() / (1.36 * kMm), 1.0, 1e-12);
  // Bulk volume V / phi scales every diameter by phi^(-1/3).
  const EquivalentEllipsoid bulk = equivalent_ellipsoid(c, r, 0.5);
  EXPECT_NEAR(bulk.intermediate_diameter() / (1.36 * kMm), std::cbrt(2.0), 1e-12);
}

TEST(EquivalentEllipsoid, TouchingDumbbellByHand) {
  // Two spheres of radius r, centres L = 2r apart, unit density, m = 4/3 pi r^3 each.
  // About the centroid: sum x_axis^2 dm = 2 (m r^2/5 + m (L/2)^2),  sum x_perp^2 dm = 2 m r^2/5.
  // With M = 2m: a^2 = 5 (that)/M = r^2 + 5 L^2/4 = 6 r^2 along the axis, b^2 = c^2 = r^2.
  // Ellipsoid volume 4/3 pi sqrt(6) r^3 vs V = 8/3 pi r^3: scale s = (2/sqrt 6)^(1/3).
  const double r = 0.5 * kMm;
  const Vec3 axis = Vec3(0.3, 0.4, -1).normalized();
  const std::vector<Vec3> c{Vec3(1, 1, 1) * kMm - r * axis, Vec3(1, 1, 1) * kMm + r * axis};
  const std::vector<double> radii{r, r};
  const EquivalentEllipsoid e = equivalent_ellipsoid(c, radii);
  const double s = std::cbrt(2.0 / std::sqrt(6.0));
  EXPECT_NEAR(e.intermediate_diameter() / (2 * r * s), 1.0, 1e-12);
  EXPECT_NEAR(e.diameters[0] / (2 * r * s), 1.0, 1e-12);
  EXPECT_NEAR(e.diameters[2] / (2 * std::sqrt(6.0) * r * s), 1.0, 1e-12);
  EXPECT_NEAR(e.volume / (8.0 / 3.0 * std::numbers::pi * r * r * r), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(e.axes.col(2).dot(axis)), 1.0, 1e-12);
}

TEST(ParticleShape, FragmentsOfABondedSet) {
  // Balls 0-1 bonded (a dumbbell), ball 2 alone; the shapes follow the fragment labels.
  const double r = 0.2 * kMm;
  const std::vector<Vec3> x{Vec3(0, 0, 0), Vec3(2 * r, 0, 0), Vec3(5 * kMm, 0, 0)};
  const std::vector<double> radius{r, r, r};
  const std::vector<double> mass{2, 2, 1};
  const std::vector<std::uint32_t> a{0}, b{1};
  const FragmentSet s = find_fragments(x, radius, mass, a, b);
  const std::vector<ParticleShape> shapes = fragment_shapes(s, x, radius);
  ASSERT_EQ(shapes.size(), 2u);
  EXPECT_NEAR(shapes[0].box.aspect(), 2.0, 1e-6);  // the dumbbell (heavier, label 0)
  EXPECT_EQ(shapes[1].box.aspect(), 1.0);          // the lone ball
  EXPECT_NEAR(shapes[1].ellipsoid.intermediate_diameter() / (2 * r), 1.0, 1e-12);
}

TEST(Histogram, PercentagesOfParticles) {
  // FR bins 0, 0.1, ..., 1.0; FR = 1 belongs to the last, closed bin.
  std::vector<double> edges;
  for (int k = 0; k <= 10; ++k) edges.push_back(0.1 * k);
  const std::vector<double> fr{1.0, 0.95, 0.5, 0.55, 1.0, 0.05, 0.92, 0.35};
  const Histogram h = histogram(fr, edges);
  ASSERT_EQ(h.percent.size(), 10u);
  EXPECT_EQ(h.count, 8u);
  EXPECT_DOUBLE_EQ(h.percent[9], 50.0);  // 1.0, 0.95, 1.0, 0.92
  EXPECT_DOUBLE_EQ(h.percent[5], 25.0);  // 0.5, 0.55
  EXPECT_DOUBLE_EQ(h.percent[3], 12.5);  // 0.35
  EXPECT_DOUBLE_EQ(h.percent[0], 12.5);
  double sum = h.percent_below + h.percent_above;
  for (const double p : h.percent) sum += p;
  EXPECT_NEAR(sum, 100.0, 1e-12);

  // AR bins [1, 2), [2, 3), [3, inf]; 0.5 lies below the first edge.
  const std::vector<double> ar_edges{1, 2, 3, std::numeric_limits<double>::infinity()};
  const std::vector<double> ar{1.0, 1.5, 2.0, 7.0, 0.5};
  const Histogram g = histogram(ar, ar_edges);
  EXPECT_DOUBLE_EQ(g.percent[0], 40.0);
  EXPECT_DOUBLE_EQ(g.percent[1], 20.0);
  EXPECT_DOUBLE_EQ(g.percent[2], 20.0);
  EXPECT_DOUBLE_EQ(g.percent_below, 20.0);
  EXPECT_NEAR(g.percent_below + g.percent[0] + g.percent[1] + g.percent[2] + g.percent_above, 100.0,
              1e-12);
}

TEST(ParticleShape, RejectsInvalidInput) {
  const std::vector<Vec3> c{Vec3::Zero(), Vec3(1, 0, 0)};
  const std::vector<double> one{1.0};
  const std::vector<double> bad{1.0, 0.0};
  const std::vector<Vec3> none;
  const std::vector<double> no_r;
  EXPECT_THROW(minimum_bounding_box(c, one), std::invalid_argument);
  EXPECT_THROW(minimum_bounding_box(c, bad), std::invalid_argument);
  EXPECT_THROW(minimum_bounding_box(none, no_r), std::invalid_argument);
  EXPECT_THROW(equivalent_ellipsoid(c, std::vector<double>{1, 1}, 0.0), std::invalid_argument);
  const std::vector<double> edges_bad{1.0};
  const std::vector<double> values{1.0};
  EXPECT_THROW(histogram(values, edges_bad), std::invalid_argument);
  const std::vector<double> unsorted{2.0, 1.0};
  EXPECT_THROW(histogram(values, unsorted), std::invalid_argument);
}

}  // namespace
}  // namespace fragdem::measure
