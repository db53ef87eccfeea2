// A scan before toml++ parses: toml++ 3.3's is_non_ascii_horizontal_whitespace() reaches
// __builtin_unreachable for code points U+00A1..U+0499 (Latin-1, Greek, Cyrillic: "µ", "é")
// where it tests for whitespace, i.e. outside strings and after a backslash in a string.
// Both are invalid TOML anyway, so they are reported here as syntax errors instead.
#pragma once
#include <toml++/toml.h>

#include <optional>
#include <string>
#include <string_view>

namespace fragdem::io {

struct TomlPrecheckError {
  int line = 1;    // 1-based
  int column = 1;  // 1-based, in code points as toml++ counts
  std::string message;
};

std::optional<TomlPrecheckError> precheck_toml(std::string_view text);

class IssueCollector;

// The TOML document of a file: precheck_toml, then toml++; a syntax error is added to `issues`
// and thrown as ScenarioError (core/error.hpp).  Shared by the scenario reader and the
// breakage-model reader, whose messages must look the same.
toml::table parse_toml_document(std::string_view text, const std::string& file_name,
                                IssueCollector& issues);

}  // namespace fragdem::io
