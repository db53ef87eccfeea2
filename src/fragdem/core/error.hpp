// Error types.  A ScenarioError carries the file position and key path of one problem in a
// scenario file; the reader collects all of them before reporting (see io/scenario_reader.hpp).
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace fragdem {

struct SourcePosition {
  std::string file;
  int line = 0;    // 1-based; 0 = unknown
  int column = 0;  // 1-based; 0 = unknown
};

struct ScenarioIssue {
  SourcePosition where;
  std::string key_path;  // e.g. "material[1].poisson"
  std::string message;   // what is wrong and what is expected

  // "FILE:LINE:COL: error: KEY: MESSAGE", the format of SCENARIO.md ("warning" for a
  // problem that does not stop the run).
  [[nodiscard]] std::string format(const char* severity = "error") const;
};

// Thrown by the reader when one or more issues were found.
class ScenarioError : public std::runtime_error {
 public:
  explicit ScenarioError(std::vector<ScenarioIssue> issues);
  [[nodiscard]] const std::vector<ScenarioIssue>& issues() const { return issues_; }

 private:
  std::vector<ScenarioIssue> issues_;
};

// A run that became physically invalid (NaN, excessive overlap, escaped particle).
class InstabilityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace fragdem
