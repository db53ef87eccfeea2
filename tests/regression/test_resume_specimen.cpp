// A bonded-particle specimen test (the reduced mortar UCT of examples/chapter6), interrupted
// after its peak while bonds soften and break, and resumed, must write the same history, break
// log, crack maps and lab results, bit for bit, as the same run left alone.  The resume takes
// the specimen from the checkpoint and does not redo its genesis: the genesis report in
// run.json, its own wall time included, is the one the interrupted run wrote (a second genesis
// would have measured a time of its own).  The interrupted run itself has written its break log,
// results and crack maps so far.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "fragdem/run/run_driver.hpp"
#include "support/quiet_run.hpp"
#include "support/slurp.hpp"

namespace fs = std::filesystem;
using fragdem::test_support::slurp;
using namespace fragdem;

TEST(ResumeSpecimen, InterruptedUniaxialTestResumesWithoutARedoneGenesis) {
  const fs::path base = fs::temp_directory_path() / "fragdem_test_resume_specimen";
  fs::remove_all(base);
  const std::string file =
      std::string(FRAGDEM_SOURCE_DIR) + "/examples/chapter6/uniaxial_mortar.toml";
  const std::vector<std::string> set = {
      "generate[0].diameter=8e-3", "generate[0].length=16e-3", "generate[0].min_radius=0.5e-3",
      "generate[0].genesis_cache=\"\"", "output.history_every=20"};
  ASSERT_EQ(test_support::run_quietly(file, set, base / "whole"), run::kExitCompleted);
  const auto whole = nlohmann::json::parse(slurp(base / "whole" / "run.json"));
  ASSERT_EQ(whole["results"]["failed"].get<double>(), 1.0);
  const double broken = whole["results"]["bonds_broken"].get<double>();
  ASSERT_GT(broken, 20.0);

  // Interrupt past the peak, in the last 5 % of the steps, while bonds still break (the
  // crack maps at 50, 90 and 100 % are final; the `end` map changes after the interrupt).
  const long long steps = whole["steps"].get<long long>();
  ASSERT_EQ(test_support::run_quietly(file, set, base / "split", steps - steps / 20),
            run::kExitInterrupted);
  const auto interrupted = nlohmann::json::parse(slurp(base / "split" / "run.json"));
  ASSERT_LT(interrupted["final"]["bonds_broken"].get<double>(), broken);
  // The stopped run shows what it has so far: its peak (past, so the whole run's), the crack
  // maps up to the peak as the whole run wrote them, and a break log and `end` map of every
  // bond broken by the stop.
  {
    const double so_far = interrupted["final"]["bonds_broken"].get<double>();
    EXPECT_EQ(interrupted["results"]["strength"], whole["results"]["strength"]);
    EXPECT_EQ(interrupted["results"]["cracks_end_count"].get<double>(), so_far);
    const std::string log = slurp(base / "split" / "bond_breaks.csv");
    EXPECT_EQ(static_cast<double>(std::count(log.begin(), log.end(), '\n')) - 1.0, so_far);
    for (const char* map : {"cracks_50.vtk", "cracks_90.vtk", "cracks_100.vtk"})
      EXPECT_EQ(slurp(base / "whole" / "cracks" / map), slurp(base / "split" / "cracks" / map))
          << map;
  }
  ASSERT_EQ(run::resume_run((base / "split").string(), true), run::kExitCompleted);

  const auto split = nlohmann::json::parse(slurp(base / "split" / "run.json"));
  EXPECT_EQ(split["specimens"], interrupted["specimens"]);
  EXPECT_EQ(split["specimens"][0]["particles"], whole["specimens"][0]["particles"]);
  EXPECT_EQ(split["specimens"][0]["density"], whole["specimens"][0]["density"]);
  EXPECT_EQ(split["results"], whole["results"]);
  EXPECT_EQ(split["steps"], whole["steps"]);
  EXPECT_EQ(slurp(base / "whole" / "history.csv"), slurp(base / "split" / "history.csv"));
  EXPECT_EQ(slurp(base / "whole" / "bond_breaks.csv"), slurp(base / "split" / "bond_breaks.csv"));
  for (const char* map : {"cracks_50.vtk", "cracks_90.vtk", "cracks_100.vtk", "cracks_end.vtk"})
    EXPECT_EQ(slurp(base / "whole" / "cracks" / map), slurp(base / "split" / "cracks" / map))
        << map;
}
