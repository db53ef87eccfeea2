// `fragdem plot`: the least-squares fits (fit_curve) against exact and hand-computed answers,
// and the figures gnuplot draws for a run directory and a sweep directory.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fragdem/run/plot_fit.hpp"
#include "fragdem/run/plot_gnuplot.hpp"
#include "support/cli.hpp"
#include "support/glass_material.hpp"
#include "support/read_csv.hpp"
#include "support/recording_gnuplot.hpp"
#include "support/slurp.hpp"

namespace fs = std::filesystem;
using fragdem::run::fit_curve;
using fragdem::run::FitModel;
using fragdem::test_support::recording_gnuplot;
using fragdem::test_support::run_cli;
using fragdem::test_support::slurp;

namespace {

fs::path plot_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("fragdem_plot_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void expect_png(const fs::path& p) {
  ASSERT_TRUE(fs::exists(p)) << p;
  const std::string bytes = slurp(p);
  ASSERT_GT(bytes.size(), 8u) << p;
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << p;
}

const std::vector<double> kX{0.5, 1, 1.5, 2, 3, 4.5};

// The rows of the datablock $d in a recorded script.
std::vector<std::pair<double, double>> datablock_rows(const std::string& script) {
  std::vector<std::pair<double, double>> rows;
  std::istringstream in(script.substr(script.find("$d << EOD\n") + 10));
  std::string line;
  while (std::getline(in, line) && line != "EOD") {
    std::istringstream l(line);
    double x = 0, y = 0;
    l >> x >> y;
    rows.emplace_back(x, y);
  }
  return rows;
}

// DIR/summary.csv as `fragdem sweep` writes it, opened with its header row written.
std::ofstream summary_csv(const fs::path& d, const std::string& header) {
  std::ofstream s(d / "summary.csv");
  s.precision(17);
  s << header << "\n";
  return s;
}

}  // namespace

TEST(PlotFit, LinearRecoversExactCoefficients) {
  std::vector<double> y;
  for (double x : kX) y.push_back(-2.5 + 4.25 * x);
  const auto f = fit_curve(FitModel::kLinear, kX, y);
  ASSERT_TRUE(f) << f.error();
  EXPECT_NEAR(f.value().coefficients[0], -2.5, 1e-12);
  EXPECT_NEAR(f.value().coefficients[1], 4.25, 1e-12);
  EXPECT_NEAR(f.value().r_squared, 1.0, 1e-12);
  EXPECT_EQ(f.value().points, kX.size());
}

TEST(PlotFit, PowerRecoversExactCoefficients) {
  std::vector<double> y;
  for (double x : kX) y.push_back(3.2 * std::pow(x, -1.7));
  const auto f = fit_curve(FitModel::kPower, kX, y);
  ASSERT_TRUE(f) << f.error();
  EXPECT_NEAR(f.value().coefficients[0], 3.2, 1e-12);
  EXPECT_NEAR(f.value().coefficients[1], -1.7, 1e-12);
  EXPECT_NEAR(f.value().r_squared, 1.0, 1e-12);
}

TEST(PlotFit, QuadraticRecoversExactCoefficientsAtSmallScale) {
  // x in metres (1e-4), as a swept radius would be: the centring keeps the normal equations sane.
  std::vector<double> x, y;
  for (double v : kX) {
    x.push_back(v * 1e-4);
    y.push_back(7.0 - 3e4 * v * 1e-4 + 2e8 * (v * 1e-4) * (v * 1e-4));
  }
  const auto f = fit_curve(FitModel::kQuadratic, x, y);
  ASSERT_TRUE(f) << f.error();
  EXPECT_NEAR(f.value().coefficients[0], 7.0, 1e-9);
  EXPECT_NEAR(f.value().coefficients[1] / -3e4, 1.0, 1e-9);
  EXPECT_NEAR(f.value().coefficients[2] / 2e8, 1.0, 1e-9);
  EXPECT_NEAR(f.value().r_squared, 1.0, 1e-12);
}

TEST(PlotFit, NoisyDataMatchHandComputedLeastSquares) {
  // Linear: x = 0..3, y = 1 3 2 5.  Sxx = 5, Sxy = 5.5: b = 1.1, a = 2.75 - 1.1 * 1.5 = 1.1;
  // residuals -0.1 0.8 -1.3 0.6: SS_res = 2.7, SS_tot = 8.75, R^2 = 1 - 2.7/8.75.
  {
    const auto f = fit_curve(FitModel::kLinear, std::vector<double>{0, 1, 2, 3},
                             std::vector<double>{1, 3, 2, 5});
    ASSERT_TRUE(f) << f.error();
    EXPECT_NEAR(f.value().coefficients[0], 1.1, 1e-12);
    EXPECT_NEAR(f.value().coefficients[1], 1.1, 1e-12);
    EXPECT_NEAR(f.value().r_squared, 1 - 2.7 / 8.75, 1e-12);
  }
  // Quadratic: x = -1 0 1 2, y = 2 1 3 5.  Normal equations
  //   4a + 2b + 6c = 11,  2a + 6b + 8c = 11,  6a + 8b + 18c = 25
  // give a = 29/20, b = 7/20, c = 3/4; R^2 = 166/175 (exact fractions).
  {
    const auto f = fit_curve(FitModel::kQuadratic, std::vector<double>{-1, 0, 1, 2},
                             std::vector<double>{2, 1, 3, 5});
    ASSERT_TRUE(f) << f.error();
    EXPECT_NEAR(f.value().coefficients[0], 29.0 / 20, 1e-12);
    EXPECT_NEAR(f.value().coefficients[1], 7.0 / 20, 1e-12);
    EXPECT_NEAR(f.value().coefficients[2], 3.0 / 4, 1e-12);
    EXPECT_NEAR(f.value().r_squared, 166.0 / 175, 1e-12);
  }
  // Power: x = 1 2 4 8 (ln x = k ln 2, k = 0..3, mean 1.5 ln 2, Sxx = 5 ln^2 2), y = 3 5 13 20:
  //   b = sum (k - 1.5) ln y_k / (5 ln 2) = (1.5 ln(20/3) + 0.5 ln(13/5)) / (5 ln 2)
  //   ln a = mean(ln y) - 1.5 b ln 2.
  {
    const double b = (1.5 * std::log(20.0 / 3) + 0.5 * std::log(13.0 / 5)) / (5 * std::log(2.0));
    const double a = std::exp(std::log(3.0 * 5 * 13 * 20) / 4 - 1.5 * b * std::log(2.0));
    const auto f = fit_curve(FitModel::kPower, std::vector<double>{1, 2, 4, 8},
                             std::vector<double>{3, 5, 13, 20});
    ASSERT_TRUE(f) << f.error();
    EXPECT_NEAR(f.value().coefficients[0], a, 1e-12);
    EXPECT_NEAR(f.value().coefficients[1], b, 1e-12);
    EXPECT_NEAR(b, 0.9589408405752349, 1e-12);
    EXPECT_NEAR(f.value().r_squared, 0.9784775128441543, 1e-12);  // in log-log space
  }
}

TEST(PlotFit, ImpossibleFitsSayWhy) {
  EXPECT_FALSE(fit_curve(FitModel::kLinear, std::vector<double>{1, 1}, std::vector<double>{1, 2}));
  EXPECT_FALSE(
      fit_curve(FitModel::kQuadratic, std::vector<double>{1, 2}, std::vector<double>{1, 2}));
  const auto p =
      fit_curve(FitModel::kPower, std::vector<double>{0, 1, 2}, std::vector<double>{1, 2, 3});
  ASSERT_FALSE(p);
  EXPECT_NE(p.error().find("x > 0"), std::string::npos) << p.error();
  // Constant y is fitted exactly: R^2 = 1 by convention.
  const auto c =
      fit_curve(FitModel::kLinear, std::vector<double>{1, 2, 3}, std::vector<double>{4, 4, 4});
  ASSERT_TRUE(c);
  EXPECT_NEAR(c.value().coefficients[1], 0.0, 1e-15);
  EXPECT_EQ(c.value().r_squared, 1.0);
}

TEST(PlotFit, EquationText) {
  const auto f =
      fit_curve(FitModel::kLinear, std::vector<double>{0, 1}, std::vector<double>{1.5, -0.5});
  ASSERT_TRUE(f);
  EXPECT_EQ(f.value().equation(), "y = 1.5 - 2 x");
}

TEST(Plot, RunDirectoryGivesEnergyPng) {
  SKIP_WITHOUT_GNUPLOT();
  const fs::path d = plot_dir("run");
  std::ofstream(d / "two.toml") << "[run]\nname = \"two\"\n"
                                << fragdem::test_support::kGlassMaterial << R"([[particle]]
material = "glass"
radius = "1 cm"
position = [0, 0, 0]
velocity = "0 0 1 m/s"
[[particle]]
material = "glass"
radius = "1 cm"
position = "0 0 2.05 cm"
[[stage]]
name = "go"
until = { steps = 60 }
[output]
history_every = 5
)";
  const auto r = run_cli("run " + (d / "two.toml").string() + " --out " + (d / "out").string() +
                             " --quiet --threads 1",
                         d);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto p = run_cli("plot " + (d / "out").string(), d);
  ASSERT_EQ(p.code, 0) << p.err;
  expect_png(d / "out" / "energy.png");
  EXPECT_NE(p.out.find("energy.png"), std::string::npos) << p.out;
  // Any two history columns, into a named file.
  const auto q = run_cli("plot " + (d / "out").string() + " --x time --y kinetic_energy --out " +
                             (d / "ke.png").string(),
                         d);
  ASSERT_EQ(q.code, 0) << q.err;
  expect_png(d / "ke.png");
  // The energy figure takes a time and an energy unit; a displacement unit for time is refused.
  const auto k =
      run_cli("plot " + (d / "out").string() + " --x-unit ms --y-unit mJ", d, recording_gnuplot(d));
  ASSERT_EQ(k.code, 0) << k.err;
  const std::string k_script = slurp(d / "script.gp");
  EXPECT_NE(k_script.find("set xlabel 'time [ms]'"), std::string::npos) << k_script;
  EXPECT_NE(k_script.find("set ylabel 'energy [mJ]'"), std::string::npos) << k_script;
  {
    // The values too: time and kinetic energy (the datablock's first two columns) times 1000.
    const auto history = test_support::read_csv(d / "out" / "history.csv");
    const auto rows = datablock_rows(k_script);
    ASSERT_EQ(rows.size(), history.at("time").size());
    const std::size_t last = rows.size() - 1;
    EXPECT_NEAR(rows[last].first, 1e3 * history.at("time")[last], 1e-9 * rows[last].first);
    EXPECT_NEAR(rows[last].second, 1e3 * history.at("kinetic_energy")[last],
                1e-9 * rows[last].second);
    EXPECT_GT(rows[last].second, 0.0);
  }
  const auto t = run_cli("plot " + (d / "out").string() + " --x-unit mm", d);
  EXPECT_EQ(t.code, 2);
  EXPECT_NE(t.err.find("column `time` is a time (s), not a length"), std::string::npos) << t.err;
  const auto bad = run_cli("plot " + (d / "out").string() + " --y kinetc_energy", d);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("did you mean `kinetic_energy`"), std::string::npos) << bad.err;
}

TEST(Plot, LabRunGivesForceDisplacementAndBrokenBonds) {
  SKIP_WITHOUT_GNUPLOT();
  const fs::path d = plot_dir("lab");
  {
    std::ofstream h(d / "history.csv");
    h << "time,step,kinetic_energy,lab.platen_displacement,lab.platen_force,lab.broken_bonds\n";
    for (int i = 0; i <= 100; ++i) {
      const double u = i * 1e-6;  // m
      const double f = u < 6e-5 ? 1e4 * u : 0.6 * std::exp(-(u - 6e-5) / 1e-5);
      h << i * 1e-5 << "," << i << ",0," << u << "," << f << "," << (u < 6e-5 ? 0 : i - 60) << "\n";
    }
  }
  std::ofstream(d / "run.json") << R"({"status": "completed", "name": "crush",
    "results": {"first_peak_force": 0.6, "displacement_at_peak": 6e-05}})";
  const auto p = run_cli("plot " + d.string(), d);
  ASSERT_EQ(p.code, 0) << p.err;
  expect_png(d / "force_displacement.png");
  expect_png(d / "broken_bonds.png");
  EXPECT_FALSE(fs::exists(d / "energy.png"));
  // history.csv's units are known (run.json history_units): a force converts to kN, not to MPa.
  const auto k = run_cli("plot " + d.string() +
                             " --x lab.platen_displacement --x-unit mm"
                             " --y lab.platen_force --y-unit kN --y-from-zero",
                         d, recording_gnuplot(d));
  ASSERT_EQ(k.code, 0) << k.err;
  expect_png(d / "lab_platen_force_vs_lab_platen_displacement.png");
  const std::string script = slurp(d / "script.gp");
  // Labelled by quantity, not by column name.
  EXPECT_NE(script.find("set xlabel 'platen displacement [mm]'"), std::string::npos) << script;
  EXPECT_NE(script.find("set ylabel 'platen force [kN]'"), std::string::npos) << script;
  EXPECT_NE(script.find("set yrange [0:*]"), std::string::npos);
  const auto rows = datablock_rows(script);
  ASSERT_EQ(rows.size(), 101u);
  EXPECT_NEAR(rows[60].first, 0.06, 1e-12);   // 60 um in mm
  EXPECT_NEAR(rows[60].second, 6e-4, 1e-15);  // the 0.6 N peak in kN
  EXPECT_NEAR(rows[30].second, 3e-4, 1e-15);
  // A count is dimensionless: it has no kN either.
  const auto c = run_cli("plot " + d.string() + " --y lab.broken_bonds --y-unit kN", d);
  EXPECT_EQ(c.code, 2);
  EXPECT_NE(c.err.find("column `lab.broken_bonds` is a dimensionless"), std::string::npos) << c.err;
  // The default figures draw the displacement in mm unless told otherwise: 60 um is 0.06 mm.
  const auto m = run_cli("plot " + d.string(), d, recording_gnuplot(d));
  ASSERT_EQ(m.code, 0) << m.err;
  const std::string mm_script = slurp(d / "script.gp");
  EXPECT_NE(mm_script.find("set xlabel 'platen displacement [mm]'"), std::string::npos);
  EXPECT_NE(mm_script.find("set ylabel 'platen force [N]'"), std::string::npos);
  EXPECT_NEAR(datablock_rows(mm_script)[60].first, 0.06, 1e-12);
  EXPECT_NE(mm_script.find("first peak: 0.6 N at 0.06 mm"), std::string::npos);
  // ... and take units for their force and displacement axes, the peak marker converted with
  // its curve; the broken-bonds figure keeps its count on the converted displacement axis.
  const auto u =
      run_cli("plot " + d.string() + " --x-unit um --y-unit kN", d, recording_gnuplot(d));
  ASSERT_EQ(u.code, 0) << u.err;
  const std::string u_script = slurp(d / "script.gp");
  EXPECT_NE(u_script.find("set xlabel 'platen displacement [um]'"), std::string::npos);
  EXPECT_NE(u_script.find("set ylabel 'platen force [kN]'"), std::string::npos);
  EXPECT_NE(u_script.find("set ylabel 'broken bonds'"), std::string::npos);
  EXPECT_NE(u_script.find("first peak: 0.0006 kN at 60 um"), std::string::npos) << u_script;
  const auto u_rows = datablock_rows(u_script);
  ASSERT_EQ(u_rows.size(), 101u);
  EXPECT_NEAR(u_rows[60].first, 60.0, 1e-9);
  EXPECT_NEAR(u_rows[60].second, 6e-4, 1e-15);
  // A Brazilian or uniaxial test reports its peak as peak_force: marked the same way.
  {
    std::ofstream(d / "run.json") << R"({"status": "completed", "name": "uct",
      "results": {"peak_force": 0.6, "displacement_at_peak": 6e-05, "strength": 1e6}})";
    const auto c = run_cli("plot " + d.string() + " --y-unit kN", d, recording_gnuplot(d));
    ASSERT_EQ(c.code, 0) << c.err;
    EXPECT_NE(slurp(d / "script.gp").find("'peak: 0.0006 kN at 0.06 mm'"), std::string::npos);
  }
  // A unit of the wrong dimension is refused on the default figures too.
  const auto w = run_cli("plot " + d.string() + " --y-unit MPa", d);
  EXPECT_EQ(w.code, 2);
  EXPECT_NE(w.err.find("column `lab.platen_force` is a force (N), not a pressure"),
            std::string::npos)
      << w.err;
  const auto e = run_cli("plot " + d.string() + " --y lab.platen_force --y-unit MPa", d);
  EXPECT_EQ(e.code, 2);
  EXPECT_NE(e.err.find("--y-unit MPa: column `lab.platen_force` is a force (N), not a pressure"),
            std::string::npos)
      << e.err;
}

TEST(Plot, SweepSummaryFitsAndFitsJson) {
  SKIP_WITHOUT_GNUPLOT();
  const fs::path d = plot_dir("sweep");
  {
    // y = 2 x^1.5 exactly, x written with a unit as a range sweep writes it.
    auto s = summary_csv(
        d, "run,generate[0].radius,seed,status,exit_code,wall_seconds,first_peak_force,error");
    const double xs[] = {0.1, 0.2, 0.3, 0.4};
    for (int i = 0; i < 4; ++i)
      s << i << "," << xs[i] << " mm,1,completed,0,0.5," << 2 * std::pow(xs[i], 1.5) << ",\n";
    s << "4,0.5 mm,1,failed,1,0.5,,\"escaped, at step 3\"\n";
  }
  const auto p = run_cli("plot " + d.string() + " --fit power", d);
  ASSERT_EQ(p.code, 0) << p.err;
  expect_png(d / "first_peak_force_vs_generate_0_radius.png");
  EXPECT_NE(
      p.out.find(
          "fit x=generate[0].radius y=first_peak_force model=power a=2 b=1.5 r2=1 n=4 x_unit=mm"),
      std::string::npos)
      << p.out;
  const auto fits = nlohmann::json::parse(slurp(d / "fits.json"));
  ASSERT_EQ(fits["fits"].size(), 1u);
  const auto& f = fits["fits"][0];
  EXPECT_EQ(f["model"], "power");
  EXPECT_EQ(f["points"], 4);  // the failed row is left out
  EXPECT_NEAR(f["coefficients"]["a"].get<double>(), 2.0, 1e-12);
  EXPECT_NEAR(f["coefficients"]["b"].get<double>(), 1.5, 1e-12);
  EXPECT_NEAR(f["r_squared"].get<double>(), 1.0, 1e-12);
  EXPECT_EQ(f["x_unit"], "mm");
  // --out needs exactly one figure: here there is one.
  const auto q =
      run_cli("plot " + d.string() + " --fit quadratic --out " + (d / "q.png").string(), d);
  ASSERT_EQ(q.code, 0) << q.err;
  expect_png(d / "q.png");
  EXPECT_NE(q.out.find("model=quadratic"), std::string::npos) << q.out;
}

// A strength recorded in Pa (run.json results are SI), swept over a quantity in MPa: --y-unit
// draws and fits it in MPa, so the line's coefficients are the Pa ones divided by 1e6.
TEST(Plot, SweepUnitsConvertTheFitAndCheckTheDimension) {
  SKIP_WITHOUT_GNUPLOT();
  const fs::path d = plot_dir("sweep_units");
  {
    auto s = summary_csv(
        d,
        "run,bond_type.granite.tensile_strength,seed,status,exit_code,wall_seconds,strength,error");
    const double sigma[] = {3.5, 5, 7.5, 15};
    for (int i = 0; i < 4; ++i)
      s << i << "," << sigma[i] << " MPa,1,completed,0,10," << (20.0 + 0.8 * sigma[i]) * 1e6
        << ",\n";
  }
  const std::string png = (d / "ucs.png").string();
  const auto p =
      run_cli("plot " + d.string() +
                  " --x bond_type.granite.tensile_strength --y strength"
                  " --y-unit MPa --y-from-zero --title 'UCS against aggregate strength' -o " +
                  png,
              d, recording_gnuplot(d));
  ASSERT_EQ(p.code, 0) << p.err;
  expect_png(png);
  const std::string script = slurp(d / "script.gp");
  EXPECT_NE(script.find("set title 'UCS against aggregate strength'"), std::string::npos) << script;
  EXPECT_NE(script.find("set yrange [0:*]"), std::string::npos) << script;
  EXPECT_NE(script.find("graph 0.08, graph 0\n"), std::string::npos)
      << script;  // no margin below 0
  const auto rows = datablock_rows(script);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_NEAR(rows[0].first, 3.5, 1e-12);
  EXPECT_NEAR(rows[0].second, 22.8, 1e-9);  // 22.8e6 Pa in MPa
  EXPECT_NEAR(rows[3].second, 32.0, 1e-9);
  EXPECT_NE(p.out.find("model=linear a=20 b=0.8 r2=1 n=4 x_unit=MPa y_unit=MPa"), std::string::npos)
      << p.out;
  const auto fits = nlohmann::json::parse(slurp(d / "fits.json"));
  EXPECT_EQ(fits["fits"][0]["y_unit"], "MPa");
  EXPECT_NEAR(fits["fits"][0]["coefficients"]["a"].get<double>(), 20.0, 1e-9);
  // The x column is a quantity in MPa: --x-unit Pa multiplies the slope's denominator by 1e6.
  const auto q = run_cli("plot " + d.string() +
                             " --x bond_type.granite.tensile_strength --y strength"
                             " --x-unit Pa --y-unit MPa -o " +
                             png,
                         d);
  ASSERT_EQ(q.code, 0) << q.err;
  EXPECT_NE(q.out.find("a=20 b=8e-07 r2=1 n=4 x_unit=Pa y_unit=MPa"), std::string::npos) << q.out;
  // A unit of another dimension than the column's is refused, naming both.
  const auto e = run_cli("plot " + d.string() +
                             " --x bond_type.granite.tensile_strength --y strength"
                             " --x-unit mm",
                         d);
  EXPECT_EQ(e.code, 2);
  EXPECT_NE(e.err.find("--x-unit mm: column `bond_type.granite.tensile_strength` is a pressure"),
            std::string::npos)
      << e.err;
  // Without --y the unit would fall on every results column: it has to name its column.
  const auto n = run_cli("plot " + d.string() + " --y-unit MPa", d);
  EXPECT_EQ(n.code, 2);
  EXPECT_NE(n.err.find("--y-unit --y COLUMN for a sweep"), std::string::npos) << n.err;
  const auto z = run_cli("plot " + d.string() + " --fit power --y-from-zero", d);
  EXPECT_EQ(z.code, 2);
  EXPECT_NE(z.err.find("--y-from-zero cannot be drawn on the log axes"), std::string::npos)
      << z.err;
}

TEST(Plot, SweepResultsTakeTheirUnitsFromTheRunsRunJson) {
  SKIP_WITHOUT_GNUPLOT();
  const fs::path d = plot_dir("sweep_results_units");
  {
    auto s = summary_csv(d,
                         "run,lab.platen_velocity,seed,status,exit_code,wall_seconds,"
                         "bonds_broken,strength,error");
    for (int i = 0; i < 3; ++i)
      s << i << "," << 0.01 * (i + 1) << " m/s,1,completed,0,10," << 100 * (i + 1) << ","
        << 3e6 * (i + 1) << ",\n";
  }
  // Only the results units that run.json lists beside its results: no run folder, no check.
  const auto unchecked = run_cli("plot " + d.string() + " --y bonds_broken --y-unit MPa", d);
  EXPECT_EQ(unchecked.code, 0) << unchecked.err;
  fs::create_directories(d / "run_0001");
  std::ofstream(d / "run_0001" / "run.json")
      << R"({"status": "completed", "results": {"bonds_broken": 200, "strength": 6e6},
             "results_units": {"bonds_broken": "1", "strength": "Pa"}})";
  const auto count = run_cli("plot " + d.string() + " --y bonds_broken --y-unit MPa", d);
  EXPECT_EQ(count.code, 2);
  EXPECT_NE(count.err.find("column `bonds_broken` is a dimensionless"), std::string::npos)
      << count.err;
  const auto force = run_cli("plot " + d.string() + " --y strength --y-unit kN", d);
  EXPECT_EQ(force.code, 2);
  EXPECT_NE(force.err.find("--y-unit kN: column `strength` is a pressure (Pa), not a force"),
            std::string::npos)
      << force.err;
  const auto mpa = run_cli("plot " + d.string() + " --y strength --y-unit MPa", d);
  ASSERT_EQ(mpa.code, 0) << mpa.err;
  EXPECT_NE(mpa.out.find("b=300 r2=1 n=3 x_unit=m/s y_unit=MPa"), std::string::npos) << mpa.out;
  // Without a unit asked for, a result the quantity table knows as a stress is drawn (and
  // fitted) in the unit that reads best, MPa here.
  const auto plain = run_cli("plot " + d.string() + " --y strength", d);
  ASSERT_EQ(plain.code, 0) << plain.err;
  EXPECT_NE(plain.out.find("b=300 r2=1 n=3 x_unit=m/s y_unit=MPa\n"), std::string::npos)
      << plain.out;
  // An x column is checked the same way.
  const auto x_bad =
      run_cli("plot " + d.string() + " --x strength --x-unit mm --y bonds_broken", d);
  EXPECT_EQ(x_bad.code, 2);
  EXPECT_NE(x_bad.err.find("--x-unit mm: column `strength` is a pressure"), std::string::npos)
      << x_bad.err;
  // The summary's own wall_seconds is a time: 10 s is 1e4 ms.
  const auto wall =
      run_cli("plot " + d.string() + " --y wall_seconds --y-unit ms", d, recording_gnuplot(d));
  ASSERT_EQ(wall.code, 0) << wall.err;
  const auto wall_rows = datablock_rows(slurp(d / "script.gp"));
  ASSERT_EQ(wall_rows.size(), 3u);
  EXPECT_NEAR(wall_rows[0].second, 1e4, 1e-9);
  const auto wall_bad = run_cli("plot " + d.string() + " --y wall_seconds --y-unit m", d);
  EXPECT_EQ(wall_bad.code, 2);
  // A key that the first run lacks is found in a later one (bonds_broken_<type> may be so).
  fs::create_directories(d / "run_0002");
  std::ofstream(d / "run_0002" / "run.json")
      << R"({"status": "completed", "results": {"bonds_broken_itz": 5},
             "results_units": {"bonds_broken_itz": "1"}})";
  {
    auto s = summary_csv(d,
                         "run,lab.platen_velocity,seed,status,exit_code,wall_seconds,"
                         "bonds_broken_itz,strength,error");
    for (int i = 0; i < 3; ++i)
      s << i << "," << 0.01 * (i + 1) << " m/s,1,completed,0,10," << i << "," << 3e6 * (i + 1)
        << ",\n";
  }
  const auto later = run_cli("plot " + d.string() + " --y bonds_broken_itz --y-unit kN", d);
  EXPECT_EQ(later.code, 2);
  EXPECT_NE(later.err.find("column `bonds_broken_itz` is a dimensionless"), std::string::npos)
      << later.err;
}

TEST(Plot, MissingGnuplotOrDataIsReported) {
  const fs::path d = plot_dir("missing");
  std::ofstream(d / "history.csv") << "time,kinetic_energy\n0,0\n1,1\n";
  const auto p = run_cli("plot " + d.string(), d, "PATH=/nonexistent");
  EXPECT_EQ(p.code, 1);
  EXPECT_NE(p.err.find("gnuplot not found: install gnuplot-nox (scripts/setup does)"),
            std::string::npos)
      << p.err;
  const fs::path empty = plot_dir("empty");
  const auto e = run_cli("plot " + empty.string(), empty);
  EXPECT_EQ(e.code, 2);
  EXPECT_NE(e.err.find("neither history.csv"), std::string::npos) << e.err;
}
