// What the scenario reader reports for invalid text, for the tests that check each mistake's
// message, key path and FILE:LINE:COL.
#pragma once
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fragdem/core/error.hpp"
#include "fragdem/io/scenario_reader.hpp"

namespace fragdem::test_support {

// The name the test texts are read under.
inline constexpr const char* kScenarioFile = "test.toml";

// The issues of an invalid text; a test failure if it reads.
inline std::vector<ScenarioIssue> issues_of(const std::string& text,
                                            const std::vector<std::string>& overrides = {},
                                            const std::string& file = kScenarioFile) {
  try {
    io::read_scenario_string(text, file, overrides);
  } catch (const ScenarioError& e) {
    return e.issues();
  }
  ADD_FAILURE() << "expected a ScenarioError for:\n" << text;
  return {};
}

// The issues of a text as "key_path: message" lines, or "(valid)".
inline std::string issue_lines(const std::string& text) {
  try {
    io::read_scenario_string(text, "t.toml");
  } catch (const ScenarioError& e) {
    std::string out;
    for (const auto& i : e.issues()) out += i.key_path + ": " + i.message + "\n";
    return out;
  }
  return "(valid)";
}

// "FILE:L:C" of the first occurrence of `needle` in `text` (nth occurrence if given).
inline std::string at(const std::string& text, const std::string& needle, int nth = 0,
                      const std::string& file = kScenarioFile) {
  std::size_t p = text.find(needle);
  for (int i = 0; i < nth && p != std::string::npos; ++i) p = text.find(needle, p + 1);
  EXPECT_NE(p, std::string::npos) << needle;
  int line = 1, col = 1;
  for (std::size_t i = 0; i < p && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return fmt::format("{}:{}:{}", file, line, col);
}

inline std::string dump(const std::vector<ScenarioIssue>& issues) {
  std::string s;
  for (const auto& i : issues) s += "  " + i.format() + "\n";
  return s;
}

// Passes when one issue has exactly this position and key path and mentions `text`.
inline void expect_issue(const std::vector<ScenarioIssue>& issues, const std::string& position,
                         const std::string& key_path, const std::string& text) {
  for (const auto& i : issues) {
    const std::string pos = fmt::format("{}:{}:{}", i.where.file, i.where.line, i.where.column);
    if (pos == position && i.key_path == key_path && i.message.find(text) != std::string::npos)
      return;
  }
  ADD_FAILURE() << "no issue at " << position << " for `" << key_path << "` containing \"" << text
                << "\"; issues were:\n"
                << dump(issues);
}

}  // namespace fragdem::test_support
