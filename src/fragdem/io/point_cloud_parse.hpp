// Helpers shared by the point-cloud readers (point_cloud_reader.cpp, ply_reader.cpp,
// stl_reader.cpp); not part of the public API.
#pragma once
#include <charconv>
#include <string>
#include <string_view>
#include <vector>

namespace fragdem::io::cloud {

// Throws ScenarioError with one issue at path:line.
[[noreturn]] void fail(const std::string& path, int line, const std::string& message);

// The whole file as bytes; fails (line 0) when it cannot be opened or read.
std::string read_bytes(const std::string& path);

// Splits on spaces, tabs, commas and a trailing CR.
std::vector<std::string_view> tokens(std::string_view line);

// A double from a whole token, false when the token is not a number.
inline bool parse_double(std::string_view s, double& out) {
  if (s.size() > 1 && s.front() == '+') s.remove_prefix(1);  // from_chars rejects a leading '+'
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

// Calls f(line_number, line) for each line (1-based), line without its '\n'.
template <class F>
void for_each_line(std::string_view text, F&& f) {
  int n = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    if (!f(++n, text.substr(start, end - start))) return;
    start = end + 1;
  }
}

}  // namespace fragdem::io::cloud
