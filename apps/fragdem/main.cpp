// fragdem command line: subcommands only; all physics lives in the library.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>

#include "fragdem/core/error.hpp"
#include "fragdem/engine/engine.hpp"
#include "fragdem/io/scenario_keys.hpp"
#include "fragdem/io/scenario_reader.hpp"
#include "fragdem/lab/world_builder.hpp"
#include "fragdem/run/aggregate_command.hpp"
#include "fragdem/run/breakage_model_command.hpp"
#include "fragdem/run/energy_command.hpp"
#include "fragdem/run/plot.hpp"
#include "fragdem/run/run_driver.hpp"
#include "fragdem/run/sweep.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace fragdem;

static int check(const std::string& file, const std::vector<std::string>& overrides) {
  try {
    const auto s = io::read_scenario_file(file, overrides);
    auto built = lab::build_world(s, 0, /*run_genesis=*/false);
    engine::Engine e(built.world, built.options);
    e.refresh_materials();
    std::cout << file << ": valid; " << built.world.particles.size() << " particles, "
              << built.world.materials.size() << " materials, " << built.world.walls.size()
              << " walls, " << s.stages.size() << " stages; critical time step "
              << e.critical_time_step() << " s\n";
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

static int info(bool keys) {
  if (keys) {
    std::cout << io::scenario_reference_markdown();
    return 0;
  }
  std::cout
      << "fragdem " << FRAGDEM_VERSION << "\n"
      << "  contact laws: hertz-mindlin, linear (both with restitution dashpots, Coulomb slip)\n"
      << "  walls: plane, disk, cylinder (inside); imposed velocity or force/stress servo\n"
      << "  bonds: parallel (Potyondy & Cundall 2004), breakage log, fragments\n"
      << "  generators: lattice, file, hcp_cluster (flaws: porosity or clustered), random_fill\n"
      << "  lab presets: single_grain_crush, shielding\n"
      << "  stop rules: time, steps, wall_displacement, axial_strain, equilibrium, bonds_broken, "
         "fragmentation\n";
#ifdef _OPENMP
  std::cout << "  OpenMP: yes, " << omp_get_num_procs() << " processors available\n";
#else
  std::cout << "  OpenMP: no\n";
#endif
  std::cout << "  scenario keys: fragdem info --keys\n";
  return 0;
}

int main(int argc, char** argv) {
  CLI::App app{"fragdem: discrete element simulation of particulate fragmentation"};
  app.require_subcommand(1);
  std::string file, out, dir;
  std::vector<std::string> overrides;
  int threads = 0;
  long long max_steps = -1;
  bool quiet = false, keys = false;

  auto* run = app.add_subcommand("run", "run a scenario file");
  run->add_option("FILE", file, "scenario file (TOML)")->required()->check(CLI::ExistingFile);
  run->add_option("--out,-o", out, "output directory (default: out/<scenario name>)");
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
  res->add_flag("--quiet,-q", quiet, "no progress output");

  auto* inf = app.add_subcommand("info", "print version, capabilities and the scenario key list");
  inf->add_flag("--keys", keys, "print the scenario key reference (markdown)");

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
  auto* plt =
      app.add_subcommand("plot", "draw PNG figures of a run or sweep directory with gnuplot");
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
  plt->add_option("--out,-o", plot_request.out,
                  "PNG file, when one figure is drawn (default: in DIR)");
  plt->add_option("--x-unit", plot_request.x_unit,
                  "draw and fit x in this unit, e.g. mm (plain numbers are SI)");
  plt->add_option("--y-unit", plot_request.y_unit,
                  "draw and fit y in this unit, e.g. MPa (plain numbers are SI)");
  plt->add_flag("--y-from-zero", plot_request.y_from_zero,
                "start the y axis at 0 (not with --fit power)");
  plt->add_option("--title", plot_request.title,
                  "figure title (default: from the run or the columns)");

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
    if (out.empty()) {
      std::string stem = std::filesystem::path(file).stem().string();
      out = "out/" + stem;
    }
    run::install_interrupt_handlers();
    return run::run_scenario({file, overrides, out, threads, quiet, max_steps});
  }
  if (*chk) return check(file, overrides);
  if (*res) {
    run::install_interrupt_handlers();
    return run::resume_run(dir, quiet, threads);
  }
  if (*inf) return info(keys);
  if (*swp) {
    if (out.empty()) out = "out/" + std::filesystem::path(file).stem().string() + "-sweep";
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
