// HCP cluster geometry (seed sec. 3.2.2) checked against properties of the ideal HCP lattice:
// Kepler density, 12 touching neighbours (6 in the basal layer), containment, and the seed's
// ~11,000-ball cluster.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "fragdem/genesis/hcp_cluster.hpp"

namespace fragdem::genesis {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
const double kAngles[] = {0.0, 30 * kDeg, 45 * kDeg, 60 * kDeg, 90 * kDeg};

// Inverse of the lattice rotation: rotate by -angle about the x axis through c.
Vec3 to_lattice_frame(const Vec3& p, const Vec3& c, double angle) {
  const Vec3 d = p - c;
  const double ct = std::cos(angle), st = std::sin(angle);
  return {d.x(), ct * d.y() + st * d.z(), -st * d.y() + ct * d.z()};
}

TEST(GenesisHcpCluster, ConstantIsKeplerDensity) {
  // Independent: 4 balls per orthorhombic HCP cell of volume 2r * 2 sqrt(3) r * 4 sqrt(2/3) r.
  const double cell = 2 * 2 * std::sqrt(3.0) * 4 * std::sqrt(2.0 / 3);
  EXPECT_NEAR(kHcpPackingFraction, 4 * (4.0 / 3 * std::numbers::pi) / cell, 1e-15);
  EXPECT_NEAR(kHcpPackingFraction, 0.74048, 1e-5);
}

TEST(GenesisHcpCluster, InteriorPackingFractionIsHcp) {
  // Number density of centres in a box well inside the cluster, set in the lattice frame, times
  // the ball volume must be the ideal HCP packing fraction pi / (3 sqrt 2). The box is averaged
  // over random shifts across one orthorhombic HCP cell (edges 2r, 2 sqrt(3) r, 4 sqrt(2/3) r):
  // the shift-averaged count is an unbiased density estimate for any lattice, so a wrong layer
  // spacing cannot hide behind the discreteness of a single box count.
  const double r = 1e-5;
  const Vec3 cell(2 * r, 2 * std::sqrt(3.0) * r, 4 * std::sqrt(2.0 / 3) * r);
  const Vec3 half = Vec3(3, 2, 2).cwiseProduct(cell);  // a 6 x 4 x 4-cell box
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (double angle : kAngles) {
    HcpClusterSpec spec{.ball_radius = r,
                        .diameter = 40 * r,
                        .layer_angle = angle,
                        .flatten = 0,
                        .center = Vec3(3e-4, -1e-4, 2e-4)};
    const auto x = hcp_cluster(spec);
    std::vector<Vec3> q;
    for (const Vec3& p : x) q.push_back(to_lattice_frame(p, spec.center, angle));
    const int shifts = 100;
    double inside = 0;
    for (int s = 0; s < shifts; ++s) {
      const Vec3 shift = Vec3(unit(rng), unit(rng), unit(rng)).cwiseProduct(cell) - cell / 2;
      for (const Vec3& p : q) {
        const Vec3 d = p - shift;
        if ((d.array() >= -half.array()).all() && (d.array() < half.array()).all()) ++inside;
      }
    }
    const double density = inside / shifts / (8 * half.prod());
    const double fraction = density * (4.0 / 3 * std::numbers::pi * r * r * r);
    EXPECT_NEAR(fraction / (std::numbers::pi / (3 * std::numbers::sqrt2)), 1.0, 0.01)
        << "angle " << angle / kDeg << " deg";
  }
}

TEST(GenesisHcpCluster, InteriorBallsHaveTwelveTouchingNeighbours) {
  const double r = 1e-5;
  for (double angle : kAngles) {
    HcpClusterSpec spec{.ball_radius = r,
                        .diameter = 24 * r,
                        .layer_angle = angle,
                        .flatten = 0,
                        .center = Vec3(1e-3, -2e-3, 5e-4)};
    const auto x = hcp_cluster(spec);
    // Normal of the basal layers after tilting the xy plane by `angle` about x.
    const Vec3 normal(0, -std::sin(angle), std::cos(angle));
    const double layer = 2 * r * std::sqrt(2.0 / 3);
    int interior = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      // All 12 lattice neighbours (at 2r) of a ball lie in the cluster when its surface is at
      // least 2r inside the sphere.
      if ((x[i] - spec.center).norm() > spec.diameter / 2 - 3 * r - 1e-6 * r) continue;
      ++interior;
      int touching = 0, in_layer = 0, above = 0, below = 0;
      for (std::size_t j = 0; j < x.size(); ++j) {
        if (j == i) continue;
        const Vec3 d = x[j] - x[i];
        const double dist = d.norm();
        ASSERT_GE(dist, 2 * r * (1 - 1e-9)) << "overlapping balls " << i << ", " << j;
        if (std::abs(dist - 2 * r) > 2e-9 * r) continue;
        ++touching;
        const double h = d.dot(normal);
        if (std::abs(h) < 1e-9 * r) ++in_layer;
        if (std::abs(h - layer) < 1e-9 * r) ++above;
        if (std::abs(h + layer) < 1e-9 * r) ++below;
        if (angle == 0) {
          EXPECT_EQ(std::abs(d.z()) < 1e-9 * r, std::abs(h) < 1e-9 * r);
        }
      }
      EXPECT_EQ(touching, 12) << "ball " << i << ", angle " << angle / kDeg;
      EXPECT_EQ(in_layer, 6) << "ball " << i << ", angle " << angle / kDeg;
      EXPECT_EQ(above, 3);
      EXPECT_EQ(below, 3);
    }
    EXPECT_GT(interior, 100);
  }
}

TEST(GenesisHcpCluster, BallsInsideSphereAndFlatteningPlanes) {
  const double r = 1e-5;
  for (double angle : kAngles) {
    HcpClusterSpec spec{.ball_radius = r,
                        .diameter = 30 * r,
                        .layer_angle = angle,
                        .flatten = 0.2,
                        .center = Vec3(0, 1e-4, -1e-4)};
    const auto x = hcp_cluster(spec);
    ASSERT_FALSE(x.empty());
    bool centre_site = false;
    for (const Vec3& p : x) {
      EXPECT_LE((p - spec.center).norm() + r, spec.diameter / 2 * (1 + 1e-12));
      EXPECT_LE(std::abs(p.z() - spec.center.z()) + r,
                (1 - spec.flatten) * spec.diameter / 2 * (1 + 1e-12));
      centre_site = centre_site || (p - spec.center).norm() < 1e-9 * r;
    }
    EXPECT_TRUE(centre_site) << "documented: a lattice site sits at the centre";
  }
}

// Number of centres expected from the Kepler number density 1 / (4 sqrt(2) r^3) times the
// volume where centres are allowed: a sphere of radius a = D/2 - r cut by |z| <= b.
double expected_count(double r, double diameter, double flatten) {
  const double a = diameter / 2 - r;
  const double b = (1 - flatten) * diameter / 2 - r;
  const double h = std::max(0.0, a - b);  // height of each cut-off cap
  const double volume =
      4.0 / 3 * std::numbers::pi * a * a * a - 2 * std::numbers::pi * h * h * (3 * a - h) / 3;
  return volume / (4 * std::sqrt(2.0) * r * r * r);
}

TEST(GenesisHcpCluster, SeedClusterHasAboutElevenThousandBalls) {
  // Seed sec. 3.2.2 / table 3.1: D = 0.729 mm, ball 0.014 mm, 5 % flattening, "11,000 balls".
  const double r = 0.014e-3, diameter = 0.729e-3;
  const double expected = expected_count(r, diameter, 0.05);
  for (double angle : kAngles) {
    const auto x = hcp_cluster(
        {.ball_radius = r, .diameter = diameter, .layer_angle = angle, .flatten = 0.05});
    const auto n = static_cast<double>(x.size());
    EXPECT_GE(n, 10000);
    EXPECT_LE(n, 12500);
    // No lattice site inside the region is missed: the count follows the HCP number density
    // (boundary sampling keeps it within about a percent at 25 balls per radius).
    EXPECT_NEAR(n / expected, 1.0, 0.02) << "angle " << angle / kDeg << ": " << n << " balls";
    std::cout << "[ info ] seed cluster, layer angle " << angle / kDeg << " deg: " << x.size()
              << " balls (density estimate " << expected << ")\n";
  }
}

TEST(GenesisHcpCluster, DeterministicAndSortedByZYX) {
  const HcpClusterSpec spec{
      .ball_radius = 1.0, .diameter = 20.0, .layer_angle = 45 * kDeg, .flatten = 0.05};
  const auto a = hcp_cluster(spec);
  const auto b = hcp_cluster(spec);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]);
  EXPECT_TRUE(std::is_sorted(a.begin(), a.end(), [](const Vec3& p, const Vec3& q) {
    if (p.z() != q.z()) return p.z() < q.z();
    if (p.y() != q.y()) return p.y() < q.y();
    return p.x() < q.x();
  }));
}

TEST(GenesisHcpCluster, TinyAndInvalidSpecs) {
  // D = 2r holds exactly the centre ball; below that nothing fits.
  EXPECT_EQ(hcp_cluster({.ball_radius = 1.0, .diameter = 2.0}).size(), 1u);
  EXPECT_TRUE(hcp_cluster({.ball_radius = 1.0, .diameter = 1.9}).empty());
  EXPECT_THROW(hcp_cluster({.ball_radius = 0.0, .diameter = 2.0}), std::invalid_argument);
  EXPECT_THROW(hcp_cluster({.ball_radius = 1.0, .diameter = -2.0}), std::invalid_argument);
  EXPECT_THROW(hcp_cluster({.ball_radius = 1.0, .diameter = 9.0, .flatten = 1.0}),
               std::invalid_argument);
  EXPECT_THROW(hcp_cluster({.ball_radius = 1.0, .diameter = 9.0, .layer_angle = std::nan("")}),
               std::invalid_argument);
}

}  // namespace
}  // namespace fragdem::genesis
