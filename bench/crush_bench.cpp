// Benchmark: the single-grain crush of seed table 3.1 (about 11,000 bonded balls, density
// scaling) to first fragmentation, run through the library exactly as `fragdem run` would
// (run::run_scenario: the scenario's own outputs -- history, snapshots, run.json -- included).
//
// Reports the wall time of the whole run and of each stage (from run.json), the steps of the
// `crush` stage, the bond-steps per second of that stage (initial bonds x crush steps / crush
// wall seconds; bonds are only removed, and few break before the first peak) and the lab
// results: first peak force, displacement at the peak, tensile strength (seed eq. 3.1).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fragdem/run/run_driver.hpp"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  CLI::App app{"fragdem benchmark: single-grain crush (seed table 3.1) to first fragmentation"};
  std::string scenario = "examples/chapter3/single_grain_crush.toml";
  std::string out, json_path;
  std::vector<std::string> overrides;
  int threads = 1;
  long long max_steps = -1;
  bool progress = false;
  app.add_option("scenario", scenario, "scenario file")->capture_default_str();
  app.add_option("--threads,-t", threads, "OpenMP threads")->capture_default_str();
  app.add_option("--out", out,
                 "output directory (default: a new temporary directory, removed at the end)");
  app.add_option("--set", overrides, "scenario override key=value (as for fragdem run)");
  app.add_option("--max-steps", max_steps,
                 "stop after N steps (a shortened run, e.g. for profiling)");
  app.add_flag("--progress", progress, "show the progress output of fragdem run");
  app.add_option("--json", json_path, "write the summary as JSON to this file");
  CLI11_PARSE(app, argc, argv);

  bool remove_out = false;
  if (out.empty()) {
    std::string tmpl = (fs::temp_directory_path() / "fragdem_crush.XXXXXX").string();
    if (!mkdtemp(tmpl.data())) {
      std::cerr << "fragdem_bench_crush: cannot create a temporary directory\n";
      return 1;
    }
    out = tmpl;
    remove_out = true;
  }

  fragdem::run::RunRequest req;
  req.scenario_file = scenario;
  req.overrides = overrides;
  req.out_dir = out;
  req.threads = threads;
  req.quiet = !progress;
  req.max_steps = max_steps;
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = fragdem::run::run_scenario(req);
  const double total_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  nlohmann::json run;
  try {
    std::ifstream in(fs::path(out) / "run.json");
    run = nlohmann::json::parse(in);
  } catch (const std::exception& ex) {
    std::cerr << "fragdem_bench_crush: no readable run.json in " << out << " (exit code " << rc
              << "): " << ex.what() << "\n";
    return 1;
  }

  const auto results = run.value("results", nlohmann::json::object());
  const double bonds0 = results.value("bonds_initial", run["final"].value("bonds", 0.0));
  long long crush_steps = 0;
  double crush_s = 0, to_crush_end_s = 0;
  bool past_crush = false;  // stages after `crush` (none in the preset) do not count
  std::printf("fragdem crush: %s, %d threads (engine %d), status %s, exit code %d\n",
              scenario.c_str(), threads, run.value("threads", 0),
              run.value("status", std::string("?")).c_str(), rc);
  std::printf("  particles %lld, bonds %.0f at start, %lld at end (%lld broken)\n",
              run["final"].value("particles", 0LL), bonds0, run["final"].value("bonds", 0LL),
              run["final"].value("bonds_broken", 0LL));
  for (const auto& st : run.value("stages", nlohmann::json::array())) {
    const std::string name = st.value("name", "");
    const double ws = st.value("wall_seconds", 0.0);
    const long long steps = st.value("steps", 0LL);
    if (!past_crush) to_crush_end_s += ws;
    if (name == "crush") {
      crush_steps = steps;
      crush_s = ws;
      past_crush = true;
    }
    std::printf("  stage %-8s %9lld steps  %8.2f s\n", name.c_str(), steps, ws);
  }
  const double run_wall = run.value("wall_seconds", 0.0);
  const double bond_rate = crush_s > 0 ? bonds0 * static_cast<double>(crush_steps) / crush_s : 0.0;
  std::printf(
      "  wall: %.2f s total (run_scenario incl. genesis and outputs), %.2f s by run.json "
      "(wall_seconds), "
      "%.2f s to the end of the crush stage\n",
      total_s, run_wall, to_crush_end_s);
  std::printf(
      "  crush stage: %.3f M bond-steps/s (bonds at start x %lld steps / %.2f s), %.3f M "
      "particle-steps/s\n",
      bond_rate * 1e-6, crush_steps, crush_s,
      crush_s > 0
          ? run["final"].value("particles", 0.0) * static_cast<double>(crush_steps) / crush_s * 1e-6
          : 0.0);
  for (const char* k :
       {"fragmented", "first_peak_force", "displacement_at_peak", "broken_bonds_at_peak",
        "tensile_strength", "fragmentation_displacement", "largest_fragment_mass_fraction",
        "bonds_broken", "fragment_count", "fragments_of_10_balls_or_more"})
    if (results.contains(k)) std::printf("  %-30s %.6g\n", k, results[k].get<double>());
  std::printf(
      "RESULT code=fragdem problem=crush threads=%d status=%s total_s=%.3f crush_steps=%lld "
      "crush_s=%.3f "
      "bonds=%.0f bond_steps_per_s=%.4g first_peak_force=%.6g displacement_at_peak=%.6g "
      "tensile_strength=%.6g\n",
      run.value("threads", 0), run.value("status", std::string("?")).c_str(), total_s, crush_steps,
      crush_s, bonds0, bond_rate, results.value("first_peak_force", 0.0),
      results.value("displacement_at_peak", 0.0), results.value("tensile_strength", 0.0));

  if (!json_path.empty()) {
    nlohmann::json j;
    j["code"] = "fragdem";
    j["problem"] = "crush";
    j["scenario"] = scenario;
    j["threads"] = run.value("threads", 0);
    j["exit_code"] = rc;
    j["status"] = run.value("status", std::string("?"));
    j["total_s"] = total_s;
    j["run_wall_seconds"] = run_wall;
    j["to_crush_end_s"] = to_crush_end_s;
    j["crush_steps"] = crush_steps;
    j["crush_s"] = crush_s;
    j["bonds_initial"] = bonds0;
    j["bond_steps_per_s"] = bond_rate;
    j["stages"] = run.value("stages", nlohmann::json::array());
    j["final"] = run["final"];
    j["results"] = results;
    std::ofstream o(json_path);
    o << j.dump(2) << "\n";
  }
  if (remove_out) {
    std::error_code ec;
    fs::remove_all(out, ec);
  }
  return rc == 0 ? 0 : 1;
}
