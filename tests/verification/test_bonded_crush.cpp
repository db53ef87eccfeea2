// A bonded grain crushed to pieces: the energy ledger must still close once bonds store and
// release energy (the work of the platens = kinetic + stored in contacts and bonds + friction
// + energy released by broken bonds, within 0.5 % of the work), and the bond pass must give the
// same answer on two threads as on one.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "fragdem/io/scenario_reader.hpp"
#include "fragdem/lab/protocols/crush_lab.hpp"
#include "fragdem/lab/world_builder.hpp"
#include "fragdem/run/run_driver.hpp"
#include "support/run_json_units.hpp"

namespace fs = std::filesystem;
using namespace fragdem;

namespace {

// 257 balls, 1206 bonds with normally scattered strengths; undamped and fast, so fragments
// fly off and bonds break in dynamic conditions, the hard case for the ledger.
const char* kGrain = R"(
[run]
seed = 3
threads = 1
[[material]]
name = "ball"
law = "linear"
density = "2500 kg/m^3"
kn = "1e5 N/m"
friction = 0.5
[[material]]
name = "platen"
law = "linear"
density = "7800 kg/m^3"
kn = "1e30 N/m"
friction = 0.5
[[bond_type]]
name = "b"
normal_stiffness = "1e13 N/m^3"
shear_stiffness = "4e12 N/m^3"
tensile_strength = "20 MPa"
strength_distribution = "normal"
strength_cv = 0.2
[[generate]]
kind = "hcp_cluster"
material = "ball"
radius = "0.05 mm"
diameter = "0.8 mm"
flatten = 0.05
bond = "b"
[lab]
test = "single_grain_crush"
platen_material = "platen"
platen_velocity = "0.05 m/s"
post_peak_displacement = "0.02 mm"
[output]
history_every = 500
)";

}  // namespace

TEST(BondedCrush, EnergyLedgerClosesThroughBreakage) {
  const fs::path dir = fs::temp_directory_path() / "fragdem_bonded_crush";
  fs::remove_all(dir);
  fs::create_directories(dir);
  { std::ofstream(dir / "grain.toml") << kGrain; }
  run::RunRequest r;
  r.scenario_file = (dir / "grain.toml").string();
  r.out_dir = (dir / "out").string();
  r.quiet = true;
  ASSERT_EQ(run::run_scenario(r), run::kExitCompleted);
  const auto j = nlohmann::json::parse(std::ifstream(dir / "out" / "run.json"));
  fragdem::test_support::expect_known_units(
      j, dir / "out");  // every result and column has its unit listed
  const auto& f = j.at("final");
  const double work = f.at("boundary_work").get<double>();
  ASSERT_GT(work, 0);
  EXPECT_GT(f.at("bonds_broken").get<double>(), 300) << "the test must exercise breakage";
  EXPECT_GT(f.at("bond_breakage_energy").get<double>(), 0.1 * work);
  EXPECT_LT(std::abs(f.at("energy_residual").get<double>()), 0.005 * work);
  // The lab's results: a first peak, then fragments.
  const auto& res = j.at("results");
  EXPECT_EQ(res.at("fragmented").get<double>(), 1.0);
  EXPECT_GT(res.at("first_peak_force").get<double>(), 0.0);
  EXPECT_LT(res.at("largest_fragment_mass_fraction").get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(
      res.at("tensile_strength").get<double>(),
      0.9 * res.at("first_peak_force").get<double>() / (0.8e-3 * 0.8e-3));  // seed eq. 3.1
  EXPECT_TRUE(fs::exists(dir / "out" / "fragments.csv"));
}

TEST(BondedCrush, TwoThreadsGiveTheSameLoadingCurveAsOne) {
  auto scenario = io::read_scenario_string(kGrain, "grain.toml");
  auto run = [&](int threads) {
    auto built = lab::build_world(scenario, threads);
    built.options.min_particles_per_thread = 1;  // force the threaded path on this small grain
    const auto stages = lab::lab_stages(scenario, built.world);
    engine::Engine e(built.world, built.options);
    e.initialise();
    EXPECT_EQ(e.threads(), threads);
    for (const auto& a : stages.back().set)
      lab::apply_set(a, built.world, e, lab::protocol_for(scenario));
    std::vector<double> force;
    const int top = built.world.wall_index("top");
    for (int s = 0; s < 3000; ++s) {
      e.step(false);
      if (s % 100 == 0) force.push_back(built.world.walls[static_cast<std::size_t>(top)].force.z());
    }
    return std::pair{force, built.world.bond_breaks.size()};
  };
  const auto [f1, b1] = run(1);
  const auto [f2, b2] = run(2);
  ASSERT_EQ(f1.size(), f2.size());
  // Summation order differs between thread counts, so agreement is to round-off, not bits.
  for (std::size_t k = 0; k < f1.size(); ++k)
    EXPECT_NEAR(f2[k], f1[k], 1e-9 * std::abs(f1[k]) + 1e-15) << k;
  EXPECT_EQ(b1, b2);
}
