// `fragdem check` (and `fragdem run`, which checks the same) finds what cannot work before a
// single step, with the file, line and key: a wall through the particles, a fixed time step
// above the critical one, stop rules that can never be met, an equilibrium target under
// round-off, and a scenario too large for the machine's memory, refused before it allocates.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/cli.hpp"
#include "support/glass_material.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using fragdem::test_support::run_cli;

namespace {

fs::path check_dir(const std::string& name) {
  return fragdem::test_support::fresh_temp_dir("check_" + name);
}

// A 4 x 4 x 3 lattice of 1 mm glass beads (centres from z = 1 mm, 2.1 mm apart) on a floor
// at FLOOR, with a top platen; RUN goes into [run], STAGES after everything.
std::string bead_layers(const std::string& floor, const std::string& run,
                        const std::string& stages) {
  return "[run]\n" + run + "\n" + fragdem::test_support::kGlassMaterial + R"([[generate]]
kind = "lattice"
material = "glass"
radius = "1 mm"
spacing = "2.1 mm"
count = [4, 4, 3]
origin = "1 1 1 mm"
[[wall]]
name = "floor"
shape = "plane"
point = "0 0 )" +
         floor + R"( mm"
normal = [0, 0, 1]
material = "glass"
[[wall]]
name = "top"
shape = "plane"
point = "0 0 8 mm"
normal = [0, 0, -1]
material = "glass"
)" + stages;
}

const std::string kTenSteps = "[[stage]]\nname = \"go\"\nuntil = { steps = 10 }\n";

struct Checked {
  int check_code, run_code;
  std::string check_err, check_out, run_err;
};

Checked check_and_run(const fs::path& d, const std::string& text) {
  std::ofstream(d / "s.toml") << text;
  const auto c = run_cli("check " + (d / "s.toml").string(), d);
  const auto r =
      run_cli("run " + (d / "s.toml").string() + " --out " + (d / "out").string() + " --quiet", d);
  return {c.code, r.code, c.err, c.out, r.err};
}

}  // namespace

TEST(CheckRejections, APlaneWallThroughTheFirstLayerOfParticles) {
  const fs::path d = check_dir("wall");
  const auto r =
      check_and_run(d, bead_layers("1.5", "", kTenSteps));  // the first layer spans 0-2 mm
  EXPECT_EQ(r.check_code, 2) << r.check_out;
  EXPECT_NE(
      r.check_err.find("s.toml:15:1: error: wall.floor: the plane wall cuts through 16 particles"),
      std::string::npos)
      << r.check_err;
  EXPECT_EQ(r.run_code, 2) << r.run_err;
  EXPECT_NE(r.run_err.find("cuts through"), std::string::npos) << r.run_err;
  // Touching (within run.overlap_tolerance) is fine.
  const fs::path ok = check_dir("wall_ok");
  EXPECT_EQ(check_and_run(ok, bead_layers("0.005", "", kTenSteps)).check_code, 0);
}

TEST(CheckRejections, AFixedTimeStepAboveTheCriticalOneIsAnErrorAboveHalfOfItAWarning) {
  const fs::path d = check_dir("dt");
  const auto auto_dt = check_and_run(d, bead_layers("0", "", kTenSteps));
  ASSERT_EQ(auto_dt.check_code, 0) << auto_dt.check_err;
  const auto at = auto_dt.check_out.find("critical time step ");
  ASSERT_NE(at, std::string::npos) << auto_dt.check_out;
  const double critical = std::stod(auto_dt.check_out.substr(at + 19));
  ASSERT_GT(critical, 0);

  const fs::path big = check_dir("dt_big");
  const auto r =
      check_and_run(big, bead_layers("0", "dt = " + std::to_string(1e4 * critical), kTenSteps));
  EXPECT_EQ(r.check_code, 2);
  EXPECT_NE(r.check_err.find("s.toml:2:6: error: run.dt:"), std::string::npos) << r.check_err;
  EXPECT_NE(r.check_err.find("critical time step"), std::string::npos) << r.check_err;
  EXPECT_EQ(r.run_code, 2) << r.run_err;

  const fs::path near = check_dir("dt_near");
  const auto w =
      check_and_run(near, bead_layers("0", "dt = " + std::to_string(0.7 * critical), kTenSteps));
  EXPECT_EQ(w.check_code, 0) << w.check_err;
  EXPECT_NE(w.check_err.find("s.toml:2:6: warning: run.dt:"), std::string::npos) << w.check_err;
  EXPECT_EQ(w.run_code, 0) << w.run_err;
}

TEST(CheckRejections, StopRulesThatCanNeverBeMet) {
  const fs::path still = check_dir("still");
  const auto r = check_and_run(still, bead_layers("0", "", R"([[stage]]
name = "press"
until = { wall_displacement = { wall = "top", value = "1 mm" } }
)"));
  EXPECT_EQ(r.check_code, 2);
  EXPECT_NE(
      r.check_err.find("s.toml:27:1: error: stage.press.until.wall_displacement: can never be met"),
      std::string::npos)
      << r.check_err;

  const fs::path away = check_dir("away");
  const auto a = check_and_run(away, bead_layers("0", "", R"([[stage]]
name = "press"
set = { "wall.top.velocity" = "0 0 1 mm/s" }
until = { axial_strain = { value = 0.01, wall = "top", base_wall = "floor" } }
)"));
  EXPECT_EQ(a.check_code, 2);
  EXPECT_NE(a.check_err.find("moves away from \"floor\""), std::string::npos) << a.check_err;
  // The same rule with the platen moving down is fine.
  const fs::path down = check_dir("down");
  EXPECT_EQ(check_and_run(down, bead_layers("0", "", R"([[stage]]
name = "press"
set = { "wall.top.velocity" = "0 0 -1 mm/s" }
until = { axial_strain = { value = 0.01, wall = "top", base_wall = "floor" } }
)"))
                .check_code,
            0);

  const fs::path tiny = check_dir("tiny");
  const auto t = check_and_run(
      tiny, bead_layers("0", "", "[[stage]]\nname = \"rest\"\nuntil = { equilibrium = 1e-30 }\n"));
  EXPECT_EQ(t.check_code, 2);
  EXPECT_NE(t.check_err.find("stage[0].until.equilibrium"), std::string::npos) << t.check_err;
  EXPECT_NE(t.check_err.find("1e-12"), std::string::npos) << t.check_err;
}

TEST(CheckRejections, AScenarioLargerThanTheMachinesMemoryIsRefusedBeforeAllocating) {
  const fs::path d = check_dir("memory");
  std::string text = bead_layers("0", "", kTenSteps);
  text.replace(text.find("count = [4, 4, 3]"), 17, "count = [1000, 1000, 1000]");  // 1.5 TB
  const auto r = check_and_run(d, text);
  EXPECT_EQ(r.check_code, 2) << r.check_out;
  EXPECT_NE(r.check_err.find("GiB"), std::string::npos) << r.check_err;
  EXPECT_NE(r.check_err.find("nothing was allocated"), std::string::npos) << r.check_err;
  EXPECT_EQ(r.run_code, 2) << r.run_err;
  EXPECT_EQ(r.run_err.find("terminate"), std::string::npos) << r.run_err;
}
