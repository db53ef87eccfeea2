// The shape a bonded specimen is cut to (lab::inside_specimen): a disc along y, a cylinder along
// z, and a flattened disc, whose loaded ends are flat over an arc 2 alpha (the platen then
// bears on a flat of width D sin alpha instead of one ball; the flats are made by the
// compaction walls, test_flattened_disc.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fragdem/lab/bonded_specimen.hpp"
#include "support/mortar_specimen.hpp"
#include "support/scenario_issues.hpp"

using namespace fragdem;

// A named namespace, not an anonymous one: the unity build puts several test files into one
// translation unit, where their helpers would clash.
namespace specimen_shape_test {

io::BondedSpecimenGenerator disc(double flat_angle) {
  io::BondedSpecimenGenerator g;
  g.shape = io::SpecimenShape::kDisc;
  g.diameter = 0.04;
  g.length = 0.02;
  g.flat_angle = flat_angle;
  return g;
}

TEST(SpecimenShape, DiscAndCylinderAxes) {
  const auto d = disc(0);
  EXPECT_TRUE(lab::inside_specimen(d, Vec3(0, 0.0099, 0.0199)));  // axis y: |y| <= t/2
  EXPECT_FALSE(lab::inside_specimen(d, Vec3(0, 0.0101, 0)));
  EXPECT_FALSE(lab::inside_specimen(d, Vec3(0.015, 0, 0.015)));  // outside the circle
  auto c = d;
  c.shape = io::SpecimenShape::kCylinder;
  c.length = 0.08;
  EXPECT_TRUE(lab::inside_specimen(c, Vec3(0.0199, 0, 0.0399)));  // axis z: |z| <= L/2
  EXPECT_FALSE(lab::inside_specimen(c, Vec3(0, 0, 0.0401)));
}

TEST(SpecimenShape, FlatsEndTheDiscAMeanRadiusBeyondTheChordOfHalfWidthRSinAlpha) {
  // The specimen is the region of its ball centres; the balls that touch a flat have their
  // centres about a mean radius below its plane, so the plane lies at r cos(alpha) + R_mean
  // and those centres on the chord of half-width r sin(alpha), the nominal flat.
  const double two_alpha = 20 * std::numbers::pi / 180, r = 0.02;
  auto d = disc(two_alpha);
  d.min_radius = 1e-3;
  d.radius_ratio = 1.66;
  const double mean = 1.33e-3;
  const double plane = r * std::cos(0.5 * two_alpha) + mean;
  EXPECT_NEAR(lab::flat_distance(d), plane, 1e-12);
  // Along the load, the centres reach the plane (inside the circle of radius r only: with
  // these sizes the plane lies beyond r, and the circle ends the disc).
  EXPECT_TRUE(lab::inside_specimen(d, Vec3(0, 0, 0.999 * r)));
  EXPECT_FALSE(lab::inside_specimen(d, Vec3(0, 0, 1.001 * r)));
  // A flat that lies inside the circle of centres (a wide one) ends the disc at its plane.
  auto wide = d;
  wide.flat_angle = 60 * std::numbers::pi / 180;
  const double wide_plane = r * std::cos(0.5 * wide.flat_angle) + mean;
  ASSERT_LT(wide_plane, r);
  EXPECT_TRUE(lab::inside_specimen(wide, Vec3(0, 0, 0.999 * wide_plane)));
  EXPECT_FALSE(lab::inside_specimen(wide, Vec3(0, 0, 1.001 * wide_plane)));
  EXPECT_FALSE(lab::inside_specimen(wide, Vec3(0, 0, -1.001 * wide_plane)));
  // The chord a mean radius below the plane is r sin(alpha) wide on either side.
  const double z_centres = wide_plane - mean, half = r * std::sin(0.5 * wide.flat_angle);
  EXPECT_NEAR(std::sqrt(r * r - z_centres * z_centres), half, 1e-12);
  EXPECT_TRUE(lab::inside_specimen(wide, Vec3(0.999 * half, 0, z_centres)));
  EXPECT_FALSE(lab::inside_specimen(wide, Vec3(1.001 * half, 0, z_centres)));
  // Across the load the disc keeps its full radius; without flats the circle alone ends it.
  EXPECT_TRUE(lab::inside_specimen(d, Vec3(0.999 * r, 0, 0)));
  EXPECT_TRUE(lab::inside_specimen(disc(0), Vec3(0, 0, 0.999 * r)));
}

// The void clearance's depth (lab::surface_distance): the nearest of the surfaces that
// inside_specimen tests, flats included; its sign agrees with inside_specimen everywhere.
TEST(SpecimenShape, SurfaceDistanceIsTheNearestFacesAndAgreesWithTheInsideTest) {
  const double r = 0.02, t = 0.02;
  const auto d = disc(0);
  EXPECT_NEAR(lab::surface_distance(d, Vec3(0, 0, 0)), 0.5 * t, 1e-15);  // the faces, |y| <= t/2
  EXPECT_NEAR(lab::surface_distance(d, Vec3(0.012, 0, 0.016)), 0.0, 1e-15);  // on the round face
  EXPECT_NEAR(lab::surface_distance(d, Vec3(0, 0.001, 0.017)), r - 0.017, 1e-15);  // under a platen
  auto c = d;
  c.shape = io::SpecimenShape::kCylinder;
  c.length = 0.08;
  EXPECT_NEAR(lab::surface_distance(c, Vec3(0, 0, 0)), r, 1e-15);
  EXPECT_NEAR(lab::surface_distance(c, Vec3(0.005, 0, 0.037)), 0.003, 1e-15);  // an end
  auto wide = disc(60 * std::numbers::pi / 180);
  wide.min_radius = 1e-3;
  wide.radius_ratio = 1.66;
  const double plane = lab::flat_distance(wide);
  ASSERT_LT(plane, r);
  EXPECT_NEAR(lab::surface_distance(wide, Vec3(0, 0, plane - 0.001)), 0.001, 1e-15);  // a flat
  // The sign is the inside test's, at random points of the box around each shape.
  std::uint64_t state = 7;
  auto uniform = [&state](double lo, double hi) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  for (const auto& g : {d, c, wide}) {
    for (int k = 0; k < 20000; ++k) {
      const Vec3 x(uniform(-0.025, 0.025), uniform(-0.045, 0.045), uniform(-0.045, 0.045));
      const double s = lab::surface_distance(g, x);
      if (std::abs(s) < 1e-12) continue;
      ASSERT_EQ(s > 0, lab::inside_specimen(g, x)) << x.transpose();
    }
  }
}

TEST(SpecimenShape, FlatsAreForDiscsOnly) {
  const std::string text =
      test_support::mortar_cylinder_text("shape = \"cylinder\"\nflat_angle = \"12 deg\"\n");
  test_support::expect_issue(test_support::issues_of(text), test_support::at(text, "\"12 deg\""),
                             "generate[0].flat_angle", "a cylinder has no flats");
}

// The compaction's thread count is refused beyond the run's own limit, as run.threads is, not
// clamped to it.
TEST(SpecimenShape, GenesisThreadsBeyondTheLimitAreRefused) {
  const std::string text = test_support::mortar_cylinder_text("genesis_threads = 5000\n");
  test_support::expect_issue(test_support::issues_of(text), test_support::at(text, "5000"),
                             "generate[0].genesis_threads",
                             "expected at most 4096 threads, got 5000");
}

}  // namespace specimen_shape_test
