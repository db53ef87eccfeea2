// Runs a scenario end to end: builds the World, walks the stages, writes the outputs of
// SCENARIO.md (history.csv, run.json, snapshots, checkpoints) and handles Ctrl-C/SIGTERM by
// checkpointing.  A run never replaces an earlier one unless told to (run/run_directory.hpp);
// it checkpoints every output.checkpoint_interval of wall time and at every stage end, so a
// SIGKILL loses at most that much.  Exit codes: 0 completed (or stopped by a guard,
// status "stopped"), 1 failed (instability or I/O), 2 invalid scenario or refused output
// directory, 130 interrupted.
#pragma once
#include <string>
#include <vector>

#include "fragdem/io/scenario.hpp"

namespace fragdem::run {

struct RunRequest {
  // Every member has an initialiser, so that a request may name only what it sets.
  std::string scenario_file{};
  std::vector<std::string> overrides{};  // --set key=value
  std::string out_dir{};
  int threads = 0;           // --threads; 0 = from the scenario
  bool quiet = false;        // no progress output
  long long max_steps = -1;  // --max-steps: stop early with status "stopped" (smoke tests)
  bool overwrite = false;    // --overwrite: replace a run already in out_dir
  std::string command{};     // the command line, for run.json (default: a summary)
  // --continue: a run of the same scenario already in out_dir is kept when completed and
  // resumed when it has a checkpoint (study scripts rerun safely); another run is refused.
  bool keep_going = false;
};

int run_scenario(const RunRequest& request);
// `threads` > 0 replaces the interrupted run's thread count (a run checkpointed on one machine
// may go on on another); 0 keeps it.
// `overrides` (--set KEY=VALUE) change the run from the checkpoint's step on; each is recorded
// in run.json "changes" (run/resume_changes.hpp says which keys may change).
int resume_run(const std::string& out_dir, bool quiet, int threads = 0,
               const std::vector<std::string>& overrides = {}, const std::string& command = "");

// Exit codes of run/resume.
inline constexpr int kExitCompleted = 0, kExitFailed = 1, kExitInvalid = 2, kExitInterrupted = 130;

// Installs the SIGINT/SIGTERM handlers that ask the running stage loop to checkpoint.
void install_interrupt_handlers();
// For tests: request an interrupt after the given step (as if a signal arrived then).
void request_interrupt_at_step(long long step);

}  // namespace fragdem::run
