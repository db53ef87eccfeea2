// Ctrl-C during a bonded specimen's genesis (its compaction takes up to ~25 minutes at full
// size) stops the run within a few steps, with exit code 130, a run.json that says so, and no
// compaction stored in the genesis cache.  A compaction that did not poll the stop request
// would run to its end, store itself in the cache, and stop only at the first loading step,
// with a history and a checkpoint in the output directory: all are checked absent.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "fragdem/core/stop_request.hpp"
#include "fragdem/run/run_driver.hpp"
#include "support/slurp.hpp"

namespace fs = std::filesystem;
using namespace fragdem;

TEST(StopDuringGenesis, InterruptedCompactionExitsWithNothingWritten) {
  const fs::path base = fs::temp_directory_path() / "fragdem_test_stop_during_genesis";
  fs::remove_all(base);
  fs::create_directories(base / "cache");
  const std::string file =
      std::string(FRAGDEM_SOURCE_DIR) + "/examples/chapter6/uniaxial_mortar.toml";
  // The reduced 30 x 60 mm cylinder: a box of ~7,000 balls, tens of seconds of compaction.
  const std::vector<std::string> set = {"generate[0].genesis_cache=\"" + (base / "cache").string() +
                                        "\""};
  run::request_interrupt_at_step(-1);
  // As the signal handler would, a moment into the genesis.
  std::thread signal([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    g_stop_requested = 1;
  });
  const int code = run::run_scenario({.scenario_file = file,
                                      .overrides = set,
                                      .out_dir = (base / "out").string(),
                                      .threads = 1,
                                      .quiet = true});
  signal.join();
  g_stop_requested = 0;
  EXPECT_EQ(code, run::kExitInterrupted);
  // The folder says what happened from the first moment: interrupted before the first step,
  // with nothing to resume (no history, no checkpoint).
  const auto j = nlohmann::json::parse(fragdem::test_support::slurp(base / "out" / "run.json"));
  EXPECT_EQ(j["status"], "interrupted");
  EXPECT_NE(j["message"].get<std::string>().find("before the run's first step"), std::string::npos)
      << j["message"];
  EXPECT_FALSE(fs::exists(base / "out" / "history.csv"));
  EXPECT_FALSE(fs::exists(base / "out" / "checkpoint"));
  // The cache holds the box's lock file (lab/compaction_cache.hpp) but no stored compaction.
  for (const auto& entry : fs::directory_iterator(base / "cache"))
    EXPECT_NE(entry.path().extension(), ".txt")
        << entry.path() << ": the compaction ran to its end";
  fs::remove_all(base);
}
