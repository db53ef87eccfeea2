#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <random>
#include <set>
#include <stdexcept>
#include <vector>

#include "fragdem/measure/shielding_layout.hpp"
#include "support/units.hpp"

namespace fragdem::measure {
namespace {

using test_support::kMm;
constexpr double kDeg = std::numbers::pi / 180;
constexpr double kWallRadius = 0.05 * kMm;     // seed sec. 3.3.1
constexpr double kGrainRadius = 0.3645 * kMm;  // seed sec. 3.2.2: 0.729 mm diameter

// Independent overlap test for two planar disks of radius a in space: the planes meet in a line,
// each disk cuts a chord (an interval of the line parameter) from it, and the disks intersect
// exactly when the two intervals do.
bool disks_intersect(const ShieldingWall& p, const ShieldingWall& q, double a) {
  const Vec3 d = p.normal.cross(q.normal);
  if (d.norm() < 1e-12) return false;  // parallel planes (antipodal walls) never meet
  Mat3 rows;
  rows.row(0) = p.normal.transpose();
  rows.row(1) = q.normal.transpose();
  rows.row(2) = d.transpose();
  const Vec3 p0 =
      rows.partialPivLu().solve(Vec3(p.normal.dot(p.center), q.normal.dot(q.center), 0));
  const Vec3 t = d.normalized();
  auto chord = [&](const Vec3& c, double& lo, double& hi) {
    const Vec3 w = p0 - c;
    const double disc = w.dot(t) * w.dot(t) - w.squaredNorm() + a * a;
    if (disc < 0) return false;
    lo = -w.dot(t) - std::sqrt(disc);
    hi = -w.dot(t) + std::sqrt(disc);
    return true;
  };
  double lo1, hi1, lo2, hi2;
  if (!chord(p.center, lo1, hi1) || !chord(q.center, lo2, hi2)) return false;
  return std::max(lo1, lo2) <= std::min(hi1, hi2);
}

double latitude_deg(const ShieldingWall& w) { return std::asin(-w.normal.z()) / kDeg; }

// The rim's farthest reach from the grain's centre plane, by sampling the rim.
double rim_reach(const ShieldingWall& w, const Vec3& grain_center, double a) {
  const Vec3 e1 = w.normal.unitOrthogonal();
  const Vec3 e2 = w.normal.cross(e1);
  double reach = 0;
  for (int k = 0; k < 3600; ++k) {
    const double t = 2 * std::numbers::pi * k / 3600;
    const Vec3 p = w.center + a * (std::cos(t) * e1 + std::sin(t) * e2);
    reach = std::max(reach, std::abs(p.z() - grain_center.z()));
  }
  return reach;
}

TEST(ShieldingLayout, TableHasTheEighteenLayoutsInOrder) {
  const auto layouts = table_3_2_layouts();
  ASSERT_EQ(layouts.size(), 18u);
  // Wall numbers N = N1 x N2 of table 3.2, read column by column.
  const std::vector<int> walls{4,  8,  10, 12, 15, 18, 24, 30, 36,
                               40, 45, 50, 56, 60, 70, 75, 84, 105};
  for (std::size_t k = 0; k < layouts.size(); ++k)
    EXPECT_EQ(layouts[k].first * layouts[k].second, walls[k]) << k;
  EXPECT_EQ(layouts[10], (std::pair<int, int>{15, 3}));
}

TEST(ShieldingLayout, SymmetricLayoutsAreTangentSymmetricAndOnTheTableLatitudes) {
  const Vec3 c(0.2 * kMm, -0.1 * kMm, 1.5 * kMm);
  for (const auto& [n1, n2] : table_3_2_layouts()) {
    SCOPED_TRACE(testing::Message() << n1 << "x" << n2);
    const auto walls = symmetric_shielding(n1, n2, kGrainRadius, c);
    ASSERT_EQ(walls.size(), static_cast<std::size_t>(n1 * n2));
    Vec3 sum = Vec3::Zero();
    std::multiset<long> latitudes;
    for (const auto& w : walls) {
      EXPECT_NEAR((w.center - c).norm(), kGrainRadius, 1e-15);
      EXPECT_NEAR(w.normal.norm(), 1.0, 1e-15);
      EXPECT_LT((w.normal - (c - w.center) / kGrainRadius).norm(), 1e-12);
      const double lat = latitude_deg(w);
      EXPECT_NEAR(lat, std::round(lat), 1e-12);
      latitudes.insert(std::lround(lat));
      sum += w.normal;
    }
    EXPECT_LT(sum.norm(), 1e-12);
    // Table 3.2: N2 = 1 -> 0; 3 -> 0, +-15; 5 -> ... +-30; 7 -> ... +-45 deg; N1 walls on each.
    const std::vector<long> table_lat{0, 15, -15, 30, -30, 45, -45};
    const std::set<long> expected(table_lat.begin(), table_lat.begin() + n2);
    EXPECT_EQ(std::set<long>(latitudes.begin(), latitudes.end()), expected);
    for (long lat : expected) EXPECT_EQ(latitudes.count(lat), static_cast<std::size_t>(n1));
  }
}

TEST(ShieldingLayout, CirclesAreNotStaggered) {
  // Fig. 3.7: walls sit where the circles cross the N1 slice lines, so every wall shares its
  // longitude with an equatorial wall.
  const auto walls = symmetric_shielding(10, 3, kGrainRadius, Vec3::Zero());
  for (const auto& w : walls) {
    const double lon = std::atan2(w.center.y(), w.center.x()) / kDeg;
    const double slices = lon / 36.0;
    EXPECT_NEAR(slices, std::round(slices), 1e-12);
  }
}

TEST(ShieldingLayout, OverlapCriterionMatchesChordTest) {
  std::mt19937_64 g(7);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> unit(0, 1);
  int overlapping = 0, clear = 0;
  for (int k = 0; k < 20000; ++k) {
    const double grain_radius = (0.1 + unit(g)) * kMm;
    const double a = grain_radius * (0.02 + 0.5 * unit(g));
    const double limit = shielding_separation_angle(a, grain_radius);
    const double gamma = limit * (0.2 + 1.8 * unit(g));
    if (std::abs(gamma - limit) < 1e-9) continue;
    const Vec3 u1 = Vec3(normal(g), normal(g), normal(g)).normalized();
    const Vec3 e = u1.cross(Vec3(normal(g), normal(g), normal(g))).normalized();
    const Vec3 u2 = std::cos(gamma) * u1 + std::sin(gamma) * e;
    const Vec3 c(unit(g), unit(g), unit(g));
    const ShieldingWall p{c + grain_radius * u1, -u1}, q{c + grain_radius * u2, -u2};
    const bool brute = disks_intersect(p, q, a);
    EXPECT_EQ(brute, gamma < limit) << "gamma " << gamma << " limit " << limit;
    (brute ? overlapping : clear) += 1;
  }
  EXPECT_GT(overlapping, 1000);
  EXPECT_GT(clear, 1000);
}

TEST(ShieldingLayout, SeedWallsFitOnlyTheSingleCircleLayouts) {
  // 2 atan(0.05 / 0.3645) = 15.62 deg exceeds the 15 deg between circles on one meridian.
  EXPECT_NEAR(shielding_separation_angle(kWallRadius, kGrainRadius) / kDeg, 15.62151, 1e-5);
  for (const auto& [n1, n2] : table_3_2_layouts()) {
    EXPECT_EQ(symmetric_layout_overlaps(n1, n2, kWallRadius, kGrainRadius), n2 > 1)
        << n1 << "x" << n2;
    // Walls of 0.04 mm (12.5 deg) fit every layout: the tightest spacing is 15 x 7 at 45 deg,
    // cos g = sin^2 45 + cos^2 45 cos 24 deg -> g = 16.9 deg.
    EXPECT_FALSE(symmetric_layout_overlaps(n1, n2, 0.04 * kMm, kGrainRadius)) << n1 << "x" << n2;
  }
}

TEST(ShieldingLayout, SymmetricRejectsUnknownCircleCounts) {
  EXPECT_THROW((void)symmetric_shielding(8, 2, kGrainRadius, Vec3::Zero()), std::invalid_argument);
  EXPECT_THROW((void)symmetric_shielding(0, 3, kGrainRadius, Vec3::Zero()), std::invalid_argument);
  EXPECT_THROW((void)symmetric_shielding(8, 13, kGrainRadius, Vec3::Zero()), std::invalid_argument);
}

TEST(ShieldingRandom, SixtyWallsClearOfEachOtherAndOfThePlatens) {
  const Vec3 c(0, 0, 0.4 * kMm);
  const double z_limit = 0.95 * kGrainRadius - 0.01 * kMm;  // platens at 0.95 R (seed sec. 3.2.2)
  const auto walls = random_shielding(60, kWallRadius, kGrainRadius, c, z_limit, 2024);
  ASSERT_EQ(walls.size(), 60u);
  for (std::size_t i = 0; i < walls.size(); ++i) {
    EXPECT_NEAR((walls[i].center - c).norm(), kGrainRadius, 1e-15);
    EXPECT_LT((walls[i].normal - (c - walls[i].center) / kGrainRadius).norm(), 1e-12);
    EXPECT_LE(rim_reach(walls[i], c, kWallRadius), z_limit + 1e-15);
    for (std::size_t j = i + 1; j < walls.size(); ++j)
      EXPECT_FALSE(disks_intersect(walls[i], walls[j], kWallRadius)) << i << " " << j;
  }
  EXPECT_GE(min_normal_angle(walls), shielding_separation_angle(kWallRadius, kGrainRadius));
}

TEST(ShieldingRandom, ReproducibleBySeed) {
  const double z_limit = 0.9 * kGrainRadius;
  const auto first = random_shielding(40, kWallRadius, kGrainRadius, Vec3::Zero(), z_limit, 5);
  const auto again = random_shielding(40, kWallRadius, kGrainRadius, Vec3::Zero(), z_limit, 5);
  const auto other = random_shielding(40, kWallRadius, kGrainRadius, Vec3::Zero(), z_limit, 6);
  ASSERT_EQ(first.size(), again.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].center, again[i].center);
    EXPECT_EQ(first[i].normal, again[i].normal);
  }
  EXPECT_NE(first[0].center, other[0].center);
}

TEST(ShieldingRandom, ThrowsWhenTheWallsCannotBePlaced) {
  // 1000 caps of 7.8 deg would cover 4.6 times the sphere.
  EXPECT_THROW(
      (void)random_shielding(1000, kWallRadius, kGrainRadius, Vec3::Zero(), kGrainRadius, 1),
      std::runtime_error);
  // Even an equatorial disk reaches z = a.
  EXPECT_THROW(
      (void)random_shielding(1, kWallRadius, kGrainRadius, Vec3::Zero(), 0.9 * kWallRadius, 1),
      std::runtime_error);
  EXPECT_TRUE(random_shielding(0, kWallRadius, kGrainRadius, Vec3::Zero(), 0.0, 1).empty());
}

TEST(ShieldingRandom, MinNormalAngleOfFewerThanTwoWallsIsInfinite) {
  EXPECT_TRUE(std::isinf(min_normal_angle({})));
  const auto walls = symmetric_shielding(4, 1, 1.0, Vec3::Zero());
  EXPECT_NEAR(min_normal_angle(walls), std::numbers::pi / 2, 1e-15);
}

}  // namespace
}  // namespace fragdem::measure
