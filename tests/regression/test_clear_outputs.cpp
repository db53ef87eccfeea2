// A new run in a directory that holds an earlier run's outputs removes them first, so that
// nothing stale looks like this run's: a crack map or shape table left from a concrete or
// oedometer test would otherwise sit beside a run that never wrote one.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/cli.hpp"
#include "support/glass_material.hpp"

namespace fs = std::filesystem;
using fragdem::test_support::run_cli;

TEST(ClearOutputs, ANewRunRemovesAnEarlierRunsCrackMapsAndShapes) {
  const fs::path d = fs::temp_directory_path() / "fragdem_clear_outputs";
  fs::remove_all(d);
  fs::create_directories(d / "out" / "cracks");
  std::ofstream(d / "out" / "cracks" / "cracks_end.vtk") << "stale\n";
  std::ofstream(d / "out" / "shape.csv") << "stale\n";
  std::ofstream(d / "out" / "bond_breaks.csv") << "stale\n";
  std::ofstream(d / "one.toml") << fragdem::test_support::kGlassMaterial << R"([[particle]]
material = "glass"
radius = "1 cm"
position = [0, 0, 0]
[[stage]]
name = "go"
until = { steps = 10 }
)";
  const auto r = run_cli("run " + (d / "one.toml").string() + " --out " + (d / "out").string() +
                             " --quiet --threads 1",
                         d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(d / "out" / "run.json"));
  EXPECT_FALSE(fs::exists(d / "out" / "cracks"));
  EXPECT_FALSE(fs::exists(d / "out" / "shape.csv"));
  EXPECT_FALSE(fs::exists(d / "out" / "bond_breaks.csv"));  // no bonds in this run
}
