// A run interrupted by a signal and resumed from its checkpoint writes exactly the same
// history (every double, bit for bit) as the same run left alone, with the same threads.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fragdem/run/run_driver.hpp"
#include "support/bead_box.hpp"
#include "support/quiet_run.hpp"
#include "support/slurp.hpp"

namespace fs = std::filesystem;
using fragdem::test_support::slurp;
using namespace fragdem;

namespace {

fs::path write_scenario(const fs::path& dir) {
  fs::create_directories(dir);
  const fs::path file = dir / "resume.toml";
  std::ofstream(file) << fragdem::test_support::bead_box_scenario();
  return file;
}

// A fresh `base` with the run left alone in base/whole and the same run interrupted at `step`
// in base/split; the callers wrap it in ASSERT_NO_FATAL_FAILURE.
void run_whole_and_interrupted(const fs::path& base, long long step) {
  fs::remove_all(base);
  const fs::path file = write_scenario(base);
  ASSERT_EQ(test_support::run_quietly(file.string(), {}, base / "whole"), run::kExitCompleted);
  ASSERT_EQ(test_support::run_quietly(file.string(), {}, base / "split", step),
            run::kExitInterrupted);
}

}  // namespace

TEST(Resume, InterruptedAndResumedEqualsUninterrupted) {
  const fs::path base = fs::temp_directory_path() / "fragdem_test_resume";
  // Interrupt inside the second stage, then resume.
  ASSERT_NO_FATAL_FAILURE(run_whole_and_interrupted(base, 2137));
  const auto interrupted = nlohmann::json::parse(slurp(base / "split" / "run.json"));
  EXPECT_EQ(interrupted["status"], "interrupted");
  EXPECT_TRUE(fs::exists(base / "split" / "checkpoint" / "state.bin"));
  run::request_interrupt_at_step(-1);
  ASSERT_EQ(run::resume_run((base / "split").string(), true), run::kExitCompleted);

  const std::string whole = slurp(base / "whole" / "history.csv");
  const std::string split = slurp(base / "split" / "history.csv");
  ASSERT_GT(whole.size(), 1000u);
  EXPECT_EQ(whole, split) << "resumed history differs from the uninterrupted one";
  const auto done = nlohmann::json::parse(slurp(base / "split" / "run.json"));
  EXPECT_EQ(done["status"], "completed");
  EXPECT_EQ(done["steps"], 3000);
}

// `fragdem resume DIR --threads N` goes on with another thread count, and keeps it for a later
// resume.  The 150 beads run on one thread whatever is asked (under 2 x 2000 particles), so the
// user guide's promise holds here: the history is still the uninterrupted one, bit for bit.
TEST(Resume, ResumedWithAnotherThreadCountTakesItAndKeepsTheResult) {
  const fs::path base = fs::temp_directory_path() / "fragdem_test_resume_threads";
  ASSERT_NO_FATAL_FAILURE(run_whole_and_interrupted(base, 1200));
  EXPECT_EQ(nlohmann::json::parse(slurp(base / "split" / "checkpoint" / "meta.json"))["threads"],
            1);

  // Interrupted again after the resume on 2 threads: the new checkpoint records 2.
  run::request_interrupt_at_step(2400);
  ASSERT_EQ(run::resume_run((base / "split").string(), true, 2), run::kExitInterrupted);
  EXPECT_EQ(nlohmann::json::parse(slurp(base / "split" / "checkpoint" / "meta.json"))["threads"],
            2);
  run::request_interrupt_at_step(-1);
  ASSERT_EQ(run::resume_run((base / "split").string(), true), run::kExitCompleted);

  const auto done = nlohmann::json::parse(slurp(base / "split" / "run.json"));
  EXPECT_EQ(done["status"], "completed");
  EXPECT_EQ(done["threads_requested"], 2);
  EXPECT_EQ(done["threads"], 1);  // what the engine used: one thread per 2000 particles
  EXPECT_EQ(slurp(base / "whole" / "history.csv"), slurp(base / "split" / "history.csv"));
}
