// A laboratory test behind one interface (`[lab] test = ...`): the walls it adds, the stages it
// runs before the file's own, the actions those stages take, what it measures every row of
// history.csv, what it does after each step, and what it reports at the end.  The run driver
// calls this interface and never asks which test it runs; lab/protocols/protocols.cpp holds the one
// table from a test to its protocol.  How to add a test: docs/architecture.md.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "fragdem/core/error.hpp"
#include "fragdem/engine/engine.hpp"
#include "fragdem/io/scenario.hpp"
#include "fragdem/lab/stage.hpp"
#include "fragdem/world/world.hpp"

namespace fragdem::lab {

// Flat results for run.json "results": name -> value (SI).
using Results = std::vector<std::pair<std::string, double>>;

// What the run lends a protocol for its files.
struct RunFiles {
  std::string dir;  // the run directory
  // A path inside it, listed in the run's manifest (so that --overwrite removes it).
  std::function<std::string(const std::filesystem::path&)> file;
  std::function<void()> flush_history;  // history.csv complete on disk up to now
};

// The counters a protocol keeps across a checkpoint.
struct ProtocolState {
  int snapshots_written = 0;  // e.g. the oedometer's PSD snapshots
};

// What a protocol sees of the run after a step.
struct StepView {
  const io::Scenario& scenario;
  const io::StageConfig& stage;
  world::World& world;  // a protocol may steer its walls for the next step
  RunFiles& files;
  ProtocolState& state;
};

class Protocol {
 public:
  virtual ~Protocol() = default;
  // Adds the test's walls to the World (called by build_world); problems go to `issues`.
  virtual void add_walls(const io::Scenario& /*s*/, world::World& /*w*/,
                         std::vector<ScenarioIssue>& /*issues*/) const {}
  // The test's stages, run before the file's own.
  [[nodiscard]] virtual std::vector<io::StageConfig> stages(const io::Scenario& /*s*/,
                                                            const world::World& /*w*/) const {
    return {};
  }
  // A stage action of the test's own ("lab.<name>"); false if it is not one.
  virtual bool apply_action(const io::SetAction& /*a*/, world::World& /*w*/,
                            engine::Engine& /*e*/) const {
    return false;
  }
  // Columns appended to history.csv, and their values now.
  [[nodiscard]] virtual std::vector<std::string> history_columns(const io::Scenario& /*s*/) const {
    return {};
  }
  virtual void history_values(const io::Scenario& /*s*/, const world::World& /*w*/,
                              const engine::Engine& /*e*/, std::vector<double>& /*out*/) const {}
  // After every step of every stage (snapshots at the test's milestones).
  virtual void after_step(StepView& /*view*/) const {}
  // run.json results now; `loading` is the monitor of the test's fragmentation stage.
  [[nodiscard]] virtual Results results(const io::Scenario& /*s*/, const world::World& /*w*/,
                                        const engine::Engine& /*e*/,
                                        const FragmentationMonitor& /*loading*/) const {
    return {};
  }
  // The end-of-test reports (files and their results): at the end of a completed run, or so
  // far when a run stopped early inside its loading stage (`complete` false).
  [[nodiscard]] virtual Results report(const io::Scenario& /*s*/, const world::World& /*w*/,
                                       const FragmentationMonitor& /*loading*/, RunFiles& /*files*/,
                                       bool /*complete*/) const {
    return {};
  }
};

// The protocol of a scenario's [lab] test; one that does nothing without a [lab].
const Protocol& protocol_for(const io::Scenario& s);

}  // namespace fragdem::lab
