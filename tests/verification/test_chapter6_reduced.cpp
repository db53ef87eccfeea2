// A reduced version of the seed's chapter-6 mortar test (docs/validation/chapter6.md has the
// larger ones): examples/chapter6/uniaxial_mortar.toml on an 8 x 16 mm cylinder of R_min =
// 0.5 mm balls (about 450 balls cut from a box of about 2,400), the whole pipeline: genesis,
// bonds, relaxation, cut, loading to failure.
//  - Dimensional analysis (the Pi theorem, as for seed eq. 3.8): multiplying every stress and
//    stiffness of the problem by 4 (E and G of the balls and the platens, the bond's E and
//    sigma_t, the genesis stress, and G_f, so that u_f stays the same length) and the
//    platen velocity by 2 (the same rate in units of the wave speed, which doubles) leaves the
//    dimensionless problem unchanged, so the strength is 4 times as large and the strain at
//    peak the same.  The factors are powers of two, so the two runs are the same numbers up
//    to the exponent and agree to rounding (the automatic step halves exactly).
//  - The energy ledger closes over the whole run, bond softening and breakage included: the
//    work of the platens equals the energy stored plus dissipated.
//  - The reported strength is the peak of the recorded platen force over the specimen's
//    section (seed eq. 6.2), and the bonds broken by mode add up to those in bond_breaks.csv.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "fragdem/run/run_driver.hpp"
#include "support/read_csv.hpp"
#include "support/run_json_units.hpp"

namespace fs = std::filesystem;
using namespace fragdem;

namespace {

constexpr double kDiameter = 8e-3;

struct LabRun {
  fs::path dir;
  nlohmann::json results;
};

LabRun uniaxial(const std::string& name, double stress_scale, double velocity_scale) {
  const fs::path out = fs::temp_directory_path() / "fragdem_chapter6" / name;
  fs::remove_all(out);
  run::RunRequest r;
  r.scenario_file = std::string(FRAGDEM_SOURCE_DIR) + "/examples/chapter6/uniaxial_mortar.toml";
  r.out_dir = out.string();
  r.quiet = true;
  r.threads = 1;
  auto pa = [&](const char* key, double v) {
    return std::string(key) + "=" + std::to_string(v * stress_scale);
  };
  r.overrides = {"generate[0].diameter=8e-3",
                 "generate[0].length=16e-3",
                 "generate[0].min_radius=0.5e-3",
                 "output.history_every=20",
                 "generate[0].genesis_cache=\"\"",  // none: nothing written next to the example
                 pa("material[0].young", 36.8e9),
                 pa("material[0].shear_modulus", 30.7e9),
                 pa("material[1].young", 36.8e9),
                 pa("material[1].shear_modulus", 30.7e9),
                 pa("bond_type[0].young", 36.8e9),
                 pa("bond_type[0].tensile_strength", 3.85e6),
                 pa("bond_type[0].fracture_energy", 80.0),
                 pa("generate[0].genesis_stress", 0.614e6),
                 "lab.platen_velocity=" + std::to_string(0.05 * velocity_scale)};
  EXPECT_EQ(run::run_scenario(r), run::kExitCompleted) << name;
  const auto run = nlohmann::json::parse(std::ifstream(out / "run.json"));
  test_support::expect_known_units(run, out);  // every result and column has its unit listed
  return {out, run.at("results")};
}

const LabRun& base() {
  static const LabRun r = uniaxial("base", 1.0, 1.0);
  return r;
}

double value(const LabRun& r, const char* key) { return r.results.at(key).get<double>(); }

void ScalingStressesAndStiffnessesScalesTheStrength() {
  const LabRun& a = base();
  const LabRun b = uniaxial("scaled", 4.0, 2.0);
  ASSERT_EQ(value(a, "failed"), 1.0);
  ASSERT_GT(value(a, "bonds_broken"), 0.0);
  EXPECT_NEAR(value(b, "compressive_strength") / value(a, "compressive_strength"), 4.0, 4e-6);
  EXPECT_NEAR(value(b, "young_modulus") / value(a, "young_modulus"), 4.0, 4e-6);
  EXPECT_NEAR(value(b, "strain_at_peak"), value(a, "strain_at_peak"),
              1e-6 * value(a, "strain_at_peak"));
  EXPECT_EQ(value(b, "bonds_broken"), value(a, "bonds_broken"));
}

void TheLedgerClosesThroughSofteningAndBreakage() {
  const auto h = test_support::read_csv(base().dir / "history.csv");
  const double work = h.at("boundary_work").back();
  ASSERT_GT(work, 0.0);
  // Energy went into damage: the bonds softened and broke.
  EXPECT_GT(h.at("bond_breakage_energy").back(), 0.01 * work);
  double worst = 0;
  for (double r : h.at("energy_residual")) worst = std::max(worst, std::abs(r));
  EXPECT_LT(worst, 1e-3 * work);
}

void StrengthIsThePeakForceOverTheSection() {
  const LabRun& a = base();
  const auto h = test_support::read_csv(a.dir / "history.csv");
  const auto& f = h.at("lab.platen_force");
  // The peak is tracked every step, the history written every 20th.
  const double recorded = *std::max_element(f.begin(), f.end());
  const double peak = value(a, "peak_force");
  EXPECT_GE(peak, recorded);
  EXPECT_LT(peak, 1.01 * recorded);
  const double area = 0.25 * std::numbers::pi * kDiameter * kDiameter;  // seed eq. 6.2
  EXPECT_NEAR(value(a, "compressive_strength"), peak / area, 1e-12 * peak / area);
  // Bonds broken by mode add up, and each is one line of the break log.
  const double broken = value(a, "bonds_broken");
  EXPECT_EQ(value(a, "bonds_broken_tensile") + value(a, "bonds_broken_shear"), broken);
  std::ifstream log(a.dir / "bond_breaks.csv");
  std::size_t lines = 0;
  for (std::string line; std::getline(log, line);)
    if (!line.empty() && line[0] != '#') ++lines;
  EXPECT_EQ(static_cast<double>(lines - 1), broken);  // less the header
}

}  // namespace

// One ctest case for all the checks: ctest runs every case in its own process, and each
// would otherwise repeat the runs the checks share.
TEST(Chapter6Reduced, MortarCylinderToFailure) {
  {
    SCOPED_TRACE("ScalingStressesAndStiffnessesScalesTheStrength");
    ScalingStressesAndStiffnessesScalesTheStrength();
  }
  {
    SCOPED_TRACE("TheLedgerClosesThroughSofteningAndBreakage");
    TheLedgerClosesThroughSofteningAndBreakage();
  }
  {
    SCOPED_TRACE("StrengthIsThePeakForceOverTheSection");
    StrengthIsThePeakForceOverTheSection();
  }
}
