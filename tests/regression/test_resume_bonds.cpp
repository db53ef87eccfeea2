// A bonded grain crushed past its first fragmentation, interrupted in the middle of breakage and
// resumed, must write the same history, break log, fragments and lab results, bit for bit, as
// the same run left alone: the checkpoint carries the bonds (forces, moments, frames), the break
// log and the fragmentation monitor of the running stage.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fragdem/run/run_driver.hpp"
#include "support/quiet_run.hpp"
#include "support/slurp.hpp"

namespace fs = std::filesystem;
using fragdem::test_support::slurp;
using namespace fragdem;

TEST(ResumeBonds, InterruptedCrushResumesBitIdentically) {
  const fs::path base = fs::temp_directory_path() / "fragdem_test_resume_bonds";
  fs::remove_all(base);
  const std::string file =
      std::string(FRAGDEM_SOURCE_DIR) + "/examples/chapter3/single_grain_crush.toml";
  const std::vector<std::string> set = {"generate[0].diameter=0.2e-3",
                                        "generate[0].porosity=0.05",
                                        "bond_type[0].strength_distribution=\"normal\"",
                                        "bond_type[0].strength_cv=0.2",
                                        "output.history_every=50",
                                        "output.snapshot_every=1000000"};
  ASSERT_EQ(test_support::run_quietly(file, set, base / "whole"), run::kExitCompleted);
  const auto whole = nlohmann::json::parse(slurp(base / "whole" / "run.json"));
  const long long steps = whole["steps"].get<long long>();
  const long long peak_bonds =
      static_cast<long long>(whole["results"]["broken_bonds_at_peak"].get<double>());
  ASSERT_GT(whole["results"]["bonds_broken"].get<double>(), 50.0);

  // Interrupt close to the end, when bonds are failing and the monitor has seen its peak.
  ASSERT_EQ(test_support::run_quietly(file, set, base / "split", steps - 300),
            run::kExitInterrupted);
  ASSERT_EQ(run::resume_run((base / "split").string(), true), run::kExitCompleted);

  EXPECT_EQ(slurp(base / "whole" / "history.csv"), slurp(base / "split" / "history.csv"));
  EXPECT_EQ(slurp(base / "whole" / "bond_breaks.csv"), slurp(base / "split" / "bond_breaks.csv"));
  EXPECT_EQ(slurp(base / "whole" / "fragments.csv"), slurp(base / "split" / "fragments.csv"));
  const auto split = nlohmann::json::parse(slurp(base / "split" / "run.json"));
  EXPECT_EQ(split["results"], whole["results"]);
  EXPECT_EQ(static_cast<long long>(split["results"]["broken_bonds_at_peak"].get<double>()),
            peak_bonds);
}
