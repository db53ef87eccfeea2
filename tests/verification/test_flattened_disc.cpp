// A flattened Brazilian disc (`flat_angle`, lab/bonded_specimen.cpp): its two flats must be
// faces the compaction walls made, as flat as the disc's two end faces, and not planes cut
// through the packing.  A cut flat is rough by a ball radius: the platen then bears on the one
// or two balls that stand out, and the 40 mm disc of 1 mm balls failed there at 0.50 MPa
// instead of splitting (docs/validation/chapter6.md).
//
// The independent reference is the disc's own end faces (|y| = t/2), which the walls made the
// same way: on a wall-made face the balls touching the plane cover it at one density, so the
// flats must show the end faces' count of touching balls per unit area (within 30 %, the
// scatter of a few dozen balls), and no ball may stand out of either plane.  The same disc cut
// with flats inside a box one diameter tall would show a fraction of that count.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <vector>

#include "fragdem/io/scenario_reader.hpp"
#include "fragdem/lab/world_builder.hpp"
#include "support/mortar_specimen.hpp"

namespace fs = std::filesystem;
using namespace fragdem;

// A named namespace, not an anonymous one: the unity build puts several test files into one
// translation unit, where their helpers would clash.
namespace flattened_disc_test {

constexpr double kDiameter = 14e-3, kThickness = 8e-3, kMinRadius = 0.5e-3;
constexpr double kTwoAlpha = 40 * std::numbers::pi / 180;

std::string scenario_text(const fs::path& cache) {
  return test_support::mortar_specimen_text(
      "shape = \"disc\"\ndiameter = \"14 mm\"\nlength = \"8 mm\"\nflat_angle = \"40 "
      "deg\"\nmin_radius = \"0.5 mm\"\n",
      "genesis_cache = \"" + cache.string() + "\"\n", "[run]\nseed = 5\n");
}

TEST(FlattenedDisc, FlatsAreWallMadeFacesLikeTheEndFaces) {
  const fs::path dir = fs::temp_directory_path() / "fragdem_flattened_disc";
  fs::create_directories(dir);
  const auto s =
      io::read_scenario_string(scenario_text(dir / "cache"), (dir / "disc.toml").string());
  const lab::BuiltWorld built = lab::build_world(s, 1);
  const auto& p = built.world.particles;
  ASSERT_GT(p.size(), 300u);

  const double r = 0.5 * kDiameter, h = 0.5 * kThickness;
  const double mean = 0.5 * (1 + 1.66) * kMinRadius;
  const double z_flat = r * std::cos(0.5 * kTwoAlpha) + mean,
               half_width = r * std::sin(0.5 * kTwoAlpha);
  // A ball touches a face when its surface is within 2 % of R_min of the face's plane, which
  // is where the outermost ball reaches (the walls' servo leaves the faces some 1e-2 R_min
  // inside the box they were asked for; their overlaps at the genesis stress are ~1e-4 R_min).
  const double touch = 0.02 * kMinRadius;
  std::vector<double> top(p.size()), side(p.size());
  double highest = 0, widest = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    top[i] = std::abs(p.x[i].z()) + p.radius[i];
    side[i] = std::abs(p.x[i].y()) + p.radius[i];
    highest = std::max(highest, top[i]);
    widest = std::max(widest, side[i]);
  }
  EXPECT_LT(highest, z_flat + touch) << "a ball stands out of a flat";
  EXPECT_GT(highest, z_flat - 3 * touch) << "the flats are not where the disc was asked to end";
  EXPECT_LT(widest, h + touch) << "a ball stands out of an end face";
  int on_flats = 0, on_ends = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (top[i] > highest - touch) ++on_flats;
    // End faces: balls away from the rim, so that the counted area is a clean disc.
    if (side[i] > widest - touch && std::hypot(p.x[i].x(), p.x[i].z()) < 0.8 * r) ++on_ends;
  }
  ASSERT_GT(on_ends, 30);
  ASSERT_GT(on_flats, 20);

  // Areas: the end discs of radius 0.8 r; the flats, where the centres of the balls that touch
  // them lie: the chord of the circle of centres about R_mean below each flat's plane (the
  // nominal D sin(alpha), lab::flat_distance), by t.
  double mean_radius = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (top[i] > highest - touch) mean_radius += p.radius[i] / on_flats;
  const double centres_z = highest - mean_radius;
  const double flats_area = 2 * (2 * std::sqrt(r * r - centres_z * centres_z)) * kThickness;
  // The flat the platen bears on: the outermost centres of the balls that touch it lie at the
  // nominal half-width r sin(alpha), to a ball radius.
  double reach = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (top[i] > highest - touch) reach = std::max(reach, std::abs(p.x[i].x()));
  EXPECT_NEAR(reach, half_width, kMinRadius) << "the flats are not D sin(alpha) wide";
  const double ends_area = 2 * std::numbers::pi * (0.8 * r) * (0.8 * r);
  const double flats_density = on_flats / flats_area, ends_density = on_ends / ends_area;
  EXPECT_NEAR(flats_density / ends_density, 1.0, 0.3)
      << on_flats << " balls touch the flats (" << flats_area * 1e6 << " mm^2), " << on_ends
      << " the end faces (" << ends_area * 1e6 << " mm^2)";
}

}  // namespace flattened_disc_test
