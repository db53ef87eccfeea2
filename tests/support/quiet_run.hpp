// A run of the regression tests: one thread, no progress output, optionally interrupted at a
// step (as Ctrl-C would), so that a test can compare a run left alone with one stopped and
// resumed.  Returns the exit code of run::run_scenario.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "fragdem/run/run_driver.hpp"

namespace fragdem::test_support {

inline int run_quietly(const std::string& scenario_file, const std::vector<std::string>& overrides,
                       const std::filesystem::path& out, long long interrupt_at_step = -1) {
  run::request_interrupt_at_step(interrupt_at_step);
  const int code = run::run_scenario({.scenario_file = scenario_file,
                                      .overrides = overrides,
                                      .out_dir = out.string(),
                                      .threads = 1,
                                      .quiet = true});
  run::request_interrupt_at_step(-1);
  return code;
}

}  // namespace fragdem::test_support
