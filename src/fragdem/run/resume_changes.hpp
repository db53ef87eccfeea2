// `fragdem resume DIR --set KEY=VALUE`: what may change when a run goes on from its
// checkpoint, and how a change reaches the restored state.  A checkpoint holds the state
// (particles, walls, bonds, the time step, the materials' friction and damping); a key that
// only sets up that state (a generator, a wall's geometry, a stiffness that the time step was
// chosen for) would be silently overridden by it, so it is refused.  The keys that may change
// are read live from the scenario (stop rules, outputs, guards) or re-applied to the restored
// state (friction, local damping).  Every change is kept in the checkpoint's meta.json and
// listed in run.json as {step, key, old, new}.
#pragma once
#include <string>
#include <vector>

#include "fragdem/engine/engine.hpp"
#include "fragdem/io/scenario.hpp"
#include "fragdem/run/checkpoint.hpp"
#include "fragdem/world/world.hpp"

namespace fragdem::run {

struct ResumeChange {
  std::string key;        // as typed, e.g. "material[0].friction"
  std::string old_value;  // the value the run had ("default" when the file did not set it)
  std::string new_value;  // as typed
};

struct ResumeChanges {
  std::vector<std::string> all_overrides;  // the run's --set, earlier resumes', then these
  std::vector<ResumeChange> changes;
};

// The keys `--set` may change on resume, as patterns with `[]` for any index.
const std::vector<std::string>& resumable_keys();

// Checks each `added` override (ScenarioError for a key that may not change, placed on the
// command line) and finds the value it replaces.
ResumeChanges plan_resume_changes(const std::string& scenario_text,
                                  const std::vector<std::string>& earlier,
                                  const std::vector<std::string>& added);

// After the checkpoint's state is restored into `world` and `engine` (built from the changed
// `scenario`): re-applies the changed friction and damping, and records the changes in `meta`
// (its overrides and changes, which the next checkpoint and run.json carry).
void apply_resume_changes(const ResumeChanges& changes, const io::Scenario& scenario,
                          world::World& world, engine::Engine& engine, CheckpointMeta& meta);

}  // namespace fragdem::run
