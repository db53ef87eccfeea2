// `fragdem sweep`: the [sweep] table read into runs (in process), and whole sweeps of a tiny
// scenario through the command line: rows, seeds, invalid combinations, reuse of completed runs.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "fragdem/core/error.hpp"
#include "fragdem/run/sweep_csv.hpp"
#include "fragdem/run/sweep_plan.hpp"
#include "support/cli.hpp"
#include "support/slurp.hpp"

namespace fs = std::filesystem;
using fragdem::test_support::run_cli;
using fragdem::test_support::slurp;
using namespace fragdem;

namespace {

fs::path sweep_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("fragdem_sweep_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// examples/settle_compress.toml cut down to 12 beads on a floor and 50 steps.
const char* kTiny = R"([run]
name = "tiny"
seed = 1
gravity = "0 0 -9.81 m/s^2"

[[material]]
name = "glass"
density = "2500 kg/m^3"
law = "hertz-mindlin"
young = "10 MPa"
poisson = 0.25
friction = 0.4
restitution = 0.3

[[generate]]
kind = "lattice"
material = "glass"
radius = "1 mm"
spacing = "2.2 mm"
count = [2, 2, 3]
origin = "0 0 2 mm"
jitter = 0.05

[[wall]]
name = "bottom"
shape = "plane"
point = [0, 0, 0]
normal = [0, 0, 1]
material = "glass"

[[stage]]
name = "settle"
until = { steps = 50 }

[output]
history_every = 10
)";

fs::path write_scenario(const fs::path& dir, const std::string& sweep_table) {
  const fs::path f = dir / "tiny.toml";
  std::ofstream(f) << kTiny << "\n" << sweep_table;
  return f;
}

run::CsvTable summary(const fs::path& dir) { return run::read_csv((dir / "summary.csv").string()); }

std::string cell(const run::CsvTable& t, std::size_t row, const std::string& column) {
  const int c = t.column(column);
  EXPECT_GE(c, 0) << column;
  return c < 0 ? "" : t.rows.at(row).at(static_cast<std::size_t>(c));
}

}  // namespace

TEST(SweepPlan, RangesGridOrderSeedsAndZip) {
  const fs::path d = sweep_dir("plan");
  const fs::path f = write_scenario(d, R"([sweep]
parameters = { "generate[0].radius" = { from = "0.1 mm", to = "0.4 mm", count = 4 }, "material[0].friction" = [0.2, 0.5], "output.history_every" = { from = 1, to = 1000, count = 4, scale = "log" } }
replicas = 2
)");
  const auto spec = run::read_sweep_spec(f.string());
  ASSERT_EQ(spec.parameters.size(), 3u);
  EXPECT_EQ(spec.parameters[0].key, "generate[0].radius");  // file order, not toml++'s sorted order
  std::vector<std::string> radii;
  for (const auto& v : spec.parameters[0].values) radii.push_back(v.text);
  EXPECT_EQ(radii, (std::vector<std::string>{"0.1 mm", "0.2 mm", "0.3 mm", "0.4 mm"}));
  EXPECT_EQ(spec.parameters[0].values[1].toml, "\"0.2 mm\"");
  std::vector<std::string> every;
  for (const auto& v : spec.parameters[2].values) every.push_back(v.toml);
  EXPECT_EQ(every, (std::vector<std::string>{"1", "10", "100", "1000"}));

  const auto runs = run::plan_sweep_runs(spec);
  ASSERT_EQ(runs.size(), 4u * 2 * 4 * 2);
  // The first key varies slowest, replicas of one combination are neighbours.
  EXPECT_EQ(runs[0].values, (std::vector<std::string>{"0.1 mm", "0.2", "1"}));
  EXPECT_EQ(runs[1].values, runs[0].values);
  EXPECT_EQ(runs[0].seed, 1u);
  EXPECT_EQ(runs[1].seed, 2u);
  EXPECT_EQ(runs[2].values, (std::vector<std::string>{"0.1 mm", "0.2", "10"}));
  EXPECT_EQ(runs.back().values, (std::vector<std::string>{"0.4 mm", "0.5", "1000"}));
  EXPECT_EQ(runs[1].overrides,
            (std::vector<std::string>{"generate[0].radius=\"0.1 mm\"", "material[0].friction=0.2",
                                      "output.history_every=1", "run.seed=2"}));

  const fs::path z = write_scenario(d, R"([sweep]
parameters = { "material[0].friction" = [0.2, 0.3, 0.4], "run.seed" = [7, 8, 9], "generate[0].radius" = { from = "1 mm", to = "0.3 cm", count = 3 } }
combine = "zip"
)");
  const auto zipped = run::plan_sweep_runs(run::read_sweep_spec(z.string()));
  ASSERT_EQ(zipped.size(), 3u);
  EXPECT_EQ(zipped[2].values,
            (std::vector<std::string>{"0.4", "9", "3 mm"}));  // in the unit of `from`
  EXPECT_EQ(zipped[2].seed, 9u);
  EXPECT_EQ(zipped[2].overrides.back(), "run.seed=9");
}

TEST(SweepPlan, BadInputIsReportedWithPositions) {
  const fs::path d = sweep_dir("plan_bad");
  const fs::path f = write_scenario(d, R"([sweep]
parameters = { "material[0].friction" = [], "generate[0].radius" = { from = "1 mm", to = "2 MPa", count = 0 } }
replicas = 0
combine = "zipper"
jbos = 2
)");
  try {
    (void)run::read_sweep_spec(f.string());
    FAIL() << "expected a ScenarioError";
  } catch (const ScenarioError& e) {
    const std::string m = e.what();
    const std::string file = f.string();
    EXPECT_NE(m.find(file + ":42:1: error: sweep.jbos: unknown key `jbos`; did you mean `jobs`?"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find(file + ":40:12: error: sweep.replicas: expected an integer from 1 to"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find(file + ":41:11: error: sweep.combine: expected \"grid\" or \"zip\""),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("sweep.parameters.\"material[0].friction\": expected at least one value"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("sweep.parameters.\"generate[0].radius\".count: expected an integer from 1"),
              std::string::npos)
        << m;
  }
}

TEST(Sweep, TwoValuesTimesTwoReplicasGiveFourCompletedRows) {
  const fs::path d = sweep_dir("grid");
  const fs::path f = write_scenario(d, R"([sweep]
parameters = { "material[0].friction" = [0.2, 0.5] }
replicas = 2
jobs = 2
)");
  const fs::path out = d / "out";
  const auto r = run_cli("sweep " + f.string() + " --out " + out.string(), d);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const auto t = summary(out);
  EXPECT_EQ(t.header, (std::vector<std::string>{"run", "dir", "material[0].friction", "seed",
                                                "status", "exit_code", "wall_seconds", "error"}));
  ASSERT_EQ(t.rows.size(), 4u);
  std::set<std::pair<std::string, std::string>> combos;
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(cell(t, k, "run"), std::to_string(k));
    EXPECT_EQ(cell(t, k, "status"), "completed") << cell(t, k, "error");
    EXPECT_EQ(cell(t, k, "exit_code"), "0");
    EXPECT_FALSE(cell(t, k, "wall_seconds").empty());
    combos.insert({cell(t, k, "material[0].friction"), cell(t, k, "seed")});
    // The child ran with the row's seed and friction.
    // The point's folder is named by its values and seed.
    const std::string dir = cell(t, k, "dir");
    EXPECT_EQ(dir.rfind("friction=" + cell(t, k, "material[0].friction") +
                            "_seed=" + cell(t, k, "seed") + "_",
                        0),
              0u)
        << dir;
    const auto run = nlohmann::json::parse(slurp(out / dir / "run.json"));
    EXPECT_EQ(run["status"], "completed");
    EXPECT_EQ(std::to_string(run["seed"].get<long long>()), cell(t, k, "seed"));
    const auto rec = nlohmann::json::parse(slurp(out / dir / "sweep.json"));
    EXPECT_EQ(rec["overrides"][0], "material[0].friction=" + cell(t, k, "material[0].friction"));
  }
  EXPECT_EQ(combos.size(), 4u);  // each (value, seed) once: the replicas have distinct seeds
  EXPECT_EQ(cell(t, 0, "seed"), "1");
  EXPECT_EQ(cell(t, 1, "seed"), "2");
  EXPECT_NE(r.out.find("[4/4]"), std::string::npos) << r.out;

  // Running the same sweep again reuses every completed run.
  const fs::path last = out / cell(t, 3, "dir") / "run.json";
  const auto before = fs::last_write_time(last);
  const auto again = run_cli("sweep " + f.string() + " --out " + out.string() + " --quiet", d);
  ASSERT_EQ(again.code, 0) << again.out << again.err;
  EXPECT_NE(again.out.find("skipped 4 completed runs"), std::string::npos) << again.out;
  EXPECT_EQ(fs::last_write_time(last), before);
  const auto t2 = summary(out);
  ASSERT_EQ(t2.rows.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(cell(t2, k, "status"), "completed");

  // A changed value list reruns only the runs whose overrides changed.
  const fs::path g = write_scenario(d, R"([sweep]
parameters = { "material[0].friction" = [0.2, 0.6] }
replicas = 2
)");
  const auto changed = run_cli("sweep " + g.string() + " --out " + out.string() + " --quiet", d);
  ASSERT_EQ(changed.code, 0) << changed.out << changed.err;
  EXPECT_NE(changed.out.find("skipped 2 completed runs"), std::string::npos) << changed.out;
  EXPECT_EQ(cell(summary(out), 3, "material[0].friction"), "0.6");
}

TEST(Sweep, InvalidCombinationBecomesARowAndExitOne) {
  const fs::path d = sweep_dir("invalid");
  const fs::path f = write_scenario(d, R"([sweep]
parameters = { "generate[0].radius" = ["1 mm", "-1 mm"] }
)");
  const fs::path out = d / "out";
  const auto r = run_cli("sweep " + f.string() + " --out " + out.string() + " --quiet", d);
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  const auto t = summary(out);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(cell(t, 0, "status"), "completed") << cell(t, 0, "error");
  EXPECT_EQ(cell(t, 1, "status"), "invalid");
  EXPECT_EQ(cell(t, 1, "generate[0].radius"), "-1 mm");
  const std::string error = cell(t, 1, "error");
  EXPECT_NE(error.find("generate[0].radius"), std::string::npos) << error;
  EXPECT_NE(error.find("-1 mm"), std::string::npos) << error;
  EXPECT_TRUE(cell(t, 1, "exit_code").empty());
  EXPECT_FALSE(fs::exists(out / cell(t, 1, "dir") / "run.json"));  // never run
  // The error holds commas: the raw line must quote it.
  EXPECT_NE(slurp(out / "summary.csv").find(",\"sweep value"), std::string::npos);
}

TEST(Sweep, UnknownSweptKeyIsAnInputError) {
  const fs::path d = sweep_dir("badkey");
  const fs::path f = write_scenario(d, R"([sweep]
parameters = { "material[0].fricton" = [0.2, 0.5] }
)");
  const auto r = run_cli("sweep " + f.string() + " --out " + (d / "out").string(), d);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(f.string() + ":39:16: error: sweep.parameters.\"material[0].fricton\": "),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("did you mean `friction`"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "out" / "summary.csv"));
  const fs::path none = d / "none.toml";
  std::ofstream(none) << kTiny;
  const auto n = run_cli("sweep " + none.string() + " --out " + (d / "out").string(), d);
  EXPECT_EQ(n.code, 2);
  EXPECT_NE(n.err.find("error: sweep: the scenario has no [sweep] table"), std::string::npos)
      << n.err;
}

// A point is known by what it computes, not by its place in the list: a range with more
// values reuses every completed point it shares with the earlier one.
TEST(Sweep, AChangedRangeReusesEveryCompletedPoint) {
  const fs::path d = sweep_dir("range");
  const fs::path out = d / "out";
  const fs::path f = write_scenario(d, R"([sweep]
parameters = { "material[0].friction" = { from = 0.2, to = 0.6, count = 3 } }
)");
  ASSERT_EQ(run_cli("sweep " + f.string() + " --out " + out.string() + " --quiet", d).code, 0);
  const auto first = summary(out);
  ASSERT_EQ(first.rows.size(), 3u);
  std::map<std::string, fs::file_time_type> written;
  for (std::size_t k = 0; k < 3; ++k) {
    const fs::path json = out / cell(first, k, "dir") / "run.json";
    written[cell(first, k, "dir")] = fs::last_write_time(json);
  }
  const fs::path g = write_scenario(d, R"([sweep]
parameters = { "material[0].friction" = { from = 0.2, to = 0.6, count = 5 } }
)");
  const auto r = run_cli("sweep " + g.string() + " --out " + out.string() + " --quiet", d);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("skipped 3 completed runs"), std::string::npos) << r.out;
  const auto second = summary(out);
  ASSERT_EQ(second.rows.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) EXPECT_EQ(cell(second, k, "status"), "completed");
  for (const auto& [dir, time] : written)
    EXPECT_EQ(fs::last_write_time(out / dir / "run.json"), time) << dir;
  EXPECT_EQ(cell(second, 2, "dir"), cell(first, 1, "dir"));  // 0.4: the middle of both
}

// A point the user ran by hand into the sweep's folder, with the same values, is not redone.
TEST(Sweep, APointRunByHandWithTheSameValuesIsReused) {
  const fs::path d = sweep_dir("by_hand");
  const fs::path out = d / "out";
  const fs::path f = write_scenario(d, R"([sweep]
parameters = { "material[0].friction" = [0.3, 0.4] }
)");
  const auto hand =
      run_cli("run " + f.string() + " --out " + (out / "my_run").string() +
                  " --quiet --set material[0].friction=0.3 --set run.seed=1 --threads 2",
              d);
  ASSERT_EQ(hand.code, 0) << hand.err;
  const auto r = run_cli("sweep " + f.string() + " --out " + out.string() + " --quiet", d);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("skipped 1 completed run"), std::string::npos) << r.out;
  const auto t = summary(out);
  EXPECT_EQ(cell(t, 0, "dir"), "my_run");
  EXPECT_EQ(cell(t, 1, "status"), "completed");
}

// Two sweeps on one folder: the second refuses while the first works, so no point runs twice.
TEST(Sweep, ASecondSweepOnTheSameFolderRefusesWhileTheFirstWorks) {
  const fs::path d = sweep_dir("lock");
  const fs::path out = d / "out";
  std::string slow = kTiny;
  slow.replace(slow.find("until = { steps = 50 }"), 22, "until = { steps = 300000 }");
  slow.replace(slow.find("gravity = \"0 0 -9.81 m/s^2\""), 27,
               "gravity = \"0 0 0 m/s^2\"");  // none rolls off
  std::ofstream(d / "slow.toml")
      << slow << "\n[sweep]\nparameters = { \"material[0].friction\" = [0.3, 0.4] }\njobs = 1\n";
  const std::string start = "sh -c '" + std::string(FRAGDEM_BINARY) + " sweep " +
                            (d / "slow.toml").string() + " --out " + out.string() + " --quiet > " +
                            (d / "first.txt").string() + " 2>&1 & echo $! > " +
                            (d / "first.pid").string() + "'";
  ASSERT_EQ(std::system(start.c_str()), 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (slurp(out / "sweep.lock").empty() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const auto second =
      run_cli("sweep " + (d / "slow.toml").string() + " --out " + out.string() + " --quiet", d);
  EXPECT_EQ(second.code, 2) << second.out << second.err;
  EXPECT_NE(second.err.find("another sweep"), std::string::npos) << second.err;
  // The first finishes both points, each run once (one process segment each).
  const long long pid = std::stoll(slurp(d / "first.pid"));
  while (kill(static_cast<pid_t>(pid), 0) == 0 &&
         std::chrono::steady_clock::now() < deadline + std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const auto t = summary(out);
  ASSERT_EQ(t.rows.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(cell(t, k, "status"), "completed");
    const auto j = nlohmann::json::parse(slurp(out / cell(t, k, "dir") / "run.json"));
    EXPECT_EQ(j["segments"].size(), 1u);
  }
}
