// The arithmetic of the seed's energy estimation (sec. 5.3, theory/energy_estimate.hpp) against
// the seed's own tables 5.4, 5.5 and 5.6, and against closed forms.
//
// About the seed's table 5.6: for L1-L4 its "breakage" and "elastic" columns are swapped.  The
// printed "breakage" column holds the table 5.4 averages (L1: 1.54) and the printed "elastic"
// column holds Gamma x surface increase (L1: 0.5 N/m x 2224.84 mm^2/g = 1.11 N mm/g, printed
// 1.10).  For H1-H3 the columns are in order (H1: 0.5 x 6.23e4 mm^2/g = 31.15 N mm/g).
// The printed L values of Gamma x surface differ from the recomputed ones by up to 0.019 N mm/g
// (L1 1.112 vs 1.10, L2 1.269 vs 1.25, L4 2.140 vs 2.15); H2 and H3 by less than the rounding of
// their 3-digit surfaces (3.10e5, 5.60e5).  Table 5.4's H1 average (238.47) is not the mean of its
// three simulations (239.13); table 5.6 uses the printed average.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fragdem/run/energy_command.hpp"
#include "fragdem/theory/energy_estimate.hpp"

using namespace fragdem;
namespace fs = std::filesystem;

namespace {

struct SeedTest {
  const char* name;
  std::array<double, 3> elastic_sims;  // table 5.4 [N mm/g]
  double elastic_average;              // table 5.4 [N mm/g]
  double surface_increase;             // table 5.5 [mm^2/g]
  double surface_half_ulp;             // half a unit of its last printed digit [mm^2/g]
  double input;                        // table 5.6 [N mm/g]
  double breakage_printed;             // table 5.6 "breakage" column as printed
  double elastic_printed;              // table 5.6 "elastic" column as printed
  double redistribution;               // table 5.6
  bool swapped;                        // L1-L4: the two columns above are swapped
};

// Seed tables 5.4, 5.5, 5.6 (also examples/chapter5/seed_tables/*.csv).
const std::array<SeedTest, 7> kSeed = {{
    {"L1", {1.56, 1.48, 1.58}, 1.54, 2224.84, 0.005, 23.82, 1.54, 1.10, 21.18, true},
    {"L2", {2.31, 2.28, 2.31}, 2.30, 2537.18, 0.005, 29.97, 2.30, 1.25, 26.42, true},
    {"L3", {10.38, 10.51, 10.88}, 10.60, 4195.36, 0.005, 74.67, 10.60, 2.10, 61.98, true},
    {"L4", {13.31, 13.39, 13.35}, 13.35, 4280.13, 0.005, 77.37, 13.35, 2.15, 61.87, true},
    {"H1", {249.79, 239.23, 228.37}, 238.47, 6.23e4, 0.005e4, 926.17, 31.15, 238.47, 656.52, false},
    {"H2",
     {891.40, 882.44, 881.15},
     884.99,
     3.10e5,
     0.005e5,
     3136.33,
     154.95,
     884.99,
     2096.39,
     false},
    {"H3",
     {2352.90, 2335.00, 2336.55},
     2341.48,
     5.60e5,
     0.005e5,
     6529.99,
     279.80,
     2341.48,
     3908.70,
     false},
}};

constexpr double kPrinted = 0.005;  // rounding of a number printed with two decimals [N mm/g]
// A mean of three two-decimal numbers, itself printed with two decimals: the inputs' rounding
// moves it by up to 0.005, its own by 0.005 more (L3: 10.593 printed 10.60; H2: 884.997, 884.99).
constexpr double kAverageTol = 0.01;
// The largest gap between the seed's printed L breakage values and Gamma x its surfaces (L2).
constexpr double kSeedLGap = 0.02;

}  // namespace

TEST(EnergyEstimate, UnitsOfTheSeedTables) {
  // 1 N mm/g = 1e-3 J / 1e-3 kg; 1 mm^2/g = 1e-6 m^2 / 1e-3 kg.
  EXPECT_DOUBLE_EQ(theory::kNmmPerGram, 1.0);
  EXPECT_DOUBLE_EQ(theory::kSquareMmPerGram, 1e-3);
  EXPECT_DOUBLE_EQ(theory::kSurfaceFreeEnergy, 0.5);
}

TEST(EnergyEstimate, BreakageIsGammaTimesSurfaceIncreaseForAllSevenTests) {
  for (const auto& t : kSeed) {
    const double breakage = theory::breakage_energy(t.surface_increase * theory::kSquareMmPerGram) /
                            theory::kNmmPerGram;
    const double printed = t.swapped ? t.elastic_printed : t.breakage_printed;
    const double tol = 0.5 * t.surface_half_ulp * theory::kSquareMmPerGram + kPrinted +
                       (t.swapped ? kSeedLGap : 0);
    EXPECT_NEAR(breakage, printed, tol) << t.name;
  }
  // The example of the brief, exactly: H1, 6.23e4 mm^2/g x 0.5 N/m = 31.15 N mm/g.
  EXPECT_NEAR(theory::breakage_energy(6.23e4 * theory::kSquareMmPerGram, 0.5), 31.15, 1e-12);
}

TEST(EnergyEstimate, SwappedColumnsOfTableFiveSixForL1ToL4) {
  for (const auto& t : kSeed) {
    const double gs = 0.5 * t.surface_increase * theory::kSquareMmPerGram;
    if (t.swapped) {
      EXPECT_DOUBLE_EQ(t.breakage_printed, t.elastic_average) << t.name;  // the table 5.4 average
      EXPECT_NEAR(t.elastic_printed, gs, kPrinted + kSeedLGap) << t.name;
      EXPECT_GT(std::abs(t.breakage_printed - gs), 0.3)
          << t.name;  // the other reading does not fit
    } else {
      EXPECT_DOUBLE_EQ(t.elastic_printed, t.elastic_average) << t.name;
    }
  }
}

TEST(EnergyEstimate, PipelineReproducesTableFiveSix) {
  for (const auto& t : kSeed) {
    const double breakage = theory::breakage_energy(t.surface_increase * theory::kSquareMmPerGram);
    const auto b = theory::energy_balance(t.input, t.elastic_average, breakage);
    const double printed_breakage = t.swapped ? t.elastic_printed : t.breakage_printed;
    EXPECT_DOUBLE_EQ(b.input, t.input);
    EXPECT_DOUBLE_EQ(b.elastic, t.elastic_average);
    EXPECT_DOUBLE_EQ(b.input, b.elastic + b.breakage + b.redistribution);  // eq. 5.14 closes
    // Redistribution: the seed's own rounding (H1's printed row closes to 0.03) plus the gap
    // between the recomputed and the printed breakage.
    EXPECT_NEAR(b.redistribution, t.redistribution, std::abs(breakage - printed_breakage) + 0.035)
        << t.name;
  }
}

TEST(EnergyEstimate, PrintedTableFiveSixClosesToItsRounding) {
  for (const auto& t : kSeed)
    EXPECT_NEAR(t.input - t.breakage_printed - t.elastic_printed, t.redistribution, 0.035)
        << t.name;
}

TEST(EnergyEstimate, AverageOfThreeSimulationsIsTableFiveFourAverage) {
  for (const auto& t : kSeed) {
    const double m = theory::mean(t.elastic_sims);
    if (std::string(t.name) == "H1")
      EXPECT_NEAR(m, 239.13, kPrinted);  // the seed prints 238.47 (see the header)
    else
      EXPECT_NEAR(m, t.elastic_average, kAverageTol) << t.name;
  }
  EXPECT_THROW(theory::mean(std::vector<double>{}), std::invalid_argument);
}

TEST(EnergyEstimate, TrapezoidWorkOfALinearCurveIsExact) {
  // F = k u on unevenly spaced points: W = k u_end^2 / 2, exactly.
  const double k = 1.5e6;
  const std::vector<double> u = {0, 1e-5, 3e-5, 3.5e-5, 8e-5, 1.2e-4};
  std::vector<double> f;
  for (double x : u) f.push_back(k * x);
  EXPECT_NEAR(theory::work_input(u, f), 0.5 * k * 1.2e-4 * 1.2e-4, 1e-15);
  // Unloading back to the start gives back the work: the integral is signed.
  std::vector<double> u2 = u, f2 = f;
  for (int i = static_cast<int>(u.size()) - 2; i >= 0; --i) {
    u2.push_back(u[static_cast<std::size_t>(i)]);
    f2.push_back(f[static_cast<std::size_t>(i)]);
  }
  EXPECT_NEAR(theory::work_input(u2, f2), 0.0, 1e-15);
  EXPECT_THROW(theory::work_input(std::vector<double>{0}, std::vector<double>{1}),
               std::invalid_argument);
  EXPECT_THROW(theory::work_input(std::vector<double>{0, 1}, std::vector<double>{1}),
               std::invalid_argument);
}

TEST(EnergyEstimate, TrapezoidWorkConvergesAtSecondOrder) {
  // F = u^2 on [0, 1]: W = 1/3; the trapezoid error is 1/(6 N^2).
  auto work = [](int n) {
    std::vector<double> u, f;
    for (int i = 0; i <= n; ++i) {
      u.push_back(static_cast<double>(i) / n);
      f.push_back(u.back() * u.back());
    }
    return theory::work_input(u, f);
  };
  double prev = std::abs(work(10) - 1.0 / 3);
  EXPECT_NEAR(prev, 1.0 / 600, 1e-12);
  for (int n = 20; n <= 160; n *= 2) {
    const double err = std::abs(work(n) - 1.0 / 3);
    EXPECT_NEAR(prev / err, 4.0, 1e-6) << n;
    prev = err;
  }
}

TEST(EnergyEstimate, SurfacePerMassOfAUniformByMassPsd) {
  // F uniform by mass on [r1, r2]: s = int 3 / (rho r) dF = 3 ln(r2 / r1) / (rho (r2 - r1)).
  const double r1 = 0.4e-3, r2 = 0.6e-3, rho = 2750;
  auto f = [&](double r) { return r <= r1 ? 0.0 : r >= r2 ? 1.0 : (r - r1) / (r2 - r1); };
  const double exact = 3 * std::log(r2 / r1) / (rho * (r2 - r1));
  EXPECT_NEAR(theory::surface_per_mass(f, r1, r2, 400, rho), exact, 1e-5 * exact);
  // Equal spheres: s = 3 / (rho r).
  auto g = [&](double r) { return r < 0.5e-3 ? 0.0 : 1.0; };
  EXPECT_NEAR(theory::surface_per_mass(g, 0.5e-3 - 1e-12, 0.5e-3 + 1e-12, 1, rho),
              3 / (rho * 0.5e-3), 1e-6);
}

TEST(EnergyEstimate, RemovedParticlesGetTheEnergyOfTheirSurface) {
  // 10 J stored on 2 m^2 of particle surface: c = 5 J/m^2.
  const double c = theory::fit_energy_per_surface(10.0, 2.0);
  EXPECT_DOUBLE_EQ(c, 5.0);
  // Nothing removed: the DEM value itself.
  EXPECT_DOUBLE_EQ(theory::elastic_with_removed(7.0, 1.0, c, 0.0), 7.0);
  // 80 % of the mass kept, 0.1 m^2/kg of removed fines: 0.8 x 7 + 5 x 0.1.
  EXPECT_DOUBLE_EQ(theory::elastic_with_removed(7.0, 0.8, c, 0.1), 0.8 * 7.0 + 0.5);
  EXPECT_THROW(theory::fit_energy_per_surface(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(theory::elastic_with_removed(1.0, 0.0, 1.0, 0.0), std::invalid_argument);
}

TEST(EnergyEstimate, CommandRecomputesTheSeedTables) {
  const fs::path out = fs::temp_directory_path() / "fragdem_energy_tables";
  fs::remove_all(out);
  run::EnergyRequest r;
  r.tables_dir = std::string(FRAGDEM_SOURCE_DIR) + "/examples/chapter5/seed_tables";
  r.out_dir = out.string();
  r.quiet = true;
  ASSERT_EQ(run::run_energy(r), 0);
  std::ifstream in(out / "energy_estimate.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_NE(line.find("breakage_nmm_per_g"), std::string::npos);
  int rows = 0;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<std::string> c;
    for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
    ASSERT_EQ(c.size(), 11u) << line;  // test, e0, stress, surface, 3 simulations, 4 energies
    const auto& t = kSeed[static_cast<std::size_t>(rows)];
    EXPECT_EQ(c[0], t.name);
    const double input = std::stod(c[7]), breakage = std::stod(c[8]), elastic = std::stod(c[9]),
                 redist = std::stod(c[10]);
    EXPECT_DOUBLE_EQ(input, t.input);
    EXPECT_DOUBLE_EQ(elastic, t.elastic_average);
    EXPECT_NEAR(breakage, 0.5e-3 * t.surface_increase, 1e-9);
    EXPECT_NEAR(input, elastic + breakage + redist, 1e-9);
    ++rows;
  }
  EXPECT_EQ(rows, 7);
  EXPECT_TRUE(fs::exists(out / "energy_estimate.md"));
  EXPECT_TRUE(fs::exists(out / "energy_estimate.json"));
}

TEST(EnergyEstimate, CommandNamesAMissingFileAndColumn) {
  const fs::path dir = fs::temp_directory_path() / "fragdem_energy_errors";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "load.csv") << "a,b,c\n1,2,3\n";
  run::EnergyRequest r;
  r.out_dir = (dir / "out").string();
  r.quiet = true;
  r.load_file = (dir / "load.csv").string();
  r.initial_psd = (dir / "missing.csv").string();
  r.final_psd = r.initial_psd;
  testing::internal::CaptureStderr();
  EXPECT_EQ(run::run_energy(r), 2);
  std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("load.csv"), std::string::npos) << err;  // three columns: which are F and u?
  EXPECT_NE(err.find("--force-column"), std::string::npos) << err;
  r.force_column = "force";
  r.displacement_column = "b";
  testing::internal::CaptureStderr();
  EXPECT_EQ(run::run_energy(r), 2);
  err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("no column `force`"), std::string::npos) << err;
  EXPECT_NE(err.find("a, b, c"), std::string::npos) << err;
  std::ofstream(dir / "load2.csv") << "force [kN],displacement [mm]\n0,0\n1,1\n";
  r.load_file = (dir / "load2.csv").string();
  r.force_column.clear();
  r.displacement_column.clear();
  testing::internal::CaptureStderr();
  EXPECT_EQ(run::run_energy(r), 2);
  err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("missing.csv"), std::string::npos) << err;
  EXPECT_NE(err.find("initial PSD"), std::string::npos) << err;
}
