#include "fragdem/io/pvd_series.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>

#include "fragdem/io/atomic_file.hpp"
#include "fragdem/io/number_format.hpp"

namespace fragdem::io {

namespace fs = std::filesystem;

namespace {

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string xml_unescape(const std::string& s) {
  static const std::pair<const char*, char> kEntities[] = {
      {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&amp;", '&'}};
  std::string out;
  for (std::size_t k = 0; k < s.size();) {
    bool replaced = false;
    for (const auto& [entity, c] : kEntities) {
      const std::string_view e(entity);
      if (s.compare(k, e.size(), e) == 0) {
        out += c;
        k += e.size();
        replaced = true;
        break;
      }
    }
    if (!replaced) out += s[k++];
  }
  return out;
}

// The path of `file` relative to the directory holding `pvd`.
std::string relative_to_pvd(const std::string& file, const std::string& pvd) {
  const fs::path dir = fs::absolute(fs::path(pvd)).parent_path();
  return fs::absolute(fs::path(file)).lexically_normal().lexically_proximate(dir).generic_string();
}

}  // namespace

PvdSeries::PvdSeries(std::string path) : path_(std::move(path)) {}

PvdSeries PvdSeries::resume(std::string path, double keep_until_time) {
  PvdSeries series(std::move(path));
  std::ifstream in(series.path_);
  // Only the format write() produces is read back: one DataSet element per line.
  static const std::regex kDataSet(
      R"re(<DataSet\s+timestep="([^"]*)"\s+group="[^"]*"\s+part="(\d+)"\s+file="([^"]*)"\s*/>)re");
  std::string line;
  std::smatch m;
  while (std::getline(in, line)) {
    if (!std::regex_search(line, m, kDataSet)) continue;
    const double time = std::stod(m[1].str());
    if (time > keep_until_time) continue;
    series.entries_.push_back({time, std::stoi(m[2].str()), xml_unescape(m[3].str())});
  }
  return series;
}

void PvdSeries::add(double time, const std::string& particles_file, const std::string& walls_file) {
  std::erase_if(entries_, [&](const Entry& e) { return e.time >= time; });
  entries_.push_back({time, 0, relative_to_pvd(particles_file, path_)});
  if (!walls_file.empty()) entries_.push_back({time, 1, relative_to_pvd(walls_file, path_)});
  write();
}

void PvdSeries::write() const {
  std::string out =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const auto& e : entries_) {
    out += "    <DataSet timestep=\"";
    append_number(out, e.time);
    out += "\" group=\"\" part=\"" + std::to_string(e.part) + "\" file=\"" + xml_escape(e.file) +
           "\"/>\n";
  }
  out += "  </Collection>\n</VTKFile>\n";
  write_file_atomic(path_, out);
}

}  // namespace fragdem::io
