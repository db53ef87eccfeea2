// `fragdem energy` end to end on a tiny case (seed sec. 5.3): a linear load curve, a uniform
// initial PSD and a final PSD with fines, and the elastic DEM step of
// examples/chapter5/estimation/elastic.toml in a 4 mm cell (a few dozen grains), three seeds.
// Checked:
//  - the work input is the exact area under the linear curve (seed eq. 5.20);
//  - the balance closes: input = elastic + breakage + redistribution (seed eq. 5.14), and
//    breakage = Gamma x surface increase;
//  - each run's elastic energy is the ledger's strain energy of that run at the first history
//    row whose axial stress reaches the final stress, and the extrapolation to the removed fines
//    (E_p = c S_p) is applied as documented; the reported elastic energy is the seeds' mean;
//  - the DEM sample holds no grain below 2 r_t.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "fragdem/run/energy_command.hpp"
#include "support/read_csv.hpp"

namespace fs = std::filesystem;
using namespace fragdem;

namespace {

using test_support::read_csv;

constexpr double kTargetStress = 0.3e6;  // [Pa]
constexpr double kRt = 0.25e-3;          // [m]

struct TinyEnergy {
  fs::path dir = fs::temp_directory_path() / "fragdem_energy_tiny";
  int rc = -1;
  nlohmann::json j;
  TinyEnergy() {
    fs::remove_all(dir);
    fs::create_directories(dir);
    // F = 100 N/mm x u up to 0.2 mm: W = 100 x 0.2^2 / 2 = 2 N mm.
    std::ofstream(dir / "load.csv")
        << "force [N],displacement [mm]\n0,0\n5,0.05\n12,0.12\n20,0.2\n";
    std::ofstream(dir / "initial.csv") << "diameter,percent_passing\n0.9e-3,0\n1.1e-3,100\n";
    std::ofstream(dir / "final.csv")
        << "diameter,percent_passing\n0.4e-3,0\n0.6e-3,15\n0.9e-3,40\n1.1e-3,100\n";
    run::EnergyRequest r;
    r.out_dir = (dir / "out").string();
    r.label = "tiny";
    r.load_file = (dir / "load.csv").string();
    r.initial_psd = (dir / "initial.csv").string();
    r.final_psd = (dir / "final.csv").string();
    r.mass = "1 g";
    r.psd_model = "measured";
    r.final_stress = "0.3 MPa";
    r.r_t = "0.25 mm";
    r.quiet = true;
    r.elastic_scenario =
        std::string(FRAGDEM_SOURCE_DIR) + "/examples/chapter5/estimation/elastic.toml";
    // A 4 mm cell, 3 mm sample: about 65 grains.  Gravity 100 m/s^2 and a loose settling
    // criterion only to settle faster (the weight stays below 0.1 % of the load): about 4 s
    // per seed on one core.
    r.elastic_overrides = {"generate[0].radius=2e-3",
                           "generate[0].height=5e-3",
                           "generate[0].solid_fraction=0.33",
                           "lab.cell_diameter=4e-3",
                           "lab.cell_height=5e-3",
                           "lab.sample_height=3e-3",
                           "lab.axial_strain=0.06",
                           "lab.deposit_ratio=0.3",
                           "output.history_every=50",
                           "run.gravity=\"0 0 -100 m/s^2\""};
    rc = run::run_energy(r);
    std::ifstream in(dir / "out" / "energy_estimate.json");
    if (in) j = nlohmann::json::parse(in);
  }
};

const TinyEnergy& tiny() {
  static const TinyEnergy t;
  return t;
}

}  // namespace

// One TEST: ctest runs each TEST in its own process, and the tiny case (three DEM runs, about
// 15 s) should run once, not once per check.
TEST(EnergyCommand, TinyCaseClosesAndUsesTheLedgerStrainEnergy) {
  ASSERT_EQ(tiny().rc, 0);
  for (const char* f : {"energy_estimate.md", "energy_estimate.csv", "energy_estimate.json"})
    EXPECT_TRUE(fs::exists(tiny().dir / "out" / f)) << f;

  // The balance closes.
  const auto& t = tiny().j.at("tests").at(0);
  const double input = t.at("input_j_per_kg"), elastic = t.at("elastic_j_per_kg"),
               breakage = t.at("breakage_j_per_kg"), redist = t.at("redistribution_j_per_kg");
  EXPECT_NEAR(input, 2.0, 1e-12);  // 2 N mm / 1 g = 2e-3 J / 1e-3 kg
  EXPECT_NEAR(input, elastic + breakage + redist, 1e-12 * input);
  const double s0 = tiny().j.at("surface_initial_m2_per_kg"),
               s1 = tiny().j.at("surface_final_m2_per_kg");
  EXPECT_GT(s1, s0);
  EXPECT_NEAR(breakage, 0.5 * (s1 - s0), 1e-12 * breakage);
  EXPECT_GT(elastic, 0.0);

  // The elastic energy is the ledger's strain energy of each DEM run at the target stress.
  const auto& es = tiny().j.at("elastic_step");
  const auto& runs = es.at("runs");
  ASSERT_EQ(runs.size(), 3u);
  const double kept = es.at("kept_mass_fraction"), removed = es.at("removed_surface_m2_per_kg");
  EXPECT_GT(removed, 0.0);  // fines below r_t were removed ...
  EXPECT_LT(kept, 1.0);     // ... and their mass
  double sum = 0;
  for (const auto& run : runs) {
    const fs::path d = run.at("dir").get<std::string>();
    const auto h = read_csv(d / "history.csv");
    const auto& stress = h.at("oedometer.axial_stress_top");
    std::size_t row = 0;
    while (row < stress.size() && !(stress[row] >= kTargetStress)) ++row;
    ASSERT_LT(row, stress.size());
    EXPECT_EQ(run.at("step").get<double>(), h.at("step")[row]);
    const double e = run.at("strain_energy_j");
    EXPECT_DOUBLE_EQ(e, h.at("strain_energy")[row]);
    EXPECT_GT(e, 0.0);
    const double m = run.at("mass_kg"), s = run.at("surface_m2");
    const double psi = kept * e / m + (e / s) * removed;
    EXPECT_NEAR(run.at("elastic_j_per_kg").get<double>(), psi, 1e-12 * psi);
    sum += psi;
    // The DEM sample: no grain below 2 r_t.
    const auto p = read_csv(d / "psd" / "initial.csv");
    for (double dia : p.at("equivalent_diameter")) EXPECT_GE(dia, 2 * kRt * (1 - 1e-9));
    EXPECT_GE(p.at("mass").size(), 10u);
  }
  EXPECT_NEAR(tiny().j.at("tests").at(0).at("elastic_j_per_kg").get<double>(), sum / 3,
              1e-12 * sum);
  EXPECT_NE(runs.at(0).at("strain_energy_j").get<double>(),
            runs.at(1).at("strain_energy_j").get<double>());
}
