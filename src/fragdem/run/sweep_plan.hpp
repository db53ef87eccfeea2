// The [sweep] table of a scenario file, read into the list of runs `fragdem sweep` makes.
//
//   [sweep]
//   parameters = { "material[0].friction" = [0.2, 0.4],
//                  "generate[0].radius" = { from = "0.1 mm", to = "0.4 mm", count = 4, scale =
//                  "linear" } }
//   combine = "grid"         # "grid": every combination (first key varies slowest) | "zip": i-th
//   values together replicas = 1             # runs per combination, seeds run.seed, run.seed + 1,
//   ... jobs = 0                 # runs at once; 0 = all cores / threads_per_run threads_per_run =
//   1
//
// A parameter key is a `--set` path (io/scenario_overrides.hpp).  A value is a number, a
// string ("0.2 mm"), a boolean or an array of numbers (a vector).  A range of strings
// yields strings in the unit of `from` ("0.1 mm", "0.2 mm", ...), a range of integers yields
// integers (rounded), any other range of numbers yields numbers.  Problems are reported as
// ScenarioError issues at the position in the file, key path `sweep....`.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "fragdem/core/error.hpp"

namespace fragdem::run {

struct SweepValue {
  std::string toml;  // as written after `--set KEY=`: 0.2, "0.2 mm", true, [0, 0, -1]
  std::string text;  // as written into summary.csv: 0.2, 0.2 mm, true, [0, 0, -1]
};

struct SweepParameter {
  std::string key;  // a --set path: "material[0].friction"
  std::vector<SweepValue> values;
  SourcePosition where;  // the key in the [sweep] table
};

enum class SweepCombine { kGrid, kZip };

struct SweepSpec {
  std::string file;
  std::vector<SweepParameter> parameters;  // in file order
  SweepCombine combine = SweepCombine::kGrid;
  int replicas = 1;
  int jobs = 0;  // 0 = all cores / threads_per_run
  int threads_per_run = 1;
  std::uint64_t base_seed = 1;  // run.seed of the file (default 1)
  // FNV-1a digest of the scenario without its [sweep] table: a completed run is reused only
  // if the rest of the scenario is unchanged.
  std::string scenario_digest;
};

struct SweepRun {
  int index = 0;  // run_0000, run_0001, ...
  int combination = 0;
  int replica = 0;
  std::vector<std::string> values;  // summary.csv text, one per parameter
  std::uint64_t seed = 1;
  std::vector<std::string> overrides;   // KEY=VALUE, ..., run.seed=S (last)
  std::vector<int> override_parameter;  // parameter index of each override; -1 for the seed
  // The point's folder: its values and seed, and a digest of the scenario it makes
  // (point_dir_name), so that a changed range or list finds the points it shares.
  std::string dir;
};

// "friction=0.2_seed=1_3fa9c1d2": the last segment of each swept key with its value, the seed,
// and the first 8 digits of `identity` (io::scenario_identity), as a folder name.
std::string point_dir_name(const std::vector<std::string>& keys, const SweepRun& run,
                           const std::string& identity);

// Reads the file's [sweep] table.  Throws ScenarioError (TOML syntax errors included).
SweepSpec read_sweep_spec(const std::string& path);

// Every run in run order: combination by combination, replicas of one combination together.
std::vector<SweepRun> plan_sweep_runs(const SweepSpec& spec);

}  // namespace fragdem::run
