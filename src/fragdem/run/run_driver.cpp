#include "fragdem/run/run_driver.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "fragdem/core/error.hpp"
#include "fragdem/core/run_pulse.hpp"
#include "fragdem/core/stop_request.hpp"
#include "fragdem/io/atomic_file.hpp"
#include "fragdem/io/csv_writer.hpp"
#include "fragdem/io/history_columns.hpp"
#include "fragdem/io/json_file.hpp"
#include "fragdem/io/progress.hpp"
#include "fragdem/io/pvd_series.hpp"
#include "fragdem/io/scenario_json.hpp"
#include "fragdem/io/scenario_reader.hpp"
#include "fragdem/io/vtk_writer.hpp"
#include "fragdem/io/wall_mesh.hpp"
#include "fragdem/lab/grain_breakage.hpp"
#include "fragdem/lab/protocols/crush_lab.hpp"
#include "fragdem/lab/stage.hpp"
#include "fragdem/lab/start_checks.hpp"
#include "fragdem/lab/world_builder.hpp"
#include "fragdem/measure/fragments.hpp"
#include "fragdem/run/checkpoint.hpp"
#include "fragdem/run/provenance.hpp"
#include "fragdem/run/resume_changes.hpp"
#include "fragdem/run/run_directory.hpp"
#include "fragdem/run/run_units.hpp"
#include "fragdem/run/sweep_csv.hpp"

namespace fragdem::run {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

std::atomic<long long> g_interrupt_at_step{-1};

// The flag is core's (core/stop_request.hpp), so that the genesis loops can poll it too.
extern "C" void on_signal(int) { g_stop_requested = 1; }

bool interrupt_pending(long long step) {
  const long long at = g_interrupt_at_step.load();
  return g_stop_requested != 0 || (at >= 0 && step >= at);
}

// Everything one run holds while it walks its stages.
struct Session {
  io::Scenario scenario;
  lab::BuiltWorld built;
  std::unique_ptr<engine::Engine> engine;
  std::unique_ptr<lab::GrainBreakage> breakage;  // [breakage], or null
  std::vector<lab::StepHook*> hooks;             // acting between steps (the breakage)
  std::string out;
  DriverState d;
  CheckpointMeta meta;
  std::unique_ptr<io::CsvWriter> history;
  std::unique_ptr<io::PvdSeries> pvd;
  std::vector<std::string> material_names;
  std::vector<double> row;
  double dt_critical = 0;
  Clock::time_point started = Clock::now();
  long long max_steps = -1;
  std::vector<std::pair<std::string, double>> final_report;  // the test's report (files)
  OutputManifest manifest;                                   // every file written into `out`
  // Provenance (run.json): this process's segment, and those before it (a resumed run).
  std::string command;
  std::string segment_started_at = utc_timestamp();
  long long segment_first_step = 0;
  nlohmann::json earlier_segments = nlohmann::json::array();
  std::string run_started_at;                // of the first segment
  std::string phase = "building the world";  // while there is no engine yet
  Clock::time_point last_checkpoint = Clock::now(), last_heartbeat = Clock::now();
  // Progress on stderr (nothing with --quiet), from the genesis' first pulse to the end.
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> null_sink{nullptr, &std::fclose};
  std::unique_ptr<io::ProgressReporter> progress;
  std::string identity;            // io::scenario_identity of the scenario as read (run.json)
  std::string pulse_phase;         // the genesis phase the progress line shows
  long long pulse_first_step = 0;  // the genesis' step count when that phase began
  long long breaks_logged = -1;    // bond breaks in bond_breaks.csv; -1: not written (write_logs)

  world::World& world() { return built.world; }
  [[nodiscard]] const lab::Protocol& protocol() const { return lab::protocol_for(scenario); }
  [[nodiscard]] const nlohmann::json& changes_json() const { return meta.changes; }
  [[nodiscard]] double wall_seconds() const {
    return d.wall_seconds + std::chrono::duration<double>(Clock::now() - started).count();
  }
};

// `rel` inside the run directory, listed in its manifest (written by fragdem, removed by
// --overwrite): every output path goes through here.
std::string output_file(Session& s, const fs::path& rel) {
  const fs::path path = fs::path(s.out) / rel;
  s.manifest.add(path);
  return path.string();
}

// Whether the coming step must compute its diagnostics (strain and kinetic energy, mean
// forces): when it writes a history row, when the stop rule reads them, or when the stage may
// end with it (its final row).  Other steps skip them; the ledger's path integrals are exact
// either way.
bool needs_diagnostics(const Session& s, const io::StopRule& rule, double fraction) {
  const long long next = s.built.world.step + 1;
  if (next % s.scenario.output.history_every == 0) return true;
  if (s.max_steps >= 0 && next >= s.max_steps) return true;
  switch (rule.kind) {
    case io::StopKind::kEquilibrium:
      return true;
    case io::StopKind::kSteps:
      return next - s.d.origin.step >= static_cast<long long>(rule.value);
    case io::StopKind::kTime:
      return s.built.world.time + 1.5 * s.engine->dt() >= s.d.origin.time + rule.value;
    default:
      return fraction > 0.995;
  }
}

std::vector<std::string> history_header(Session& s) {
  auto cols = io::history_columns(s.world(), s.scenario.output.probes);
  for (auto& c : s.protocol().history_columns(s.scenario)) cols.push_back(std::move(c));
  if (s.breakage)
    for (auto& c : lab::grain_breakage_history_columns()) cols.push_back(std::move(c));
  if (s.scenario.run.density_scaling) cols.emplace_back("scaled_mass_ratio");
  return cols;
}

void write_history_row(Session& s) {
  if (!s.engine->diagnostics_current()) s.engine->refresh_energies();
  io::history_row(s.world(), *s.engine, s.scenario.output.probes, s.row);
  s.protocol().history_values(s.scenario, s.world(), *s.engine, s.row);
  if (s.breakage)
    lab::grain_breakage_history_values(*s.breakage, s.world(), s.scenario.breakage.surface_energy,
                                       s.row);
  if (s.scenario.run.density_scaling) s.row.push_back(s.engine->diagnostics().scaled_mass_ratio);
  s.history->write_row(s.row);
  s.d.history_rows = static_cast<long long>(s.history->rows());
}

void write_snapshot(Session& s) {
  const fs::path dir = fs::path(s.out) / "snapshots";
  fs::create_directories(dir);
  char name[64];
  std::snprintf(name, sizeof name, "particles_%06lld.vtu", s.d.snapshots);
  char wname[64];
  std::snprintf(wname, sizeof wname, "walls_%06lld.vtp", s.d.snapshots);
  output_file(s, fs::path("snapshots") / name);
  output_file(s, fs::path("snapshots") / wname);
  std::vector<std::int32_t> fragment;
  if (!s.world().bonds.empty() || !s.world().bond_breaks.empty()) {
    const auto& w = s.world();
    fragment = measure::find_fragments(w.particles.x, w.particles.radius, w.particles.mass,
                                       w.bonds.slot_a, w.bonds.slot_b)
                   .label_of;
  }
  io::write_particles_vtu((dir / name).string(), s.world().particles, s.material_names, fragment);
  io::write_walls_vtp((dir / wname).string(), s.world().walls,
                      io::plane_patch_half_size(s.world().particles, s.world().walls));
  s.pvd->add(s.world().time, (dir / name).string(), (dir / wname).string());
  s.d.snapshot_times.push_back(s.world().time);
  ++s.d.snapshots;
}

// Fragments (connected components of the bond graph) of a run that has or had bonds.
bool has_bonds(Session& s) { return !s.world().bonds.empty() || !s.world().bond_breaks.empty(); }

void write_fragments(Session& s, const fs::path& file) {
  const auto& w = s.world();
  const auto& p = w.particles;
  const auto grain = lab::grain_info(s.scenario, w);
  const auto f = measure::find_fragments(p.x, p.radius, p.mass, w.bonds.slot_a, w.bonds.slot_b,
                                         grain.generator >= 0 ? grain.solid_fraction : 1.0);
  fs::create_directories(file.parent_path());
  s.manifest.add(file);
  io::write_file_atomic(file.string(), measure::fragments_csv(f));
}

// The break log: one row per failed bond, in the order they failed.
void write_bond_breaks(Session& s) {
  std::string text = "time,step,x,y,z,id_a,id_b,mode,sigma,tau,energy,bond_type\n";
  const auto& types = s.scenario.bond_types;
  for (const auto& b : s.world().bond_breaks) {
    const std::string type = b.type >= 0 && static_cast<std::size_t>(b.type) < types.size()
                                 ? types[static_cast<std::size_t>(b.type)].name
                                 : "";
    text += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", b.time, b.step, b.position.x(),
                        b.position.y(), b.position.z(), b.id_a, b.id_b,
                        b.tensile ? "tensile" : "shear", b.sigma, b.tau, b.energy, type);
  }
  io::write_file_atomic(output_file(s, "bond_breaks.csv"), text);
  s.breaks_logged = static_cast<long long>(s.world().bond_breaks.size());
}

// The break logs hold every break up to the state on disk: rewritten (atomically) at each
// checkpoint and at the end, so that a run killed between two checkpoints and resumed writes
// the same logs as one left alone.
void write_logs(Session& s) {
  if (has_bonds(s) && s.breaks_logged != static_cast<long long>(s.world().bond_breaks.size()))
    write_bond_breaks(s);
  if (s.breakage)
    io::write_file_atomic(output_file(s, "grain_breaks.csv"),
                          lab::grain_breaks_csv(s.breakage->events()));
}

// The run directory as a test's protocol writes into it.
lab::RunFiles run_files(Session& s) {
  return {s.out, [&s](const fs::path& rel) { return output_file(s, rel); },
          [&s] { s.history->flush(); }};
}

// What a run stopped early (interrupted, --max-steps) has to show so far: the break log and,
// for a Brazilian or uniaxial test stopped in its loading, the results and crack maps up to
// now (the peak so far; the `end` map is the state at the stop).  An interrupt writes its
// checkpoint first, and the resumed run rewrites them all when it completes.  A failure here
// is only a warning: the stop, and the checkpoint a resume needs, must not turn into a
// failed run.
void write_reports_so_far(Session& s, bool in_loading) {
  try {
    if (has_bonds(s)) write_bond_breaks(s);
    if (in_loading) {
      auto files = run_files(s);
      s.final_report = s.protocol().report(s.scenario, s.world(), s.d.origin.monitor, files, false);
    }
  } catch (const std::exception& e) {
    std::cerr << "fragdem: warning: could not write the reports so far: " << e.what() << "\n";
  }
}

bool snapshot_due(Session& s) {
  const auto& o = s.scenario.output;
  if (o.snapshot_every_steps) return s.world().step % *o.snapshot_every_steps == 0;
  if (o.snapshot_every_time) {
    if (s.world().time + 1e-9 * s.engine->dt() >= s.d.next_snapshot_time) {
      while (s.d.next_snapshot_time <= s.world().time + 1e-9 * s.engine->dt())
        s.d.next_snapshot_time += *o.snapshot_every_time;
      return true;
    }
  }
  return false;
}

nlohmann::json specimens_json(const std::vector<lab::SpecimenReport>& reports) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& r : reports) {
    nlohmann::json o = nlohmann::json::object();
    for (const auto& [k, v] : r.values) o[k] = v;
    a.push_back(o);
  }
  return a;
}

// This process's part of the run: a run killed and resumed has one segment per process.
nlohmann::json current_segment(Session& s, const std::string& status) {
  nlohmann::json seg = {{"command", s.command},
                        {"started_at", s.segment_started_at},
                        {"status", status},
                        {"first_step", s.segment_first_step},
                        {"last_step", s.engine ? s.world().step : s.segment_first_step},
                        {"threads", s.engine ? s.engine->threads() : s.built.options.threads}};
  seg.update(process_identity());
  if (status != "running") seg["finished_at"] = utc_timestamp();
  return seg;
}

// What every run.json says, from the first moment on: status, provenance, the process.
nlohmann::json run_json_head(Session& s, const std::string& status, const std::string& message) {
  nlohmann::json segments = s.earlier_segments;
  segments.push_back(current_segment(s, status));
  nlohmann::json j = {{"status", status},
                      {"program", "fragdem"},
                      {"version", FRAGDEM_VERSION},
                      {"commit", build_commit()},
                      {"name", s.scenario.run.name},
                      {"command", segments.front().value("command", s.command)},
                      {"host", host_name()},
                      {"started_at", s.run_started_at},
                      {"scenario_identity", s.identity},
                      {"segments", segments}};
  if (status == "running") {
    j["process"] = process_identity();
    j["heartbeat_at"] = utc_timestamp();
    j["phase"] = s.phase;
  } else {
    j["finished_at"] = utc_timestamp();
  }
  if (!message.empty()) j["message"] = message;
  return j;
}

nlohmann::json run_json(Session& s, const std::string& status, const std::string& message) {
  nlohmann::json head = run_json_head(s, status, message);
  if (!s.engine) {  // before the world exists (genesis), or its building failed
    head["scenario"] = io::scenario_to_json(s.scenario);
    return head;
  }
  const auto& e = s.engine->energy();
  const double wall = s.wall_seconds();
  const long long steps = s.world().step;
  nlohmann::json stages = nlohmann::json::array();
  for (std::size_t k = 0; k < s.d.stage_steps.size(); ++k)
    stages.push_back({{"name", s.scenario.stages[k].name},
                      {"steps", s.d.stage_steps[k]},
                      {"wall_seconds", s.d.stage_wall_seconds[k]}});
  const double particle_steps =
      static_cast<double>(s.world().particles.size()) * static_cast<double>(steps);
  nlohmann::json j = {
      {"seed", s.scenario.run.seed},
      {"threads", s.engine->threads()},
      {"threads_requested", s.built.options.threads},
      {"wall_seconds", wall},
      {"steps", steps},
      {"particle_steps_per_second", wall > 0 ? particle_steps / wall : 0.0},
      {"dt", s.engine->dt()},
      {"dt_critical", s.dt_critical},
      {"density_scaling", s.scenario.run.density_scaling},
      {"stages", stages},
      {"final",
       {{"time", s.world().time},
        {"particles", s.world().particles.size()},
        {"contacts", s.engine->diagnostics().contacts},
        {"kinetic_energy", e.kinetic()},
        {"strain_energy", e.strain},
        {"bonds", s.world().bonds.size()},
        {"bonds_broken", s.world().bond_breaks.size()},
        {"bond_strain_energy", e.bond_strain},
        {"bond_breakage_energy", e.bond_breakage},
        {"friction_dissipated", e.friction},
        {"damping_dissipated", e.damping()},
        {"boundary_work", e.boundary_work},
        {"gravity_work", e.gravity_work},
        {"viscous_dissipated", e.viscous},
        {"local_damping_dissipated", e.local_damping},
        {"replacement_energy", e.replacement},
        {"mass_scaling_energy", e.mass_scaling},
        {"rolling_dissipated", e.rolling},
        {"spring_stiffening_energy", e.spring_stiffening},
        {"energy_residual", e.residual()},
        {"unbalanced_force_ratio", s.engine->diagnostics().unbalanced_force_ratio()}}},
      {"history_units",
       history_units(s.history ? s.history->columns() : std::vector<std::string>{})},
      {"specimens", specimens_json(s.d.specimens)},
      {"scenario", io::scenario_to_json(s.scenario)},
  };
  if (s.scenario.run.density_scaling)
    j["final"]["scaled_mass_ratio"] = s.engine->diagnostics().scaled_mass_ratio;
  if (s.scenario.run.density_scaling)
    j["density_scaling_note"] =
        "masses are fictitious (seed ch. 3 density scaling): dynamics and kinetic energy are not "
        "physical";
  if (!s.changes_json().empty()) j["changes"] = s.changes_json();
  if (s.scenario.lab.active()) {
    nlohmann::json results = nlohmann::json::object();
    // A run that stopped inside its fragmentation stage (failed, interrupted, --max-steps)
    // reports that stage's monitor: the peak so far.
    const auto stage = static_cast<std::size_t>(s.d.stage);
    const bool in_crush = stage < s.scenario.stages.size() &&
                          s.scenario.stages[stage].until.kind == io::StopKind::kFragmentation;
    for (const auto& [k, v] : s.protocol().results(s.scenario, s.world(), *s.engine,
                                                   in_crush ? s.d.origin.monitor : s.d.crush))
      results[k] = v;
    for (const auto& [k, v] : s.final_report) results[k] = v;
    j["results"] = results;
    j["results_units"] = results_units(results);
  }
  if (s.breakage) {
    nlohmann::json b = nlohmann::json::object();
    for (const auto& [k, v] : lab::grain_breakage_results(*s.breakage, s.world())) b[k] = v;
    j["breakage"] = b;
  }
  head.update(j);
  return head;
}

void write_run_json(Session& s, const std::string& status, const std::string& message = "") {
  io::write_json_atomic(output_file(s, "run.json"), run_json(s, status, message));
  s.last_heartbeat = Clock::now();
}

void checkpoint(Session& s) {
  s.d.wall_seconds = s.wall_seconds();
  s.started = Clock::now();
  s.history->flush();
  if (s.breakage) {
    s.d.grain_breaks = s.breakage->events();
    s.d.next_cluster = s.breakage->next_cluster();
  }
  write_logs(s);
  write_checkpoint(s.out, s.world(), *s.engine, s.d, s.meta, s.scenario.source_text);
  s.last_checkpoint = Clock::now();
}

// run.json "running" is rewritten this often, so that its heartbeat tells a live run from a
// killed one on another host too (on this host the process id tells).
constexpr double kHeartbeatSeconds = 30;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// The periodic wall-time checkpoint (output.checkpoint_interval, 0 = none) and the heartbeat.
void keep_safe(Session& s) {
  const double interval = s.scenario.output.checkpoint_interval;
  if (interval > 0 && seconds_since(s.last_checkpoint) >= interval) checkpoint(s);
  if (seconds_since(s.last_heartbeat) >= kHeartbeatSeconds) write_run_json(s, "running");
}

// A guard of run.max_steps / --max-steps or run.max_wall_time that ends the run as
// "stopped", with a checkpoint (`fragdem resume --set run.max_steps=...` goes on); or "".
std::string guard_hit(const Session& s, const std::string& stage) {
  const auto& run = s.scenario.run;
  if (s.max_steps >= 0 && s.built.world.step >= s.max_steps)
    return fmt::format("stopped at --max-steps {} in stage {}; continue with: fragdem resume {}",
                       s.max_steps, stage, s.out);
  if (run.max_steps && s.built.world.step >= *run.max_steps)
    return fmt::format(
        "stopped at run.max_steps = {} in stage {}; continue with: fragdem resume {} --set "
        "run.max_steps=N",
        *run.max_steps, stage, s.out);
  if (run.max_wall_time && s.wall_seconds() >= *run.max_wall_time)
    return fmt::format(
        "stopped at run.max_wall_time = {} s in stage {}; continue with: fragdem resume {} --set "
        "\"run.max_wall_time=T h\"",
        *run.max_wall_time, stage, s.out);
  return "";
}

void open_progress(Session& s, bool quiet) {
  if (quiet) s.null_sink.reset(std::fopen("/dev/null", "w"));
  std::FILE* out = quiet && s.null_sink ? s.null_sink.get() : stderr;
  s.progress = std::make_unique<io::ProgressReporter>(!quiet && isatty(STDERR_FILENO), out);
}

// The stage loop.  `mid_stage`: resuming inside stage d.stage (its `set` was already applied).
int drive(Session& s, bool mid_stage) {
  auto& progress = *s.progress;
  const auto& out_cfg = s.scenario.output;
  auto& world = s.world();
  auto files = run_files(s);
  s.phase = "stages";
  for (; s.d.stage < static_cast<int>(s.scenario.stages.size()); ++s.d.stage) {
    const auto& stage = s.scenario.stages[static_cast<std::size_t>(s.d.stage)];
    if (!mid_stage) {
      for (const auto& a : stage.set) lab::apply_set(a, world, *s.engine, s.protocol());
      s.d.origin = lab::stage_origin(stage.until, world);
      s.d.stage_steps.push_back(0);
      s.d.stage_wall_seconds.push_back(0);
    }
    mid_stage = false;
    const auto stage_clock = Clock::now();
    const double stage_wall_before = s.d.stage_wall_seconds.back();
    const auto stage_wall = [&] {
      s.d.stage_wall_seconds.back() = stage_wall_before + seconds_since(stage_clock);
    };
    progress.begin_stage(stage.name);
    double first_ratio = 0;  // the equilibrium rule's first ratio, for the progress line
    const bool in_loading = stage.until.kind == io::StopKind::kFragmentation;
    for (;;) {
      const double f = lab::stop_progress(stage.until, s.d.origin, world, *s.engine);
      if (f >= 1.0) break;
      if (const auto why = guard_hit(s, stage.name); !why.empty()) {
        stage_wall();
        progress.end_stage();
        if (world.step % out_cfg.history_every != 0) write_history_row(s);
        checkpoint(s);
        write_reports_so_far(s, in_loading);
        write_run_json(s, "stopped", why);
        return kExitCompleted;
      }
      if (interrupt_pending(world.step)) {
        stage_wall();
        progress.end_stage();
        checkpoint(s);
        write_reports_so_far(s, in_loading);
        write_run_json(s, "interrupted",
                       "interrupted at step " + std::to_string(world.step) +
                           "; continue with: fragdem resume " + s.out);
        std::cerr << "fragdem: interrupted at step " << world.step
                  << "; checkpoint written, resume with `fragdem resume " << s.out << "`\n";
        return kExitInterrupted;
      }
      for (auto* hook : s.hooks) hook->before_step(*s.engine);
      s.engine->step(needs_diagnostics(s, stage.until, f));
      for (auto* hook : s.hooks) hook->after_step(*s.engine);
      ++s.d.stage_steps.back();
      if (world.step % out_cfg.history_every == 0) write_history_row(s);
      if (snapshot_due(s)) write_snapshot(s);
      lab::StepView view{s.scenario, stage, world, files, s.d.protocol};
      s.protocol().after_step(view);
      if (out_cfg.fragments_every_steps && world.step % *out_cfg.fragments_every_steps == 0 &&
          has_bonds(s)) {
        char name[64];
        std::snprintf(name, sizeof name, "fragments_%09lld.csv", world.step);
        write_fragments(s, fs::path(s.out) / "fragments" / name);
      }
      if (out_cfg.checkpoint_every_steps && world.step % *out_cfg.checkpoint_every_steps == 0)
        checkpoint(s);
      keep_safe(s);
      progress.count(world.step - s.d.origin.step, world.step);
      if (progress.due()) {
        const auto view =
            lab::progress_view(stage.until, s.d.origin, world, *s.engine, f, first_ratio);
        progress.update(view.fraction, world.step - s.d.origin.step, world.step, view.detail);
      }
    }
    stage_wall();
    progress.end_stage();
    if (in_loading) s.d.crush = s.d.origin.monitor;
    // Every finished stage is a point to go on from (the last one's end is the run's end).
    if (out_cfg.checkpoint_interval > 0 &&
        s.d.stage + 1 < static_cast<int>(s.scenario.stages.size()))
      checkpoint(s);
  }
  if (world.step % out_cfg.history_every != 0) write_history_row(s);
  if (has_bonds(s)) write_fragments(s, fs::path(s.out) / "fragments.csv");
  write_logs(s);
  if (s.d.snapshot_times.empty() || s.d.snapshot_times.back() != world.time) write_snapshot(s);
  s.final_report = s.protocol().report(s.scenario, world, s.d.crush, files, true);
  s.history->flush();
  write_run_json(s, "completed");
  // A completed run has nothing left to resume: its checkpoints (tens of MB at the seed's
  // size) go, after run.json says completed.
  remove_checkpoints(s.out);
  return kExitCompleted;
}

// Runs `body`; any exception (an instability, a full disk, memory) ends the run as "failed"
// with the reason in run.json, never as a run.json that says "running".
int guarded(Session& s, const std::function<int()>& body) {
  const auto record = [&](const std::string& status, const std::string& message) {
    try {
      if (s.history) s.history->flush();
      write_run_json(s, status, message);
    } catch (const std::exception& e2) {
      std::cerr << "fragdem: could not record the failure in " << s.out
                << "/run.json: " << e2.what() << "\n";
    }
  };
  try {
    return body();
  } catch (const ScenarioError& e) {
    // Found once the world is assembled (e.g. a generator's file): still the scenario's fault.
    std::cerr << e.what();
    record("failed", e.what());
    return kExitInvalid;
  } catch (const StopRequested& e) {
    // Before the first step (a specimen's genesis) there is nothing to checkpoint; a
    // compaction kept in a genesis_cache is written only once whole.
    const std::string message = std::string("interrupted during ") + e.what() +
                                ", before the run's first step; start it again with --overwrite";
    std::cerr << "fragdem: " << message << "\n";
    record("interrupted", message);
    return kExitInterrupted;
  } catch (const std::bad_alloc&) {
    const std::string message =
        "out of memory (the machine could not give the run the memory it asked for)";
    std::cerr << "fragdem: run failed: " << message << "\n";
    record("failed", message);
    return kExitFailed;
  } catch (const std::exception& e) {
    std::cerr << "fragdem: run failed: " << e.what() << "\n";
    record("failed", e.what());
    return kExitFailed;
  }
}

// The genesis' pulse (core/run_pulse.hpp): its phases on the progress line, and run.json's
// heartbeat fresh through a compaction of many minutes.
void on_pulse(void* context, const char* phase, double fraction, long long steps) {
  auto& s = *static_cast<Session*>(context);
  if (s.pulse_phase != phase) {
    s.pulse_phase = phase;
    s.pulse_first_step = steps;
    s.progress->begin_stage(phase);
  }
  s.progress->update(fraction, steps - s.pulse_first_step, steps);
  if (seconds_since(s.last_heartbeat) < kHeartbeatSeconds) return;
  s.phase = phase;
  write_run_json(s, "running");
}

struct PulseScope {
  explicit PulseScope(Session& s) { set_pulse_handler(&on_pulse, &s); }
  ~PulseScope() { set_pulse_handler(nullptr, nullptr); }
  PulseScope(const PulseScope&) = delete;
  PulseScope& operator=(const PulseScope&) = delete;
};

}  // namespace

void install_interrupt_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

void request_interrupt_at_step(long long step) {
  g_stop_requested = 0;
  g_interrupt_at_step = step;
}

// `resuming`: the particles and bonds come from the checkpoint, so a bonded specimen's
// genesis is not redone (only its bond types are checked, as by `fragdem check`).
static void open_session(Session& s, bool resuming) {
  s.built = lab::build_world(s.scenario, s.meta.threads, /*run_genesis=*/!resuming);
  s.meta.threads = s.built.options.threads;
  // A lab preset's stages run before the file's own; they are echoed in run.json.
  auto stages = s.protocol().stages(s.scenario, s.built.world);
  s.scenario.stages.insert(s.scenario.stages.begin(), stages.begin(), stages.end());
  if (!resuming) {
    std::vector<ScenarioIssue> issues;
    lab::check_stop_rules_reachable(s.scenario.stages, s.built.world, issues);
    if (!issues.empty()) throw ScenarioError(issues);
  }
  s.engine = std::make_unique<engine::Engine>(s.built.world, s.built.options);
  s.breakage = lab::grain_breakage_from_scenario(s.scenario, s.built.world);
  if (s.breakage) s.hooks.push_back(s.breakage.get());
  for (const auto& m : s.built.world.materials) s.material_names.push_back(m.name);
}

int run_scenario(const RunRequest& r) {
  Session s;
  try {
    s.scenario = io::read_scenario_file(r.scenario_file, r.overrides);
    s.identity = io::scenario_identity(s.scenario);
    s.meta = {fs::absolute(r.scenario_file).string(), r.overrides, r.threads};
    if (r.keep_going) {
      const auto state = inspect_run_directory(r.out_dir);
      const bool same = state.run_json.is_object() &&
                        state.run_json.value("scenario_identity", std::string()) == s.identity;
      if (same && state.status == "completed") {
        std::cerr << "fragdem: " << r.out_dir << " holds this run, completed; kept (--continue)\n";
        return kExitCompleted;
      }
      if (same && state.has_checkpoint && !state.alive) {
        std::cerr << "fragdem: " << r.out_dir << " holds this run, "
                  << (state.stale ? "stale" : state.status) << "; resuming it (--continue)\n";
        return resume_run(r.out_dir, r.quiet, r.threads, {}, r.command);
      }
    }
    prepare_output_directory(r.out_dir, r.overwrite, r.scenario_file);
  } catch (const ScenarioError& e) {
    std::cerr << e.what();
    return kExitInvalid;
  } catch (const DirectoryRefused& e) {
    std::cerr << "fragdem: " << e.what() << "\n";
    return kExitInvalid;
  } catch (const std::exception& e) {
    std::cerr << "fragdem: cannot use the output directory " << r.out_dir << ": " << e.what()
              << "\n";
    return kExitFailed;
  }
  s.out = r.out_dir;
  s.max_steps = r.max_steps;
  s.command = r.command.empty() ? "fragdem run " + r.scenario_file : r.command;
  s.run_started_at = s.segment_started_at;
  s.manifest = OutputManifest(s.out);
  return guarded(s, [&] {
    write_run_json(s, "running");  // from the first moment: the folder says what it holds
    open_progress(s, r.quiet);
    {
      const PulseScope pulses(s);
      open_session(s, false);  // a bonded specimen's genesis runs here
    }
    if (!s.pulse_phase.empty()) s.progress->end_stage();
    s.d.specimens = s.built.specimens;
    s.engine->initialise();
    s.dt_critical = s.engine->critical_time_step();
    const auto dt_check = lab::check_time_step(s.scenario, s.dt_critical);
    for (const auto& w : dt_check.warnings) std::cerr << w.format("warning") << "\n";
    if (!dt_check.errors.empty()) throw ScenarioError(dt_check.errors);
    s.history =
        std::make_unique<io::CsvWriter>(output_file(s, "history.csv"), history_header(s), 64);
    s.pvd = std::make_unique<io::PvdSeries>(output_file(s, "snapshots.pvd"));
    write_run_json(s, "running");
    write_history_row(s);
    if (s.scenario.output.snapshot_every_steps || s.scenario.output.snapshot_every_time) {
      write_snapshot(s);
      if (s.scenario.output.snapshot_every_time)
        s.d.next_snapshot_time = *s.scenario.output.snapshot_every_time;
    }
    return drive(s, false);
  });
}

int resume_run(const std::string& out_dir, bool quiet, int threads,
               const std::vector<std::string>& overrides, const std::string& command) {
  Session s;
  s.out = out_dir;
  s.command = command.empty() ? "fragdem resume " + out_dir : command;
  std::string text;
  ResumeChanges changes;
  try {
    check_resumable(out_dir);
    s.meta = read_checkpoint_meta(out_dir, &text);
    if (threads > 0) s.meta.threads = threads;  // saved in the next checkpoint's meta.json
    changes = plan_resume_changes(text, s.meta.overrides, overrides);
    // The scenario is re-read from the copy saved with the checkpoint, under its original
    // name so that relative paths (e.g. generator files) still resolve.
    s.scenario = io::read_scenario_string(text, s.meta.scenario_file, changes.all_overrides);
    s.identity = io::scenario_identity(s.scenario);
    open_session(s, true);
  } catch (const ScenarioError& e) {
    std::cerr << e.what();
    return kExitInvalid;
  } catch (const DirectoryRefused& e) {
    std::cerr << "fragdem: cannot resume: " << e.what() << "\n";
    return kExitInvalid;
  } catch (const std::exception& e) {
    std::cerr << "fragdem: cannot resume: " << e.what() << "\n";
    return kExitFailed;
  }
  // The earlier processes' segments, from the run.json they left (a killed one says running).
  const auto previous = io::read_json(fs::path(out_dir) / "run.json");
  if (previous && previous->contains("segments") && (*previous)["segments"].is_array()) {
    s.earlier_segments = (*previous)["segments"];
    auto& last = s.earlier_segments.back();
    if (last.value("status", std::string()) == "running")
      last["status"] = "killed (no end recorded)";
    s.run_started_at = previous->value("started_at", s.segment_started_at);
  } else {
    s.run_started_at = s.segment_started_at;
  }
  s.manifest = OutputManifest(s.out);
  return guarded(s, [&] {
    s.d = read_checkpoint_state(out_dir, s.world(), *s.engine);
    s.segment_first_step = s.world().step;
    if (s.breakage) s.breakage->restore(s.d.grain_breaks, s.d.next_cluster);
    apply_resume_changes(changes, s.scenario, s.world(), *s.engine, s.meta);
    s.dt_critical = s.engine->critical_time_step();
    s.history = std::make_unique<io::CsvWriter>(
        io::CsvWriter::resume((fs::path(out_dir) / "history.csv").string(), history_header(s),
                              static_cast<std::size_t>(s.d.history_rows), 64));
    s.pvd = std::make_unique<io::PvdSeries>(
        io::PvdSeries::resume((fs::path(out_dir) / "snapshots.pvd").string(), s.world().time));
    s.breaks_logged = -1;  // the log on disk may hold breaks past the checkpoint: rewritten
    write_run_json(s, "running");
    open_progress(s, quiet);
    return drive(s, true);
  });
}

}  // namespace fragdem::run
