// The command line as a user meets it: exit codes, error messages, and what is (not) left in
// the output directory.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/cli.hpp"
#include "support/glass_material.hpp"

namespace fs = std::filesystem;
using fragdem::test_support::run_cli;

namespace {

fs::path cli_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("fragdem_cli_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Two glass spheres, the lower one moving up at VEL; DT and VEL are replaced by two_balls().
const std::string kTwoBalls = std::string(R"([run]
name = "two"
dt = "DT"
)") + fragdem::test_support::kGlassMaterial +
                              R"([[particle]]
material = "glass"
radius = "1 cm"
position = [0, 0, 0]
velocity = "0 0 VEL m/s"
[[particle]]
material = "glass"
radius = "1 cm"
position = "0 0 2.05 cm"
[[stage]]
name = "go"
until = { time = "1 ms" }
)";

std::string two_balls(const std::string& dt, const std::string& vel) {
  std::string s = kTwoBalls;
  s.replace(s.find("DT"), 2, dt);
  s.replace(s.find("VEL"), 3, vel);
  return s;
}

}  // namespace

TEST(Cli, InvalidScenarioExitsNonZeroWithPositionAndWritesNothing) {
  const fs::path d = cli_dir("invalid");
  std::string text = two_balls("auto", "1");
  text.replace(text.find("poisson = 0.2"), 13, "poisson = 0.7\nfriciton = 0.3");
  std::ofstream(d / "bad.toml") << text;
  const auto r = run_cli("run " + (d / "bad.toml").string() + " --out " + (d / "out").string(), d);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad.toml:8:11: error: material[0].poisson"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("poisson"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean"), std::string::npos) << r.err;  // friciton
  EXPECT_FALSE(fs::exists(d / "out" / "run.json"));
  EXPECT_FALSE(fs::exists(d / "out" / "history.csv"));
  EXPECT_EQ(run_cli("check " + (d / "bad.toml").string(), d).code, 2);
}

TEST(Cli, ValidScenarioChecksAndCompletes) {
  const fs::path d = cli_dir("valid");
  std::ofstream(d / "ok.toml") << two_balls("auto", "1");
  EXPECT_EQ(run_cli("check " + (d / "ok.toml").string(), d).code, 0);
  const auto r =
      run_cli("run " + (d / "ok.toml").string() + " --out " + (d / "out").string() + " --quiet", d);
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(d / "out" / "run.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(j["stages"][0]["name"], "go");
  EXPECT_GT(j["stages"][0]["steps"].get<long long>(), 0);
}

TEST(Cli, InstabilityFailsWithCauseAndParticle) {
  // Spheres thrown at each other at 5 km/s pass through each other within a step of the
  // automatic size (a fixed step above the critical one is refused before the run, see
  // test_check_rejections.cpp): the run must stop with status failed and name the time step as
  // the likely cause.
  const fs::path d = cli_dir("unstable");
  std::ofstream(d / "boom.toml") << two_balls("auto", "5000");
  const auto r = run_cli(
      "run " + (d / "boom.toml").string() + " --out " + (d / "out").string() + " --quiet", d);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("time step"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("particle id"), std::string::npos) << r.err;
  std::ifstream in(d / "out" / "run.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["status"], "failed");
}
