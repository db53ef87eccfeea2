#include "fragdem/io/aggregate_library.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <stdexcept>

#include "fragdem/core/error.hpp"
#include "fragdem/io/atomic_file.hpp"
#include "fragdem/io/point_cloud_reader.hpp"

namespace fragdem::io {
namespace fs = std::filesystem;

namespace {
bool is_cloud(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e == ".xyz" || e == ".ply" || e == ".stl";
}
}  // namespace

genesis::AggregateTemplate load_aggregate_template(const std::string& path) {
  const std::vector<Vec3> points = read_point_cloud(path);
  try {
    return genesis::make_aggregate_template(points, fs::path(path).stem().string());
  } catch (const std::invalid_argument& e) {
    throw ScenarioError({ScenarioIssue{
        SourcePosition{path, 0, 0}, "",
        std::string(e.what()) + " (" + std::to_string(points.size()) + " points read)"}});
  }
}

std::vector<genesis::AggregateTemplate> load_aggregate_templates(const std::string& dir) {
  std::error_code ec;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.is_regular_file() && is_cloud(entry.path())) files.push_back(entry.path());
  }
  if (ec) {
    throw ScenarioError({ScenarioIssue{SourcePosition{dir, 0, 0}, "",
                                       "cannot list the directory: " + ec.message()}});
  }
  if (files.empty()) {
    throw ScenarioError(
        {ScenarioIssue{SourcePosition{dir, 0, 0}, "",
                       "no aggregate templates (expected .xyz, .ply or .stl files)"}});
  }
  std::sort(files.begin(), files.end());
  std::vector<genesis::AggregateTemplate> out;
  out.reserve(files.size());
  for (const fs::path& f : files) out.push_back(load_aggregate_template(f.string()));
  return out;
}

void write_ply_mesh(const std::string& path, const std::vector<Vec3>& vertices,
                    const std::vector<std::array<std::uint32_t, 3>>& triangles,
                    const std::vector<std::string>& comments) {
  std::string s = "ply\nformat ascii 1.0\n";
  for (const std::string& c : comments) s += "comment " + c + "\n";
  s += fmt::format("element vertex {}\nproperty double x\nproperty double y\nproperty double z\n",
                   vertices.size());
  s += fmt::format("element face {}\nproperty list uchar int vertex_indices\nend_header\n",
                   triangles.size());
  for (const Vec3& v : vertices) s += fmt::format("{:.9g} {:.9g} {:.9g}\n", v.x(), v.y(), v.z());
  for (const auto& t : triangles) s += fmt::format("3 {} {} {}\n", t[0], t[1], t[2]);
  write_file_atomic(path, s);
}

}  // namespace fragdem::io
