// The shape a bonded specimen is cut to (lab::inside_specimen): a disc along y, a cylinder along
// z, and a flattened disc, whose loaded ends are cut flat over an arc 2 alpha (the platen then
// bears on a flat of width D sin alpha instead of one ball).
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
  EXPECT_TRUE(lab::inside_specimen(d, Vec3(0, 0.0099, 0.0199)));   // axis y: |y| <= t/2
  EXPECT_FALSE(lab::inside_specimen(d, Vec3(0, 0.0101, 0)));
  EXPECT_FALSE(lab::inside_specimen(d, Vec3(0.015, 0, 0.015)));    // outside the circle
  auto c = d;
  c.shape = io::SpecimenShape::kCylinder;
  c.length = 0.08;
  EXPECT_TRUE(lab::inside_specimen(c, Vec3(0.0199, 0, 0.0399)));   // axis z: |z| <= L/2
  EXPECT_FALSE(lab::inside_specimen(c, Vec3(0, 0, 0.0401)));
}

TEST(SpecimenShape, FlatsEndTheDiscAtRCosAlphaAlongTheLoad) {
  const double two_alpha = 20 * std::numbers::pi / 180, r = 0.02;
  const double z_flat = r * std::cos(0.5 * two_alpha);  // 0.98481 r
  const auto d = disc(two_alpha);
  EXPECT_TRUE(lab::inside_specimen(d, Vec3(0, 0, 0.999 * z_flat)));
  EXPECT_FALSE(lab::inside_specimen(d, Vec3(0, 0, 1.001 * z_flat)));
  EXPECT_FALSE(lab::inside_specimen(d, Vec3(0, 0, -1.001 * z_flat)));
  // The flat's half width r sin(alpha): a point on the flat just inside it is in.
  const double half = r * std::sin(0.5 * two_alpha);
  EXPECT_TRUE(lab::inside_specimen(d, Vec3(0.99 * half, 0, 0.999 * z_flat)));
  EXPECT_FALSE(lab::inside_specimen(d, Vec3(1.01 * half, 0, 0.9999 * z_flat)));
  // Across the load the disc keeps its full radius.
  EXPECT_TRUE(lab::inside_specimen(d, Vec3(0.999 * r, 0, 0)));
}

TEST(SpecimenShape, FlatsAreForDiscsOnly) {
  const std::string text = test_support::mortar_cylinder_text("shape = \"cylinder\"\nflat_angle = \"12 deg\"\n");
  test_support::expect_issue(test_support::issues_of(text), test_support::at(text, "\"12 deg\""),
                             "generate[0].flat_angle", "a cylinder has no flats");
}

}  // namespace specimen_shape_test
