// A run with replacement breakage, interrupted after grains have been replaced and resumed, must
// write the same history, grain-breakage log, bond-breakage log and fragments, bit for bit, as
// the same run left alone: the checkpoint carries the new particles (ids beyond the scenario's),
// the fragment bonds, the replacement log and the next free cluster id.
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

TEST(ResumeBreakage, InterruptedRunWithReplacementsResumesBitIdentically) {
  const fs::path base = fs::temp_directory_path() / "fragdem_test_resume_breakage";
  fs::remove_all(base);
  const std::string file = std::string(FRAGDEM_SOURCE_DIR) + "/examples/chapter4/grain_column.toml";
  const std::vector<std::string> set = {"stage[0].until.axial_strain.value=0.025",
                                        "output.history_every=50", "output.snapshot_every=1000000"};
  ASSERT_EQ(test_support::run_quietly(file, set, base / "whole"), run::kExitCompleted);
  const auto whole = nlohmann::json::parse(slurp(base / "whole" / "run.json"));
  const long long steps = whole["steps"].get<long long>();
  ASSERT_GE(whole["breakage"]["grains_broken"].get<double>(), 2.0)
      << "the test must exercise replacement";

  // Interrupt after the grains were replaced (the first at step ~1800, the run ends at ~18,000).
  ASSERT_EQ(test_support::run_quietly(file, set, base / "split", steps - 2000),
            run::kExitInterrupted);
  ASSERT_EQ(run::resume_run((base / "split").string(), true), run::kExitCompleted);

  EXPECT_EQ(slurp(base / "whole" / "history.csv"), slurp(base / "split" / "history.csv"));
  EXPECT_EQ(slurp(base / "whole" / "grain_breaks.csv"), slurp(base / "split" / "grain_breaks.csv"));
  EXPECT_EQ(slurp(base / "whole" / "bond_breaks.csv"), slurp(base / "split" / "bond_breaks.csv"));
  EXPECT_EQ(slurp(base / "whole" / "fragments.csv"), slurp(base / "split" / "fragments.csv"));
  const auto split = nlohmann::json::parse(slurp(base / "split" / "run.json"));
  EXPECT_EQ(split["breakage"], whole["breakage"]);
  EXPECT_EQ(split["final"]["particles"], whole["final"]["particles"]);
}
