#include "fragdem/lab/protocols/oedometer_report.hpp"

#include <fmt/format.h>

#include <array>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "fragdem/measure/breakage_indices.hpp"
#include "fragdem/measure/fragments.hpp"
#include "fragdem/measure/particle_shape.hpp"

namespace fragdem::lab {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::array<double, 11> kFrEdges = {0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
constexpr std::array<double, 5> kArEdges = {1.0, 1.5, 2.0, 3.0, kInf};

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) cells.push_back(cell);
  return cells;
}

void add_histograms(std::vector<std::pair<std::string, double>>& out, const std::string& prefix,
                    const std::vector<double>& fr, const std::vector<double>& ar) {
  out.emplace_back(prefix + "shape_particles", static_cast<double>(fr.size()));
  if (fr.empty()) return;
  const auto h_fr = measure::histogram(fr, kFrEdges);
  for (std::size_t k = 0; k + 1 < kFrEdges.size(); ++k)
    out.emplace_back(
        fmt::format("{}fr_percent_{:.1f}_{:.1f}", prefix, kFrEdges[k], kFrEdges[k + 1]),
        h_fr.percent[k]);
  const auto h_ar = measure::histogram(ar, kArEdges);
  for (std::size_t k = 0; k + 1 < kArEdges.size(); ++k)
    out.emplace_back(
        fmt::format("{}ar_percent_{:.1f}_{:.1f}", prefix, kArEdges[k], kArEdges[k + 1]),
        h_ar.percent[k]);
}

}  // namespace

measure::Psd psd_from_csv(const std::string& text) {
  std::stringstream in(text);
  std::string line;
  long mass_col = -1, size_col = -1;
  std::vector<double> mass, size;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    const auto cells = split_csv(line);
    if (mass_col < 0) {
      for (std::size_t k = 0; k < cells.size(); ++k) {
        if (cells[k] == "mass") mass_col = static_cast<long>(k);
        if (cells[k] == "equivalent_diameter") size_col = static_cast<long>(k);
      }
      if (mass_col < 0 || size_col < 0)
        throw std::runtime_error(
            "PSD file: the header lacks the columns mass and equivalent_diameter");
      continue;
    }
    try {
      mass.push_back(std::stod(cells.at(static_cast<std::size_t>(mass_col))));
      size.push_back(std::stod(cells.at(static_cast<std::size_t>(size_col))));
    } catch (const std::exception&) {
      throw std::runtime_error(
          fmt::format("PSD file, line {}: expected numbers in columns mass and "
                      "equivalent_diameter",
                      line_no));
    }
  }
  return measure::Psd::from_particles(size, mass);
}

OedometerReport oedometer_report(const world::World& w, const measure::Psd& initial,
                                 double size_limit) {
  const auto& p = w.particles;
  const auto f = measure::find_fragments(p.x, p.radius, p.mass, w.bonds.slot_a, w.bonds.slot_b);
  std::vector<std::vector<std::uint32_t>> members(f.fragments.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    if (f.label_of[i] >= 0)
      members[static_cast<std::size_t>(f.label_of[i])].push_back(static_cast<std::uint32_t>(i));

  OedometerReport r;
  r.shape_csv = "label,balls,mass,equivalent_diameter,d_min,d_med,d_max,flatness,aspect\n";
  std::vector<double> fr, ar, fr_coarse, ar_coarse, sizes, masses;
  std::vector<Vec3> c;
  std::vector<double> rad;
  for (std::size_t k = 0; k < f.fragments.size(); ++k) {
    const auto& frag = f.fragments[k];
    Vec3 extents;
    if (members[k].size() == 1) {
      extents = Vec3::Constant(2 * p.radius[members[k][0]]);
    } else {
      c.clear();
      rad.clear();
      for (auto i : members[k]) {
        c.push_back(p.x[i]);
        rad.push_back(p.radius[i]);
      }
      extents = measure::minimum_bounding_box(c, rad).extents;
    }
    const double flat = extents[0] / extents[1], aspect = extents[2] / extents[0];
    fr.push_back(flat);
    ar.push_back(aspect);
    if (size_limit > 0 && frag.equivalent_diameter >= size_limit) {
      fr_coarse.push_back(flat);
      ar_coarse.push_back(aspect);
    }
    sizes.push_back(frag.equivalent_diameter);
    masses.push_back(frag.mass);
    r.shape_csv +=
        fmt::format("{},{},{},{},{},{},{},{},{}\n", frag.label, frag.balls, frag.mass,
                    frag.equivalent_diameter, extents[0], extents[1], extents[2], flat, aspect);
  }
  add_histograms(r.results, "", fr, ar);
  if (size_limit > 0) add_histograms(r.results, "coarse_", fr_coarse, ar_coarse);

  if (!sizes.empty()) {
    const auto current = measure::Psd::from_particles(sizes, masses);
    const auto b = measure::breakage_indices(initial, current);
    r.results.emplace_back("hardin_breakage", b.hardin.relative);
    r.results.emplace_back("einav_breakage", b.einav);
    r.results.emplace_back("lade_b10", b.lade_b10);
    r.results.emplace_back("marsal_breakage", b.marsal);
    r.results.emplace_back("d10_initial", b.d10_initial);
    r.results.emplace_back("d10_final", b.d10_current);
    r.results.emplace_back("d15_initial", b.d15_initial);
    r.results.emplace_back("d15_final", b.d15_current);
    r.results.emplace_back("d50_initial", b.d50_initial);
    r.results.emplace_back("d50_final", b.d50_current);
  }
  return r;
}

}  // namespace fragdem::lab
