// The end-of-test report of the oedometer (lab/protocols/oedometer_report.hpp) on assemblies whose
// shapes and size changes are known by hand.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "fragdem/lab/protocols/oedometer_report.hpp"

using namespace fragdem;

namespace {

constexpr double kR = 0.1e-3;  // ball radius [m]

std::map<std::string, double> as_map(const lab::OedometerReport& r) {
  std::map<std::string, double> m;
  for (const auto& [k, v] : r.results) m[k] = v;
  return m;
}

world::World world_with_box_and_spheres() {
  world::World w;
  auto add = [&](const Vec3& x, double r) {
    world::ParticleInit b;
    b.radius = r;
    b.position = x;
    b.density = 2000;
    return w.particles.add(b);
  };
  // A 4 x 2 x 1 block of touching balls, bonded to its neighbours along x and y: its minimum
  // box is 8R x 4R x 2R, so FR = 2R / 4R = 0.5 and AR = 8R / 2R = 4.
  std::uint32_t id[4][2];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 2; ++j) id[i][j] = add({2 * kR * i, 2 * kR * j, 0}, kR);
  world::BondParams bond;
  bond.radius = kR;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 2; ++j) {
      if (i + 1 < 4) w.bonds.add(id[i][j], id[i + 1][j], bond, {2 * kR, 0, 0});
      if (j + 1 < 2) w.bonds.add(id[i][j], id[i][j + 1], bond, {0, 2 * kR, 0});
    }
  // Three loose spheres, one of them small: FR = AR = 1.
  add({0.01, 0, 0}, 2 * kR);
  add({0.02, 0, 0}, 2 * kR);
  add({0.03, 0, 0}, 0.5 * kR);
  w.bonds.refresh_slots(w.particles);
  return w;
}

}  // namespace

TEST(OedometerReport, ShapeHistogramsCountEachBondedComponentOnce) {
  const auto w = world_with_box_and_spheres();
  // The initial PSD: the same particles, so every breakage index is zero.
  const double d_box = 2 * kR * std::cbrt(8.0), d_big = 4 * kR, d_small = kR;
  const double m_ball = 2000 * 4.0 / 3.0 * std::numbers::pi * kR * kR * kR;
  const std::vector<double> sizes{d_box, d_big, d_big, d_small};
  const std::vector<double> masses{8 * m_ball, 8 * m_ball, 8 * m_ball, m_ball / 8};
  const auto initial = measure::Psd::from_particles(sizes, masses);
  // Size limit between the small sphere (0.1 mm) and the others (>= 0.4 mm).
  const auto r = lab::oedometer_report(w, initial, 0.2e-3);
  const auto m = as_map(r);
  EXPECT_EQ(m.at("shape_particles"), 4.0);
  EXPECT_NEAR(m.at("fr_percent_0.9_1.0"), 75.0, 1e-9);
  EXPECT_NEAR(m.at("fr_percent_0.5_0.6"), 25.0, 1e-9);
  EXPECT_NEAR(m.at("ar_percent_1.0_1.5"), 75.0, 1e-9);
  EXPECT_NEAR(m.at("ar_percent_3.0_inf"), 25.0, 1e-9);
  // Above 0.2 mm: the block and the two big spheres.
  EXPECT_EQ(m.at("coarse_shape_particles"), 3.0);
  EXPECT_NEAR(m.at("coarse_fr_percent_0.9_1.0"), 200.0 / 3.0, 1e-9);
  EXPECT_NEAR(m.at("coarse_fr_percent_0.5_0.6"), 100.0 / 3.0, 1e-9);
  EXPECT_NEAR(m.at("hardin_breakage"), 0.0, 1e-9);
  EXPECT_NEAR(m.at("lade_b10"), 0.0, 1e-9);
  EXPECT_NEAR(m.at("marsal_breakage"), 0.0, 1e-9);
  EXPECT_NEAR(m.at("d50_final"), m.at("d50_initial"), 1e-12);
  // One row per component, the block with its exact extents.
  EXPECT_NE(r.shape_csv.find(",8,"), std::string::npos);
  EXPECT_EQ(std::count(r.shape_csv.begin(), r.shape_csv.end(), '\n'), 5);
}

TEST(OedometerReport, CoarserInitialPsdGivesPositiveBreakage) {
  const auto w = world_with_box_and_spheres();
  // Initially one grain of 2 mm holding all the mass: everything now finer.
  const auto initial =
      measure::Psd::from_particles(std::vector<double>{2e-3}, std::vector<double>{1.0});
  const auto m = as_map(lab::oedometer_report(w, initial, 0.0));
  EXPECT_GT(m.at("hardin_breakage"), 0.0);
  EXPECT_LE(m.at("hardin_breakage"), 1.0);
  EXPECT_LT(m.at("d50_final"), m.at("d50_initial"));
  EXPECT_EQ(m.count("coarse_shape_particles"), 0u);
}

TEST(OedometerReport, PsdFileRoundTripAndErrors) {
  const std::string text =
      "# axial strain 0\n"
      "label,balls,mass,equivalent_diameter,ellipsoid_intermediate_diameter,generation\n"
      "0,1,3.0,2e-3,2e-3,0\n"
      "1,1,1.0,1e-3,1e-3,0\n";
  const auto psd = lab::psd_from_csv(text);
  // By mass: 25 % at or below 1 mm, 100 % at 2 mm.
  EXPECT_NEAR(psd.percent_passing(1e-3), 25.0, 1e-9);
  EXPECT_NEAR(psd.percent_passing(2e-3), 100.0, 1e-9);
  EXPECT_THROW(lab::psd_from_csv("label,size\n0,1\n"), std::runtime_error);
  EXPECT_THROW(lab::psd_from_csv("mass,equivalent_diameter\n1,abc\n"), std::runtime_error);
}
