// A run with rolling resistance interrupted and resumed must write the same history, bit for
// bit, as the same run left alone: the checkpoint carries the contact history of the model's
// size (tangential and rolling springs, 6 doubles per contact) and the ledger's rolling term.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "fragdem/run/run_driver.hpp"
#include "support/bead_box.hpp"
#include "support/quiet_run.hpp"
#include "support/slurp.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace fragdem;

TEST(ResumeRolling, InterruptedRunWithRollingResistanceResumesBitIdentically) {
  const fs::path base = test_support::fresh_temp_dir("fragdem_test_resume_rolling");
  const fs::path file = base / "box.toml";
  std::ofstream(file) << test_support::bead_box_scenario(1500);
  const std::vector<std::string> set = {"material[0].rolling_friction=0.2",
                                        "material[0].rolling_damping=0.3",
                                        "output.history_every=50"};
  ASSERT_EQ(test_support::run_quietly(file.string(), set, base / "whole"), run::kExitCompleted);
  const auto whole = nlohmann::json::parse(test_support::slurp(base / "whole" / "run.json"));
  // The rolling model acted: its limit dissipated energy.
  ASSERT_GT(whole["final"]["rolling_dissipated"].get<double>(), 0.0);
  ASSERT_EQ(test_support::run_quietly(file.string(), set, base / "split",
                                      whole["steps"].get<long long>() / 2),
            run::kExitInterrupted);
  ASSERT_EQ(run::resume_run((base / "split").string(), true), run::kExitCompleted);
  EXPECT_EQ(test_support::slurp(base / "whole" / "history.csv"),
            test_support::slurp(base / "split" / "history.csv"));
}
