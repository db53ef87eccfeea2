// fragdem command line: subcommands only; all physics lives in the library.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>

#include "fragdem/core/error.hpp"
#include "fragdem/engine/engine.hpp"
#include "fragdem/io/scenario_keys.hpp"
#include "fragdem/io/scenario_reader.hpp"
#include "fragdem/lab/protocols/crush_lab.hpp"
#include "fragdem/lab/start_checks.hpp"
#include "fragdem/lab/world_builder.hpp"
#include "fragdem/run/aggregate_command.hpp"
#include "fragdem/run/breakage_model_command.hpp"
#include "fragdem/run/energy_command.hpp"
#include "fragdem/run/plot.hpp"
#include "fragdem/run/provenance.hpp"
#include "fragdem/run/run_directory.hpp"
#include "fragdem/run/run_driver.hpp"
#include "fragdem/run/sweep.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace fragdem;

static int check(const std::string& file, const std::vector<std::string>& overrides) {
  try {
    auto s = io::read_scenario_file(file, overrides);
    auto built = lab::build_world(s, 0, /*run_genesis=*/false);
    auto stages = lab::lab_stages(s, built.world);
    stages.insert(stages.end(), s.stages.begin(), s.stages.end());
    std::vector<ScenarioIssue> issues;
    lab::check_stop_rules_reachable(stages, built.world, issues);
    engine::Engine e(built.world, built.options);
    e.refresh_materials();
    const double dt_critical = e.critical_time_step();
    auto dt = lab::check_time_step(s, dt_critical);
    issues.insert(issues.end(), dt.errors.begin(), dt.errors.end());
    for (const auto& w : dt.warnings) std::cerr << w.format("warning") << "\n";
    if (!issues.empty()) throw ScenarioError(issues);
    std::cout << file << ": valid; " << built.world.particles.size() << " particles, "
              << built.world.materials.size() << " materials, " << built.world.walls.size()
              << " walls, " << stages.size() << " stages; critical time step " << dt_critical
              << " s; about " << lab::memory_estimate(lab::particle_estimate(s)) / (1 << 20)
              << " MiB of memory\n";
    if (std::any_of(s.generators.begin(), s.generators.end(), [](const auto& g) {
          return std::holds_alternative<io::BondedSpecimenGenerator>(g);
        }))
      std::cout << "  (bonded_specimen generators are checked, not made: their genesis runs with "
                   "`fragdem run`)\n";
    return 0;
  } catch (const ScenarioError& e) {
    std::cerr << e.what();
    return 2;
  }
}

// `fragdem info DIR`: what a run directory holds, and whether a "running" run still runs.
static int info_dir(const std::string& dir) {
  const auto st = run::inspect_run_directory(dir);
  if (!st.holds_run) {
    std::cout << dir << ": no run\n";
    return 0;
  }
  const auto& j = st.run_json;
  std::string status =
      st.stale ? "stale (run.json says running, but its process is gone)" : st.status;
  if (st.alive) status = "running (its process is alive)";
  std::cout << dir << ": " << status << "\n";
  if (j.is_object()) {
    if (j.contains("name")) std::cout << "  name: " << j["name"].get<std::string>() << "\n";
    if (j.contains("command"))
      std::cout << "  command: " << j["command"].get<std::string>() << "\n";
    if (j.contains("started_at"))
      std::cout << "  started: " << j["started_at"].get<std::string>() << "\n";
    if (j.contains("finished_at"))
      std::cout << "  finished: " << j["finished_at"].get<std::string>() << "\n";
    if (j.contains("steps")) std::cout << "  steps: " << j["steps"] << "\n";
    if (j.contains("segments"))
      std::cout << "  segments (processes): " << j["segments"].size() << "\n";
  }
  if (!st.detail.empty()) std::cout << "  " << st.detail << "\n";
  std::cout << "  checkpoint: "
            << (st.has_checkpoint ? "yes (fragdem resume " + dir + ")" : std::string("none"))
            << "\n";
  return 0;
}

static int info(bool keys) {
  if (keys) {
    std::cout << io::scenario_reference_markdown();
    return 0;
  }
  // The lists come from the scenario key table, where each model is declared once.
  const auto choices = [](const char* key) {
    std::string out;
    if (const auto* spec = io::find_key_spec(key))
      for (const auto& c : spec->choices) out += (out.empty() ? "" : ", ") + c;
    return out;
  };
  std::string stops;
  for (const auto& k : io::scenario_keys()) {
    const std::string prefix = "stage[].until.";
    if (k.path.starts_with(prefix) && k.path.find('.', prefix.size()) == std::string::npos)
      stops += (stops.empty() ? "" : ", ") + k.path.substr(prefix.size());
  }
  std::cout << run::version_line() << "\n"
            << "  contact laws: " << choices("material[].law")
            << " (restitution dashpots, Coulomb slip)\n"
            << "  walls: " << choices("wall[].shape")
            << "; imposed velocity or force/stress servo\n"
            << "  bonds: " << choices("bond_type[].model") << "; breakage log, fragments\n"
            << "  generators: " << choices("generate[].kind") << "\n"
            << "  lab presets: " << choices("lab.test") << "\n"
            << "  replacement breakage ([breakage]) criteria: " << choices("breakage.criterion")
            << "\n"
            << "  stop rules: " << stops << "\n";
#ifdef _OPENMP
  std::cout << "  OpenMP: yes, " << omp_get_num_procs() << " processors available\n";
#else
  std::cout << "  OpenMP: no\n";
#endif
  std::cout << "  scenario keys: fragdem info --keys\n";
  return 0;
}

// The default output folder: out/<folder of the file>/<file name without extension>, so that
// two scenarios of one name in different folders (a reduced and a full-size test) never share it.
static std::string default_out(const std::string& file, const std::string& suffix = "") {
  const auto path = std::filesystem::absolute(file).lexically_normal();
  const std::string folder = path.parent_path().filename().string();
  return "out/" + (folder.empty() ? std::string() : folder + "/") + path.stem().string() + suffix;
}

static int dispatch(int argc, char** argv);

int main(int argc, char** argv) {
  // Every failure reaches the user as a message and an exit code, never as `terminate called`.
  try {
    return dispatch(argc, argv);
  } catch (const std::bad_alloc&) {
    std::cerr << "fragdem: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "fragdem: error: " << e.what() << "\n";
    return 1;
  }
}

static int dispatch(int argc, char** argv) {
  CLI::App app{"fragdem: discrete element simulation of particulate fragmentation"};
  app.set_version_flag("--version", run::version_line());
  app.require_subcommand(1);
  const std::string command = run::shell_command_line(std::vector<std::string>(argv, argv + argc));
  std::string file, out, dir;
  std::vector<std::string> overrides;
  int threads = 0;
  long long max_steps = -1;
  bool quiet = false, keys = false, overwrite = false, keep_going = false;

  auto* run = app.add_subcommand("run", "run a scenario file");
  run->add_option("FILE", file, "scenario file (TOML)")->required()->check(CLI::ExistingFile);
  run->add_option("--out,-o", out, "output directory (default: out/<folder>/<file name>)");
  run->add_flag(
      "--overwrite", overwrite,
      "replace a run already in the output directory (only the files fragdem wrote are removed)");
  run->add_flag("--continue", keep_going,
                "keep this scenario's completed run in the output directory, or resume it from its "
                "checkpoint, instead of refusing");
  run->add_option("--threads,-t", threads, "threads (default: run.threads, 0 = all cores)")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--set", overrides, "override a scenario key, e.g. --set run.seed=3")->take_all();
  run->add_flag("--quiet,-q", quiet, "no progress output");
  run->add_option("--max-steps", max_steps,
                  "stop after N steps with status \"stopped\" (smoke tests)");

  auto* chk = app.add_subcommand("check", "validate a scenario file without running it");
  chk->add_option("FILE", file, "scenario file (TOML)")->required()->check(CLI::ExistingFile);
  chk->add_option("--set", overrides, "override a scenario key")->take_all();

  auto* res = app.add_subcommand("resume", "continue an interrupted run from its checkpoint");
  res->add_option("DIR", dir, "output directory of the interrupted run")
      ->required()
      ->check(CLI::ExistingDirectory);
  res->add_option("--threads,-t", threads, "threads (default: those of the interrupted run)")
      ->check(CLI::NonNegativeNumber);
  res->add_option("--set", overrides,
                  "change a key from the checkpoint on, e.g. --set run.max_steps=200000")
      ->take_all();
  res->add_flag("--quiet,-q", quiet, "no progress output");

  auto* inf = app.add_subcommand(
      "info", "print version and capabilities, the scenario key list, or a run's state");
  inf->add_flag("--keys", keys, "print the scenario key reference (markdown)");
  inf->add_option("DIR", dir,
                  "a run directory: its status (completed, failed, running, stale, ...)")
      ->check(CLI::ExistingDirectory);

  int jobs = -1;
  auto* swp =
      app.add_subcommand("sweep", "run a scenario for every combination of its [sweep] values");
  swp->add_option("FILE", file, "scenario file (TOML) with a [sweep] table")
      ->required()
      ->check(CLI::ExistingFile);
  swp->add_option("--out,-o", out, "output directory (default: out/<scenario name>-sweep)");
  swp->add_option("--jobs,-j", jobs, "runs at once (default: sweep.jobs; 0 = all cores)")
      ->check(CLI::NonNegativeNumber);
  swp->add_flag("--quiet,-q", quiet, "no line per finished run");

  run::PlotRequest plot_request;
  auto* plt = app.add_subcommand(
      "plot", "draw figures (PNG, SVG, PDF) of a run or sweep directory with gnuplot");
  plt->add_option("DIR", plot_request.dir,
                  "run directory (history.csv) or sweep directory (summary.csv)")
      ->required()
      ->check(CLI::ExistingDirectory);
  plt->add_option("--x", plot_request.x,
                  "x column (sweep: a swept key; run: a history column, default time)");
  plt->add_option("--y", plot_request.y,
                  "y column (sweep: a results column; run: a history column)");
  plt->add_option("--fit", plot_request.fit,
                  "sweep fit: none, linear (default), power (log-log), quadratic")
      ->check(CLI::IsMember({"none", "linear", "power", "quadratic"}));
  plt->add_option(
      "--out,-o", plot_request.out,
      "PNG file, when one figure is drawn; its SVG and PDF go beside it (default: in DIR)");
  plt->add_option("--x-unit", plot_request.x_unit,
                  "draw and fit x in this unit, e.g. mm (plain numbers are SI)");
  plt->add_option("--y-unit", plot_request.y_unit,
                  "draw and fit y in this unit, e.g. MPa (plain numbers are SI)");
  plt->add_flag("--y-from-zero", plot_request.y_from_zero,
                "start the y axis at 0 (not with --fit power)");
  plt->add_option("--title", plot_request.title,
                  "figure title (default: from the run or the columns)");
  plt->add_option("--xlabel", plot_request.xlabel,
                  "x axis label (default: the quantity and its unit)");
  plt->add_option("--ylabel", plot_request.ylabel,
                  "y axis label (default: the quantity and its unit)");

  run::BreakageModelRequest breakage_request;
  auto* bm = app.add_subcommand(
      "breakage-model",
      "integrate the breakage mechanics model (Einav 2007, seed sec. 5.2) along a path");
  bm->add_option("FILE", breakage_request.file,
                 "input file (TOML) with a [breakage_mechanics] table")
      ->required()
      ->check(CLI::ExistingFile);
  bm->add_option("--out,-o", breakage_request.out_dir,
                 "output directory (default: out/<file name>)");
  bm->add_option("--set", breakage_request.overrides, "override a key, e.g. --set omega=\"60 deg\"")
      ->take_all();
  bm->add_flag("--quiet,-q", breakage_request.quiet, "no summary line");

  run::EnergyRequest energy;
  auto* eng = app.add_subcommand(
      "energy", "energy estimation of a confined comminution test (seed sec. 5.3)");
  eng->add_option("--out,-o", energy.out_dir, "output directory (energy_estimate.md/.csv/.json)")
      ->required();
  eng->add_option("--label", energy.label, "test name in the tables (default: sample)");
  eng->add_option("--run", energy.run_dir,
                  "oedometer run directory: history.csv, psd/initial.csv, last psd/psd_<k>.csv")
      ->check(CLI::ExistingDirectory);
  eng->add_option("--load", energy.load_file,
                  "load-displacement CSV (history.csv, or force,displacement)");
  eng->add_option("--force-column", energy.force_column,
                  "force column of --load (default: wall.top.fz, or the first of two)");
  eng->add_option("--displacement-column", energy.displacement_column,
                  "displacement column of --load");
  eng->add_option("--force-unit", energy.force_unit,
                  "unit of the force column (default: header \"[unit]\", else N)");
  eng->add_option("--displacement-unit", energy.displacement_unit,
                  "unit of the displacement column (default: header, else m)");
  eng->add_option("--area", energy.area, "cross-section for stress = F / A, e.g. \"176.7 mm^2\"");
  eng->add_option("--initial-psd", energy.initial_psd,
                  "initial PSD CSV (mass,equivalent_diameter or diameter,percent_passing)");
  eng->add_option("--final-psd", energy.final_psd, "final PSD CSV");
  eng->add_option("--mass", energy.mass,
                  "sample mass, e.g. \"120 g\" (default: sum of the initial PSD's mass column)");
  eng->add_option("--density", energy.density,
                  "grain density (default: 2750 kg/m^3, seed table 5.2)");
  eng->add_option("--gamma", energy.gamma,
                  "surface free energy (default: 0.5 N/m, seed sec. 5.3.4)");
  eng->add_option("--psd-model", energy.psd_model, "measured (default) or fitted (seed eq. 5.17)")
      ->check(CLI::IsMember({"fitted", "measured"}));
  eng->add_option("--r-min", energy.r_min,
                  "lower radius of the surface sums (default: the PSD's smallest)");
  eng->add_option("--alpha", energy.alpha, "fractal dimension of the ultimate PSD (default 2.5)");
  eng->add_option("--bins", energy.bins, "size bins of seed eq. 5.18 (default 200)")
      ->check(CLI::PositiveNumber);
  eng->add_option("--initial-void-ratio", energy.initial_void_ratio,
                  "initial void ratio (default: from the history)");
  eng->add_option("--final-stress", energy.final_stress,
                  "the test's final stress, e.g. \"23 MPa\" (default: max of the curve)");
  eng->add_option("--elastic", energy.elastic,
                  "elastic energy per unit mass, e.g. \"238.47 N*mm/g\" (skips the DEM step)");
  eng->add_option("--elastic-scenario", energy.elastic_scenario, "scenario of the elastic DEM step")
      ->check(CLI::ExistingFile);
  eng->add_option("--elastic-set", energy.elastic_overrides,
                  "override a key of the elastic scenario")
      ->take_all();
  eng->add_option("--seeds", energy.seeds, "random seeds of the DEM step (default: 1,2,3)")
      ->delimiter(',');
  eng->add_option("--r-t", energy.r_t,
                  "leave grains below this radius out of the DEM sample, e.g. \"0.14 mm\"");
  eng->add_option("--stress-column", energy.stress_column,
                  "stress column of the DEM history (default: oedometer.axial_stress_top)");
  eng->add_option("--threads,-t", energy.threads, "threads of each DEM run (default 1)")
      ->check(CLI::NonNegativeNumber);
  eng->add_option("--tables", energy.tables_dir,
                  "recompute seed table 5.6 from examples/chapter5/seed_tables")
      ->check(CLI::ExistingDirectory);
  eng->add_flag("--quiet,-q", energy.quiet, "no output but the files");

  run::AggregateRequest aggregates;
  auto* agg = app.add_subcommand(
      "aggregates", "write synthetic aggregate templates as PLY files (seed sec. 6.3.3)");
  agg->add_option("--out,-o", aggregates.out_dir, "output directory (granite_NN.ply, README.md)")
      ->required();
  agg->add_option("--count", aggregates.count, "number of templates (default 20)")
      ->check(CLI::Range(1, 999));
  agg->add_option("--seed", aggregates.seed, "random seed (default 6)");
  agg->add_flag("--quiet,-q", aggregates.quiet, "no summary line");

  CLI11_PARSE(app, argc, argv);

  if (*run) {
    if (out.empty()) out = default_out(file);
    run::install_interrupt_handlers();
    return run::run_scenario(
        {file, overrides, out, threads, quiet, max_steps, overwrite, command, keep_going});
  }
  if (*chk) return check(file, overrides);
  if (*res) {
    run::install_interrupt_handlers();
    return run::resume_run(dir, quiet, threads, overrides, command);
  }
  if (*inf) return dir.empty() ? info(keys) : info_dir(dir);
  if (*swp) {
    if (out.empty()) out = default_out(file, "-sweep");
    return run::run_sweep({file, out, jobs, quiet});
  }
  if (*plt) return run::plot_dir(plot_request);
  if (*eng) return run::run_energy(energy);
  if (*agg) return run::run_aggregates(aggregates);
  if (*bm) {
    if (breakage_request.out_dir.empty())
      breakage_request.out_dir =
          "out/" + std::filesystem::path(breakage_request.file).stem().string();
    return run::run_breakage_model(breakage_request);
  }
  return 0;
}
