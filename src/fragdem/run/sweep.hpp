// `fragdem sweep FILE`: runs a scenario once per combination of the values in its [sweep]
// table (sweep_plan.hpp), each run a child process
//   fragdem run FILE --out DIR/run_K --quiet --threads T --set KEY=VALUE ... --set run.seed=S
// with up to `jobs` children at once, and keeps DIR/summary.csv (one row per run, rewritten
// atomically after every finished run) up to date.  Every combination is validated first; an
// invalid one becomes a row with status "invalid" and is not run.  A run whose run.json says
// "completed" and whose DIR/run_K/sweep.json records the same overrides and the same scenario
// (outside [sweep]) is reused, not rerun.
// Exit codes: 0 every run completed; 1 some did not (summary.csv is still complete);
// 2 bad [sweep] input (FILE:LINE:COL: error: sweep.KEY: ...); 130 interrupted (Ctrl-C/SIGTERM:
// the running children checkpoint, `fragdem sweep` again resumes nothing but reruns them).
#pragma once
#include <string>

namespace fragdem::run {

struct SweepRequest {
  std::string scenario_file;
  std::string out_dir;
  int jobs = -1;  // --jobs; -1 = sweep.jobs from the file
  bool quiet = false;
};

int run_sweep(const SweepRequest& request);

}  // namespace fragdem::run
