// generate[].genesis_threads: the compaction's thread count is part of its genesis_cache key,
// because its force sums run in another order on another count and give another box.  With
// genesis_threads fixed, a run on two threads reads the box that a run on one thread stored
// (the workflow of docs/validation/chapter6.md: compact once, load on all cores); without it, it
// compacts its own.  Checked on a 7 x 14 mm mortar cylinder of R_min = 0.5 mm balls: the
// cached build reports genesis_cached = 1 and has the same balls as the storing build.
// (A relaxation on another thread count may move them by rounding.)
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "fragdem/io/scenario_reader.hpp"
#include "fragdem/lab/world_builder.hpp"
#include "support/mortar_specimen.hpp"

namespace fs = std::filesystem;
using namespace fragdem;

namespace genesis_threads_test {

std::string scenario(const fs::path& cache, const std::string& genesis_threads) {
  return test_support::mortar_specimen_text(
      "diameter = \"7 mm\"\nlength = \"14 mm\"\nmin_radius = \"0.5 mm\"\n",
      "genesis_cache = \"" + cache.string() + "\"\n" + genesis_threads + "\n", "[run]\nseed = 5\n");
}

double report(const lab::BuiltWorld& b, const std::string& key) {
  for (const auto& [k, v] : b.specimens.at(0).values)
    if (k == key) return v;
  ADD_FAILURE() << "no " << key << " in the specimen report";
  return -1;
}

lab::BuiltWorld build(const fs::path& dir, const std::string& genesis_threads, int threads) {
  const auto s =
      io::read_scenario_string(scenario(dir / "cache", genesis_threads), (dir / "s.toml").string());
  return lab::build_world(s, threads);
}

}  // namespace genesis_threads_test

using namespace genesis_threads_test;

TEST(GenesisThreads, AFixedCountLetsAnotherThreadCountReadTheCachedBox) {
  const fs::path dir = fs::temp_directory_path() / "fragdem_genesis_threads_fixed";
  fs::remove_all(dir);
  const auto first = build(dir, "genesis_threads = 1", 1);
  EXPECT_EQ(report(first, "genesis_cached"), 0.0);
  const auto second = build(dir, "genesis_threads = 1", 2);
  EXPECT_EQ(report(second, "genesis_cached"), 1.0);
  EXPECT_EQ(second.options.threads, 2);  // the run itself still gets its two threads
  ASSERT_EQ(first.world.particles.size(), second.world.particles.size());
  ASSERT_GT(first.world.particles.size(), 100u);
  // Same balls; the relaxation after the bonding runs on the run's threads, so the centres may
  // differ by rounding, far below the ball size by which another packing's differ.
  for (std::size_t i = 0; i < first.world.particles.size(); ++i) {
    ASSERT_EQ(first.world.particles.radius[i], second.world.particles.radius[i]) << i;
    ASSERT_LT((first.world.particles.x[i] - second.world.particles.x[i]).norm(), 1e-3 * 0.5e-3)
        << i;
  }
}

TEST(GenesisThreads, WithoutItAnotherThreadCountCompactsItsOwnBox) {
  const fs::path dir = fs::temp_directory_path() / "fragdem_genesis_threads_run";
  fs::remove_all(dir);
  EXPECT_EQ(report(build(dir, "", 1), "genesis_cached"), 0.0);
  EXPECT_EQ(report(build(dir, "", 2), "genesis_cached"), 0.0);
  EXPECT_EQ(report(build(dir, "", 2), "genesis_cached"), 1.0);  // its own entry is then found
}
