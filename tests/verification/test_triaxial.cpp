// The triaxial test ([lab] test = "triaxial") on the example sands, shortened: the membrane
// holds the confining stress, a dense sand peaks and dilates while a loose one contracts
// (the behaviour every drained triaxial test of sand shows; e.g. Wood 1990, ch. 7), and a
// constant-volume test keeps the specimen's volume.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fragdem/io/csv_table.hpp"
#include "support/quiet_run.hpp"
#include "support/slurp.hpp"
#include "support/temp_dir.hpp"

namespace fragdem::triaxial_test {
namespace {

constexpr double kSigma3 = 100e3;  // the examples' confining stress [Pa]

std::string example(const std::string& name) {
  return std::string(FRAGDEM_SOURCE_DIR) + "/examples/triaxial/" + name;
}

struct Run {
  nlohmann::json results;
  io::CsvTable history;
  // A history column as numbers.
  [[nodiscard]] std::vector<double> column(const std::string& name) const {
    const int c = history.column(name);
    std::vector<double> v;
    if (c < 0) return v;
    for (const auto& row : history.rows) v.push_back(std::stod(row[static_cast<std::size_t>(c)]));
    return v;
  }
};

// Shears the example to `strain` (at 4 /s, still quasi-static: inertial number 7e-4).
// `tag` names the run's folder (the tests may run at the same time).
Run run_example(const std::string& tag, const std::string& file, double strain,
                std::vector<std::string> more = {}) {
  const auto out = test_support::fresh_temp_dir("triaxial_" + tag);
  std::vector<std::string> set{"lab.axial_strain=" + std::to_string(strain),
                               "lab.strain_rate=\"4 1/s\""};
  set.insert(set.end(), more.begin(), more.end());
  EXPECT_EQ(test_support::run_quietly(example(file), set, out / "run"), 0);
  Run r;
  r.results = nlohmann::json::parse(test_support::slurp(out / "run" / "run.json"))["results"];
  r.history = io::read_csv((out / "run" / "history.csv").string());
  return r;
}

// The shearing's rows: from the last one of the consolidation (axial strain 0) on.
std::size_t shear_start(const std::vector<double>& eps_a) {
  const auto first = std::find_if(eps_a.begin(), eps_a.end(), [](double e) { return e > 0; });
  return static_cast<std::size_t>(std::max<std::ptrdiff_t>(first - eps_a.begin() - 1, 0));
}

TEST(Triaxial, ConsolidationHoldsTheConfiningStress) {
  // A row every 10 steps: the last rows of the consolidation are its end state.
  const auto r = run_example("consolidation", "dense.toml", 0.002, {"output.history_every=10"});
  const auto eps_a = r.column("lab.axial_strain");
  const auto sa = r.column("lab.axial_stress"), sr = r.column("lab.radial_stress");
  ASSERT_FALSE(eps_a.empty());
  const std::size_t end = shear_start(eps_a);
  ASSERT_GT(end, 50u);
  // Over the last 500 steps of the consolidation both stresses are sigma_3 within 1 % (the
  // stage ends once both are within lab.consolidation_tolerance = 0.5 % at equilibrium).
  for (std::size_t k = end - 50; k <= end; ++k) {
    EXPECT_NEAR(sa[k], kSigma3, 0.01 * kSigma3) << "row " << k;
    EXPECT_NEAR(sr[k], kSigma3, 0.01 * kSigma3) << "row " << k;
  }
}

TEST(Triaxial, DenseSandPeaksAndDilatesLooseSandContracts) {
  const auto dense = run_example("dense", "dense.toml", 0.1);
  const auto loose = run_example("loose", "loose.toml", 0.1);
  const auto& d = dense.results;
  const auto& l = loose.results;
  // Consolidated without friction the dense specimen packs tighter than the loose one.
  EXPECT_LT(d["consolidated_void_ratio"].get<double>(), l["consolidated_void_ratio"].get<double>());
  // Dense: a peak early (a few % strain), softening after it, and dilation.
  EXPECT_LT(d["axial_strain_at_peak"].get<double>(), 0.05);
  EXPECT_GT(d["peak_deviator_stress"].get<double>(),
            1.1 * d["critical_deviator_stress"].get<double>());
  EXPECT_LT(d["final_volumetric_strain"].get<double>(), -0.01);
  EXPECT_GT(d["max_dilatancy_ratio"].get<double>(), 0.2);
  // Loose: it contracts, and never reaches the dense sand's mobilised friction.
  EXPECT_GT(l["final_volumetric_strain"].get<double>(), 0.01);
  EXPECT_LT(l["peak_stress_ratio"].get<double>(), d["peak_stress_ratio"].get<double>());
  // Drained: the membrane holds sigma_3 while the specimen shears (mean within 1 %).
  for (const auto* run : {&dense, &loose}) {
    const auto eps_a = run->column("lab.axial_strain"), sr = run->column("lab.radial_stress");
    double mean = 0, n = 0;
    for (std::size_t k = shear_start(eps_a); k < sr.size(); ++k, ++n) mean += sr[k];
    EXPECT_NEAR(mean / n, kSigma3, 0.01 * kSigma3);
  }
}

TEST(Triaxial, ConstantVolumeKeepsTheVolume) {
  const auto r =
      run_example("constant_volume", "dense.toml", 0.05, {"lab.drainage=\"constant_volume\""});
  const auto eps_v = r.column("lab.volumetric_strain");
  ASSERT_FALSE(eps_v.empty());
  for (double e : eps_v) EXPECT_LT(std::abs(e), 1e-3);
  // A dense sand that cannot dilate takes load instead: p' rises above sigma_3, as the
  // negative pore pressure of an undrained test would make it.
  EXPECT_LT(r.results["final_excess_pore_stress"].get<double>(), 0.0);
  EXPECT_GT(r.column("lab.mean_stress").back(), 1.5 * kSigma3);
}

}  // namespace
}  // namespace fragdem::triaxial_test
