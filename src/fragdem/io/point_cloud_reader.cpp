#include "fragdem/io/point_cloud_reader.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fragdem/core/error.hpp"
#include "fragdem/io/point_cloud_parse.hpp"

namespace fragdem::io {
namespace cloud {

void fail(const std::string& path, int line, const std::string& message) {
  throw ScenarioError({ScenarioIssue{SourcePosition{path, line, 0}, "", message}});
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, 0, "cannot open the file (expected a readable .xyz, .ply or .stl file)");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) fail(path, 0, "read error");
  return std::move(s).str();
}

std::vector<std::string_view> tokens(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  const auto sep = [](char c) { return c == ' ' || c == '\t' || c == ',' || c == '\r'; };
  while (i < line.size()) {
    while (i < line.size() && sep(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !sep(line[i])) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

}  // namespace cloud

std::vector<Vec3> read_xyz(const std::string& path) {
  const std::string text = cloud::read_bytes(path);
  std::vector<Vec3> points;
  cloud::for_each_line(text, [&](int n, std::string_view line) {
    const auto t = cloud::tokens(line);
    if (t.empty() || t[0].front() == '#') return true;
    Vec3 p;
    for (int k = 0; k < 3; ++k) {
      if (static_cast<int>(t.size()) <= k ||
          !cloud::parse_double(t[static_cast<std::size_t>(k)], p[k]) || !std::isfinite(p[k])) {
        cloud::fail(path, n,
                    "expected three finite numbers \"x y z\", got \"" + std::string(line) + "\"");
      }
    }
    points.push_back(p);
    return true;
  });
  if (points.empty()) cloud::fail(path, 0, "no points (expected lines \"x y z\")");
  return points;
}

std::vector<Vec3> read_point_cloud(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".xyz") return read_xyz(path);
  if (ext == ".ply") return read_ply(path);
  if (ext == ".stl") return read_stl(path);
  cloud::fail(path, 0, "unknown extension \"" + ext + "\" (expected .xyz, .ply or .stl)");
}

}  // namespace fragdem::io
