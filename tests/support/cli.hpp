// Runs the fragdem executable (FRAGDEM_BINARY, defined by tests/CMakeLists.txt) as a user would.
#pragma once
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "support/slurp.hpp"

namespace fragdem::test_support {

struct CliResult {
  int code;  // exit status; -1 if the process did not exit normally
  std::string out, err;
};

// `fragdem ARGS` with stdout and stderr kept in DIR/stdout.txt and DIR/stderr.txt; `env`
// ("NAME=value ...") is put before the command.
inline CliResult run_cli(const std::string& args, const std::filesystem::path& dir,
                         const std::string& env = "") {
  const std::filesystem::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = env + " " + std::string(FRAGDEM_BINARY) + " " + args + " > " +
                          out.string() + " 2> " + err.string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

}  // namespace fragdem::test_support
