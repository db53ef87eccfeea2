#include "fragdem/core/error.hpp"

namespace fragdem {

std::string ScenarioIssue::format(const char* severity) const {
  std::string s;
  s.append(where.file.empty() ? "<scenario>" : where.file.c_str());
  s.append(":").append(std::to_string(where.line));
  s.append(":").append(std::to_string(where.column));
  s.append(": ").append(severity).append(": ");
  if (!key_path.empty()) s.append(key_path).append(": ");
  s.append(message);
  return s;
}

static std::string join_issues(const std::vector<ScenarioIssue>& issues) {
  std::string s;
  for (const auto& i : issues) s += i.format() + "\n";
  return s;
}

ScenarioError::ScenarioError(std::vector<ScenarioIssue> issues)
    : std::runtime_error(join_issues(issues)), issues_(std::move(issues)) {}

}  // namespace fragdem
