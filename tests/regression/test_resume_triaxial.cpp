// A triaxial run interrupted while it shears and resumed must write the same history, bit for
// bit, as the run left alone: the test's state lives in its walls (the membrane's radius, its
// rate and the reference radius, the servos' areas, gains' contact stiffness and the
// integral-corrected target), which the checkpoint keeps.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "fragdem/run/run_driver.hpp"
#include "support/quiet_run.hpp"
#include "support/slurp.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace fragdem;

TEST(ResumeTriaxial, InterruptedShearingResumesBitIdentically) {
  const fs::path base = test_support::fresh_temp_dir("fragdem_test_resume_triaxial");
  const std::string file = std::string(FRAGDEM_SOURCE_DIR) + "/examples/triaxial/dense.toml";
  for (const char* drainage : {"drained", "constant_volume"}) {
    const std::vector<std::string> set = {"lab.axial_strain=0.01", "lab.strain_rate=\"4 1/s\"",
                                          std::string("lab.drainage=\"") + drainage + "\"",
                                          "output.history_every=100"};
    const fs::path whole = base / drainage / "whole", split = base / drainage / "split";
    ASSERT_EQ(test_support::run_quietly(file, set, whole), run::kExitCompleted);
    const auto run = nlohmann::json::parse(test_support::slurp(whole / "run.json"));
    // Interrupted in the shearing: the second stage, after the consolidation's steps.
    const long long consolidation = run["stages"][0]["steps"].get<long long>();
    const long long shearing = run["stages"][1]["steps"].get<long long>();
    ASSERT_GT(shearing, 100);
    ASSERT_EQ(test_support::run_quietly(file, set, split, consolidation + shearing / 2),
              run::kExitInterrupted);
    ASSERT_EQ(run::resume_run(split.string(), true), run::kExitCompleted);
    EXPECT_EQ(test_support::slurp(whole / "history.csv"),
              test_support::slurp(split / "history.csv"))
        << drainage;
    const auto resumed = nlohmann::json::parse(test_support::slurp(split / "run.json"));
    EXPECT_EQ(run["results"], resumed["results"]) << drainage;
  }
}
