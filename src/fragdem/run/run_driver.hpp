// Runs a scenario end to end: builds the World, walks the stages, writes the outputs of
// SCENARIO.md (history.csv, run.json, snapshots, checkpoints) and handles Ctrl-C/SIGTERM by
// checkpointing.  Exit codes: 0 completed, 1 failed (instability or I/O), 2 invalid
// scenario, 130 interrupted.
#pragma once
#include <string>
#include <vector>

#include "fragdem/io/scenario.hpp"

namespace fragdem::run {

struct RunRequest {
  std::string scenario_file;
  std::vector<std::string> overrides;  // --set key=value
  std::string out_dir;
  int threads = 0;                     // --threads; 0 = from the scenario
  bool quiet = false;                  // no progress output
};

int run_scenario(const RunRequest& request);
int resume_run(const std::string& out_dir, bool quiet);

// Installs the SIGINT/SIGTERM handlers that ask the running stage loop to checkpoint.
void install_interrupt_handlers();
// For tests: request an interrupt after the given step (as if a signal arrived then).
void request_interrupt_at_step(long long step);

}  // namespace fragdem::run
