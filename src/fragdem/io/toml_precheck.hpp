// A scan before toml++ parses: toml++ 3.3's is_non_ascii_horizontal_whitespace() reaches
// __builtin_unreachable for code points U+00A1..U+0499 (Latin-1, Greek, Cyrillic: "µ", "é")
// where it tests for whitespace, i.e. outside strings and after a backslash in a string.
// Both are invalid TOML anyway, so they are reported here as syntax errors instead.
#pragma once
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

}  // namespace fragdem::io
