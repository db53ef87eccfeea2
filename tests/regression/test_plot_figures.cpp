// Figures fit for a paper: every figure as PNG, SVG and PDF; axes labelled by quantity and
// unit, never by internal key; each preset's own figures (the Brazilian test's tensile stress,
// the uniaxial test's stress-strain curve with its E50, the oedometer's PSD curves and breakage
// indices); a sweep draws only what varies, and keeps each figure's fit across calls.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "fragdem/run/plot_gnuplot.hpp"
#include "support/cli.hpp"
#include "support/recording_gnuplot.hpp"
#include "support/slurp.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using fragdem::test_support::recording_gnuplot;
using fragdem::test_support::run_cli;
using fragdem::test_support::slurp;

namespace {

fs::path figure_dir(const std::string& name) {
  return fragdem::test_support::fresh_temp_dir("figures_" + name);
}

// A platen test's history: strain e (to 0.5 %) with stress 10 GPa x e up to 40 MPa, then a fall.
void platen_history(const fs::path& d, double length) {
  std::ofstream h(d / "history.csv");
  h.precision(17);
  h << "time,step,lab.platen_force,lab.platen_displacement,lab.strain,lab.stress,lab.broken_"
       "bonds\n";
  for (int i = 0; i <= 100; ++i) {
    const double e = 5e-5 * i;
    const double stress = e <= 4e-3 ? 1e10 * e : 4e7 - 2e10 * (e - 4e-3);
    h << 1e-4 * i << "," << i << "," << stress * 1e-3 << "," << e * length << "," << e << ","
      << stress << "," << (e > 3e-3 ? i : 0) << "\n";
  }
}

void run_json(const fs::path& d, const std::string& test, double length) {
  nlohmann::json j = {{"status", "completed"},
                      {"name", test + " test"},
                      {"scenario", {{"lab", {{"test", test}}}}},
                      {"results",
                       {{"strength", 4e7},
                        {"peak_force", 4e4},
                        {"strain_at_peak", 4e-3},
                        {"displacement_at_peak", 4e-3 * length}}}};
  std::ofstream(d / "run.json") << j.dump();
}

}  // namespace

TEST(PlotFigures, EveryFigureIsPngSvgAndPdf) {
  SKIP_WITHOUT_GNUPLOT();
  const fs::path d = figure_dir("formats");
  platen_history(d, 0.1);
  run_json(d, "uniaxial", 0.1);
  const auto r = run_cli("plot " + d.string(), d);
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* stem : {"stress_strain", "broken_bonds"}) {
    EXPECT_EQ(slurp(d / (std::string(stem) + ".png")).substr(1, 3), "PNG") << stem;
    const std::string svg = slurp(d / (std::string(stem) + ".svg"));
    EXPECT_NE(svg.find("<svg"), std::string::npos) << stem;
    EXPECT_NE(svg.find("axial strain [%]"), std::string::npos) << stem;  // text, not pixels
    EXPECT_EQ(slurp(d / (std::string(stem) + ".pdf")).substr(0, 5), "%PDF-") << stem;
  }
}

TEST(PlotFigures, TheUniaxialTestsStressStrainCurveWithItsE50) {
  SKIP_WITHOUT_GNUPLOT();
  const fs::path d = figure_dir("uniaxial");
  platen_history(d, 0.1);
  run_json(d, "uniaxial", 0.1);
  const auto r = run_cli("plot " + d.string(), d, recording_gnuplot(d));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string s = slurp(d / "script.gp");
  EXPECT_NE(s.find("set xlabel 'axial strain [%]'"), std::string::npos) << s;
  EXPECT_NE(s.find("set ylabel 'axial stress [MPa]'"), std::string::npos);
  EXPECT_NE(s.find("UCS: 40 MPa at 0.4 %"), std::string::npos);
  // The loading branch is linear at 10 GPa, so its secant to half the peak is 10 GPa.
  EXPECT_NE(s.find("secant modulus E50 = 10 GPa"), std::string::npos);
  EXPECT_EQ(s.find("lab.stress"), std::string::npos) << "an internal key on an axis";
}

TEST(PlotFigures, TheBrazilianTestsTensileStressAgainstDisplacement) {
  SKIP_WITHOUT_GNUPLOT();
  const fs::path d = figure_dir("brazilian");
  platen_history(d, 0.04);
  run_json(d, "brazilian", 0.04);
  const auto r = run_cli("plot " + d.string(), d, recording_gnuplot(d));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(d / "tensile_stress_displacement.pdf"));
  const std::string s = slurp(d / "script.gp");
  EXPECT_NE(s.find("set ylabel 'tensile stress 2F/(πDt) [MPa]'"), std::string::npos) << s;
  EXPECT_NE(s.find("set xlabel 'platen displacement [mm]'"), std::string::npos);
  EXPECT_NE(s.find("BTS: 40 MPa at 0.16 mm"), std::string::npos);
  EXPECT_NE(s.find("set ylabel 'platen force [kN]'"), std::string::npos);  // 40 kN
  // --xlabel/--ylabel replace the labels.
  const auto own =
      run_cli("plot " + d.string() + " --ylabel 'sigma_t [MPa]'", d, recording_gnuplot(d));
  ASSERT_EQ(own.code, 0) << own.err;
  EXPECT_NE(slurp(d / "script.gp").find("set ylabel 'sigma_t [MPa]'"), std::string::npos);
}

TEST(PlotFigures, TheOedometersCompressionPsdCurvesAndBreakageIndices) {
  SKIP_WITHOUT_GNUPLOT();
  const fs::path d = figure_dir("oedometer");
  {
    std::ofstream h(d / "history.csv");
    h << "time,step,oedometer.axial_stress_top,oedometer.axial_strain,oedometer.void_ratio\n";
    for (int i = 0; i <= 50; ++i)
      h << 0.01 * i << "," << i << "," << 2e5 * i << "," << 0.002 * i << "," << 0.8 - 0.002 * i
        << "\n";
  }
  std::ofstream(d / "run.json") << R"({"status": "completed", "name": "oedometer",
    "scenario": {"lab": {"test": "oedometer"}}})";
  fs::create_directories(d / "psd");
  // Ten 1.2 mm grains; then one split into eight 0.6 mm pieces (the same mass).
  {
    std::ofstream p(d / "psd" / "initial.csv");
    p << "# start of the compression, time 0 s, step 0\nmass,equivalent_diameter\n";
    for (int k = 0; k < 10; ++k) p << "1e-6," << 1.2e-3 + 1e-6 * k << "\n";
  }
  {
    std::ofstream p(d / "psd" / "psd_0.csv");
    p << "# axial strain 0.05 (listed 0.05), time 0.25 s, step 25\nmass,equivalent_diameter\n";
    for (int k = 1; k < 10; ++k) p << "1e-6," << 1.2e-3 + 1e-6 * k << "\n";
    for (int k = 0; k < 8; ++k) p << "1.25e-7," << 0.6e-3 + 1e-7 * k << "\n";
  }
  const auto r = run_cli("plot " + d.string(), d, recording_gnuplot(d));
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"stress_strain", "void_ratio_log_stress", "psd", "breakage_indices"})
    EXPECT_TRUE(fs::exists(d / (std::string(f) + ".pdf"))) << f;
  const std::string s = slurp(d / "script.gp");
  EXPECT_NE(s.find("'axial strain 5.00 %'"), std::string::npos) << s;
  EXPECT_NE(s.find("set ylabel 'void ratio e'"), std::string::npos);
  EXPECT_NE(s.find("set logscale x"), std::string::npos);
  EXPECT_NE(s.find("Hardin Br"), std::string::npos);
  // The indices are drawn at the snapshot's stress: the history row of its time, 5 MPa.
  const auto label = s.find("set ylabel 'breakage index [-]'");
  ASSERT_NE(label, std::string::npos);
  const auto block = s.rfind("$d << EOD\n", label);
  ASSERT_NE(block, std::string::npos);
  EXPECT_EQ(std::stod(s.substr(block + 10)), 5.0) << s.substr(block, 80);
}

TEST(PlotFigures, ASweepDrawsWhatVariesAndKeepsEachFiguresFit) {
  SKIP_WITHOUT_GNUPLOT();
  const fs::path d = figure_dir("sweep");
  {
    std::ofstream s(d / "summary.csv");
    s << "run,dir,generate[0].diameter,material[0].friction,seed,status,exit_code,wall_seconds,"
         "first_peak_force,kappa,"
         "tensile_strength,error\n";
    for (int i = 0; i < 4; ++i)
      s << i << ",p" << i << "," << 0.2 + 0.1 * i << " mm,0.5,1,completed,0,1," << 10 + 5 * i
        << ",0.9," << 1e6 * (3 - 0.5 * i) << ",\n";
  }
  const auto r = run_cli("plot " + d.string(), d);
  ASSERT_EQ(r.code, 0) << r.err;
  // Against the diameter, which varies; not against the friction, which does not; not kappa.
  EXPECT_TRUE(fs::exists(d / "first_peak_force_vs_generate_0_diameter.pdf"));
  EXPECT_TRUE(fs::exists(d / "tensile_strength_vs_generate_0_diameter.pdf"));
  EXPECT_FALSE(fs::exists(d / "first_peak_force_vs_material_0_friction.png"));
  EXPECT_FALSE(fs::exists(d / "kappa_vs_generate_0_diameter.png"));
  const auto first = nlohmann::json::parse(slurp(d / "fits.json"));
  EXPECT_EQ(first["fits"].size(), 2u);
  // A later call for one figure keeps the other's fit.
  const auto one = run_cli("plot " + d.string() + " --y first_peak_force --fit quadratic", d);
  ASSERT_EQ(one.code, 0) << one.err;
  const auto fits = nlohmann::json::parse(slurp(d / "fits.json"))["fits"];
  ASSERT_EQ(fits.size(), 2u);
  int quadratic = 0, linear = 0;
  for (const auto& f : fits) {
    quadratic += f["model"] == "quadratic" && f["y"] == "first_peak_force";
    linear += f["model"] == "linear" && f["y"] == "tensile_strength";
  }
  EXPECT_EQ(quadratic, 1);
  EXPECT_EQ(linear, 1);
  // The strength is drawn in MPa, the diameter in its own mm, by quantity name.
  const auto rec = run_cli("plot " + d.string() + " --y tensile_strength", d, recording_gnuplot(d));
  ASSERT_EQ(rec.code, 0) << rec.err;
  const std::string s = slurp(d / "script.gp");
  EXPECT_NE(s.find("set ylabel 'tensile strength [MPa]'"), std::string::npos) << s;
  EXPECT_NE(s.find("set xlabel 'grain diameter [mm]'"), std::string::npos) << s;
}
