// A reduced version of the seed's oedometer test with replacement breakage (docs/validation/
// chapter4.md has the full one): examples/chapter4/oedometer.toml in a 6 mm cell (about 40
// grains, 3.5 mm sample) compressed to 15 % strain.  Checked against laws the run must obey,
// not against its own numbers:
//  - momentum balance of the sample: the platens and the cell carry the load between them
//    (the weight and the inertia are small against the load at 0.1 m/s);
//  - every grain broke with its criterion stress at or above its strength;
//  - mass: the sample at the start of the compression = the sample at the end + the mass the
//    replacements report lost;
//  - the void ratio follows from the platen gap and the solid volume;
//  - breakage indices and shapes are reported, and the PSD got finer;
//  - energy (seed ch. 5): the work of the platens and gravity is accounted for by the ledger's
//    terms to 0.1 % at every row (the issue asks 1 % over the test), and the surface the
//    cracks opened is at least that of the split planes, pi d^2 / 2 per split.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "fragdem/run/run_driver.hpp"
#include "support/read_csv.hpp"
#include "support/run_json_units.hpp"

namespace fs = std::filesystem;
using namespace fragdem;

namespace {

constexpr double kCellRadius = 3e-3;  // [m]
constexpr double kDensity = 2180;     // zeolite, seed table 4.2 [kg/m^3]

using test_support::read_csv;

double sum(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s;
}

struct ReducedOedometer {
  fs::path out = fs::temp_directory_path() / "fragdem_oedometer_reduced";
  nlohmann::json run;
  ReducedOedometer() {
    fs::remove_all(out);
    run::RunRequest r;
    r.scenario_file = std::string(FRAGDEM_SOURCE_DIR) + "/examples/chapter4/oedometer.toml";
    r.out_dir = out.string();
    r.quiet = true;
    r.threads = 1;
    r.overrides = {"generate[0].radius=3e-3",
                   "generate[0].height=8e-3",
                   "lab.cell_diameter=6e-3",
                   "lab.cell_height=8e-3",
                   "lab.sample_height=3.5e-3",
                   "lab.axial_strain=0.15",
                   "lab.psd_strains=[0,0.05,0.1,0.15]",
                   "lab.deposit_ratio=0.1",
                   "lab.deposit_friction=0.2",
                   "output.history_every=500",
                   "output.snapshot_every=1000000"};
    EXPECT_EQ(run::run_scenario(r), run::kExitCompleted);
    run = nlohmann::json::parse(std::ifstream(out / "run.json"));
    fragdem::test_support::expect_known_units(run,
                                              out);  // every result and column has its unit listed
  }
};

const ReducedOedometer& reduced() {
  static const ReducedOedometer r;
  return r;
}

}  // namespace

static void platens_and_cell_balance_the_load() {
  const auto h = read_csv(reduced().out / "history.csv");
  const auto& top = h.at("wall.top.fz");
  const auto& bottom = h.at("wall.bottom.fz");
  const auto& cell = h.at("wall.cell.fz");
  const double peak = *std::max_element(top.begin(), top.end());
  ASSERT_GT(peak, 10.0);  // N: the sample was loaded (about 1 MPa over the 6 mm cell)
  std::vector<double> rel;
  for (std::size_t k = 0; k < top.size(); ++k)
    if (top[k] >= 0.25 * peak) rel.push_back(std::abs(top[k] + bottom[k] + cell[k]) / top[k]);
  ASSERT_GE(rel.size(), 5u);
  std::sort(rel.begin(), rel.end());
  // Breakage events shake the sample: single rows may be off by some %, the median not.
  EXPECT_LT(rel[rel.size() / 2], 0.02);
  EXPECT_LT(sum(rel) / static_cast<double>(rel.size()), 0.05);
}

static void grains_break_only_when_their_stress_reaches_their_strength() {
  const auto g = read_csv(reduced().out / "grain_breaks.csv");
  ASSERT_GE(g.at("stress").size(), 1u);
  for (std::size_t k = 0; k < g.at("stress").size(); ++k) {
    EXPECT_GE(g.at("stress")[k], g.at("strength")[k]) << "break " << k;
    EXPECT_GE(g.at("diameter")[k], 0.2e-3) << "break " << k;  // breakage.min_diameter
  }
  EXPECT_EQ(reduced().run.at("breakage").at("grains_broken").get<double>(),
            static_cast<double>(g.at("stress").size()));
}

static void sample_mass_closes_with_the_reported_loss() {
  const auto& out = reduced().out;
  const auto initial = read_csv(out / "psd" / "initial.csv");
  const auto final_psd = read_csv(out / "psd" / "psd_3.csv");
  const auto g = read_csv(out / "grain_breaks.csv");
  // The initial PSD is written after step N of the compression ("# ..., step N"): earlier
  // replacements are already in it.
  std::ifstream in(out / "psd" / "initial.csv");
  std::string comment;
  std::getline(in, comment);
  const auto at = comment.rfind("step ");
  ASSERT_NE(at, std::string::npos);
  const double start_step = std::stod(comment.substr(at + 5));
  double lost = 0;
  for (std::size_t k = 0; k < g.at("step").size(); ++k)
    if (g.at("step")[k] > start_step) lost += g.at("mass_lost")[k];
  const double m0 = sum(initial.at("mass")), m1 = sum(final_psd.at("mass"));
  EXPECT_NEAR(m1 + lost, m0, 1e-9 * m0);
  EXPECT_GT(lost, 0.0);  // the hybrid template keeps 55.5 % of the volume
}

static void void_ratio_follows_from_gap_and_solid_volume() {
  const auto& r = reduced().run.at("results");
  const auto final_psd = read_csv(reduced().out / "psd" / "psd_3.csv");
  const double solid = sum(final_psd.at("mass")) / kDensity;
  const double gap = r.at("sample_height").get<double>();
  // The last PSD is written at 15 % strain, the last step too: the same sample.
  const double e = (std::numbers::pi * kCellRadius * kCellRadius * gap - solid) / solid;
  EXPECT_NEAR(r.at("void_ratio").get<double>(), e, 1e-6 * e);
  EXPECT_NEAR(r.at("axial_strain").get<double>(), 0.15, 1e-3);
}

static void reports_breakage_indices_and_shapes() {
  const auto& r = reduced().run.at("results");
  const double hardin = r.at("hardin_breakage").get<double>();
  EXPECT_GT(hardin, 0.0);
  EXPECT_LT(hardin, 1.0);
  EXPECT_LE(r.at("d15_final").get<double>(), r.at("d15_initial").get<double>());
  double fr_total = 0;
  for (const char* bin :
       {"fr_percent_0.0_0.1", "fr_percent_0.1_0.2", "fr_percent_0.2_0.3", "fr_percent_0.3_0.4",
        "fr_percent_0.4_0.5", "fr_percent_0.5_0.6", "fr_percent_0.6_0.7", "fr_percent_0.7_0.8",
        "fr_percent_0.8_0.9", "fr_percent_0.9_1.0"})
    fr_total += r.at(bin).get<double>();
  EXPECT_NEAR(fr_total, 100.0, 1e-9);
  const auto shape = read_csv(reduced().out / "shape.csv");
  EXPECT_EQ(static_cast<double>(shape.at("flatness").size()),
            r.at("shape_particles").get<double>());
  // Fragment clusters are not spheres: some particle has FR < 0.9.
  EXPECT_LT(*std::min_element(shape.at("flatness").begin(), shape.at("flatness").end()), 0.9);
  // compress_dt = 1e-7 s keeps the fictitious inertia of density scaling small.
  EXPECT_LT(reduced().run.at("final").at("scaled_mass_ratio").get<double>(), 1.2);
}

static void energy_ledger_closes_through_breakage() {
  const auto h = read_csv(reduced().out / "history.csv");
  const auto& w = h.at("boundary_work");
  const auto& g = h.at("gravity_work");
  const auto& res = h.at("energy_residual");
  const double work = w.back() + g.back();
  ASSERT_GT(work, 0.0);
  double worst = 0;
  for (std::size_t k = 0; k < res.size(); ++k) worst = std::max(worst, std::abs(res[k]));
  EXPECT_LT(worst, 1e-3 * work);
  // Breakage took energy out: replacement and broken bonds, and the terms are non-trivial.
  EXPECT_GT(h.at("replacement_energy").back(), 0.01 * work);
  EXPECT_GT(h.at("friction_dissipated").back(), 0.1 * work);
  // New surface: every split opens two discs of its grain's diameter; broken bonds add more.
  const auto gb = read_csv(reduced().out / "grain_breaks.csv");
  double splits = 0;
  for (double d : gb.at("diameter")) splits += 0.5 * std::numbers::pi * d * d;
  const double surface = h.at("surface_created").back();
  EXPECT_GE(surface, splits * (1 - 1e-12));
  EXPECT_NEAR(h.at("breakage_surface_energy").back(), 0.5 * surface,
              1e-12 * surface);  // Gamma 0.5 N/m
}

// One test, one run: ctest starts a process per TEST, and the run is the expensive part.
TEST(OedometerReduced, ObeysBalanceStrengthMassAndGeometry) {
  {
    SCOPED_TRACE("energy_ledger_closes_through_breakage");
    energy_ledger_closes_through_breakage();
  }
  {
    SCOPED_TRACE("platens_and_cell_balance_the_load");
    platens_and_cell_balance_the_load();
  }
  {
    SCOPED_TRACE("grains_break_only_when_their_stress_reaches_their_strength");
    grains_break_only_when_their_stress_reaches_their_strength();
  }
  {
    SCOPED_TRACE("sample_mass_closes_with_the_reported_loss");
    sample_mass_closes_with_the_reported_loss();
  }
  {
    SCOPED_TRACE("void_ratio_follows_from_gap_and_solid_volume");
    void_ratio_follows_from_gap_and_solid_volume();
  }
  {
    SCOPED_TRACE("reports_breakage_indices_and_shapes");
    reports_breakage_indices_and_shapes();
  }
}
