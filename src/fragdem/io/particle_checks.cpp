// Geometry checks on explicit particles that the world builder could only turn into an
// explosion: overlaps beyond run.overlap_tolerance, and spheres crossing a cylinder wall.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "fragdem/io/scenario_sections.hpp"

namespace fragdem::io {
namespace {

// Past this many reports the file is clearly wrong as a whole; stop (also bounds the work
// when all particles sit at one point).
constexpr int kMaxReports = 20;

struct Cell {
  std::int64_t x, y, z;
  auto operator<=>(const Cell&) const = default;
};

// Cells of side h; clamped so that huge coordinates cannot overflow.  Clamping is monotone,
// so neighbours stay in the same or adjacent cells and no close pair is missed.
Cell cell_of(const Vec3& p, double h) {
  const auto c = [h](double x) {
    return static_cast<std::int64_t>(std::clamp(std::floor(x / h), -1e15, 1e15));
  };
  return {c(p.x()), c(p.y()), c(p.z())};
}

std::string where_text(const SourcePosition& p) { return fmt::format("line {}", p.line); }

struct CellHash {
  std::size_t operator()(const Cell& c) const {
    const auto h = [](std::int64_t v) {
      return static_cast<std::uint64_t>(v) * 0x9e3779b97f4a7c15ULL;
    };
    return static_cast<std::size_t>(h(c.x) ^ (h(c.y) >> 1) ^ (h(c.z) << 1));
  }
};

void check_overlaps(ReadContext& c, const std::vector<std::size_t>& valid) {
  const auto& ps = c.scenario.particles;
  if (valid.size() < 2) return;
  double r_max = 0;
  for (auto i : valid) r_max = std::max(r_max, ps[i].radius);
  const double h = 2 * r_max;  // any touching pair lies in the same or adjacent cells
  std::vector<std::pair<Cell, std::size_t>> sorted;
  sorted.reserve(valid.size());
  for (auto i : valid) sorted.emplace_back(cell_of(ps[i].position, h), i);
  std::sort(sorted.begin(), sorted.end());
  // Each occupied cell -> its [begin, end) range in `sorted`.
  std::unordered_map<Cell, std::pair<std::size_t, std::size_t>, CellHash> cells;
  cells.reserve(sorted.size());
  for (std::size_t k = 0; k < sorted.size(); ++k) {
    auto [it, inserted] = cells.try_emplace(sorted[k].first, k, k + 1);
    if (!inserted) it->second.second = k + 1;
  }

  const double tolerance = c.scenario.run.overlap_tolerance;
  int reports = 0;
  for (const auto& [cell, i] : sorted) {
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto found = cells.find(Cell{cell.x + dx, cell.y + dy, cell.z + dz});
          if (found == cells.end()) continue;
          for (std::size_t k = found->second.first; k < found->second.second; ++k) {
            const std::size_t j = sorted[k].second;
            if (j <= i) continue;  // each pair once, reported on the later particle
            const double r_small = std::min(ps[i].radius, ps[j].radius);
            const double overlap =
                ps[i].radius + ps[j].radius - (ps[i].position - ps[j].position).norm();
            if (overlap <= tolerance * r_small) continue;
            c.issues.add(
                ps[j].where, fmt::format("particle[{}]", j),
                fmt::format(
                    "overlaps particle[{}] ({}) by {:.6g} m = {:.3g} % of the smaller radius; "
                    "expected at most run.overlap_tolerance = {} %",
                    i, where_text(ps[i].where), overlap, 100 * overlap / r_small, 100 * tolerance));
            if (++reports >= kMaxReports) {
              c.issues.add(ps[j].where, "particle",
                           fmt::format("stopped after {} overlapping pairs", kMaxReports));
              return;
            }
          }
        }
  }
}

void check_cylinders(ReadContext& c, const std::vector<std::size_t>& valid) {
  const double tolerance = c.scenario.run.overlap_tolerance;
  for (std::size_t w = 0; w < c.scenario.walls.size(); ++w) {
    const auto& wall = c.scenario.walls[w];
    if (wall.shape != WallShape::kCylinder || wall.radius <= 0 || wall.height <= 0) continue;
    int reports = 0;
    for (auto i : valid) {
      const auto& p = c.scenario.particles[i];
      const Vec3 d = p.position - wall.point;
      const double along = d.dot(wall.normal);
      if (along < 0 || along > wall.height) continue;  // only within its height
      const double radial = (d - along * wall.normal).norm();
      const double excess = radial + p.radius - wall.radius;
      if (excess <= tolerance * p.radius) continue;
      c.issues.add(
          p.where, fmt::format("particle[{}]", i),
          fmt::format(
              "lies outside cylinder wall \"{}\" ({}): radial distance {:.6g} m + radius {:.6g} m "
              "> cylinder radius {:.6g} m; expected the sphere inside the cylinder",
              wall.name, where_text(wall.where), radial, p.radius, wall.radius));
      if (++reports >= kMaxReports) break;
    }
  }
}

}  // namespace

void check_particle_geometry(ReadContext& c) {
  std::vector<std::size_t> valid;  // particles whose radius and position were read correctly
  for (std::size_t i = 0; i < c.scenario.particles.size(); ++i) {
    const auto& p = c.scenario.particles[i];
    if (p.radius > 0 && std::isfinite(p.radius) && p.position.allFinite()) valid.push_back(i);
  }
  check_overlaps(c, valid);
  check_cylinders(c, valid);
}

}  // namespace fragdem::io
