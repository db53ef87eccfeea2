// Reduced versions of the seed's chapter-3 study (docs/validation/chapter3.md has the full ones),
// run on examples/chapter3/single_grain_crush.toml with a 0.2 mm grain of ~720 bonds:
//  - the Pi theorem (seed eq. 3.8): scaling the ball size, the contact stiffness kn and the bond
//    stiffnesses together (kn / (sigma_c R), kbar R^2 / kn and L / R fixed) leaves the strength
//    unchanged while the peak force grows as the size squared;
//  - shielding (seed sec. 3.3): confining walls raise the first peak force;
//  - porosity (seed sec. 3.4.4): removing balls weakens the grain.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "fragdem/run/run_driver.hpp"
#include "support/run_json_units.hpp"

namespace fs = std::filesystem;
using namespace fragdem;

namespace {

nlohmann::json crush(const std::string& name, std::vector<std::string> overrides) {
  const fs::path out = fs::temp_directory_path() / "fragdem_chapter3" / name;
  fs::remove_all(out);
  run::RunRequest r;
  r.scenario_file = std::string(FRAGDEM_SOURCE_DIR) + "/examples/chapter3/single_grain_crush.toml";
  r.out_dir = out.string();
  r.quiet = true;
  r.threads = 1;
  r.overrides = {"generate[0].diameter=0.2e-3", "output.history_every=1000",
                 "output.snapshot_every=1000000"};
  r.overrides.insert(r.overrides.end(), overrides.begin(), overrides.end());
  EXPECT_EQ(run::run_scenario(r), run::kExitCompleted) << name;
  const auto run = nlohmann::json::parse(std::ifstream(out / "run.json"));
  test_support::expect_known_units(run, out);  // every result and column has its unit listed
  return run.at("results");
}

double peak(const nlohmann::json& r) { return r.at("first_peak_force").get<double>(); }

}  // namespace

TEST(Chapter3Reduced, PiTheoremKeepsStrengthAndScalesForceWithSizeSquared) {
  const auto base = crush("pi_1", {});
  const double s = 2.0;  // all lengths x2: kn x2, bond stiffness per area / 2, loading per step x2
  const auto scaled =
      crush("pi_2", {"generate[0].diameter=0.4e-3", "generate[0].radius=0.028e-3",
                     "material[0].kn=2e5", "material[0].ks=2e5",
                     "bond_type[0].normal_stiffness=0.8e13", "bond_type[0].shear_stiffness=0.8e13",
                     "lab.platen_velocity=1e-8", "lab.post_peak_displacement=1e-5"});
  ASSERT_EQ(base.at("fragmented").get<double>(), 1.0);
  const double strength = base.at("tensile_strength").get<double>();
  EXPECT_NEAR(scaled.at("tensile_strength").get<double>(), strength, 0.05 * strength);
  const double exponent = std::log(peak(scaled) / peak(base)) / std::log(s);
  EXPECT_NEAR(exponent, 2.0, 0.05);
}

TEST(Chapter3Reduced, ShieldingWallsRaiseTheFirstPeak) {
  const auto free = crush("shield_0", {});
  const auto four = crush("shield_4", {"lab.test=\"shielding\"", "lab.shield_layout=\"4x1\""});
  const auto twelve = crush("shield_12", {"lab.test=\"shielding\"", "lab.shield_layout=\"12x1\""});
  EXPECT_EQ(four.at("shielding_walls").get<double>(), 4.0);
  EXPECT_GT(peak(four), peak(free));
  EXPECT_GT(peak(twelve), peak(four));
}

TEST(Chapter3Reduced, PorosityWeakensTheGrain) {
  const auto solid = crush("porosity_0", {});
  const auto porous = crush("porosity_20", {"generate[0].porosity=0.2"});
  EXPECT_LT(porous.at("tensile_strength").get<double>(),
            0.7 * solid.at("tensile_strength").get<double>());
  // 20 % of the balls are gone, and with them their bonds.
  EXPECT_LT(porous.at("bonds_initial").get<double>(),
            0.8 * solid.at("bonds_initial").get<double>());
}
