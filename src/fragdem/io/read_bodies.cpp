// [[particle]] and [[generate]].
#include <fstream>
#include <limits>
#include <system_error>

#include <fmt/format.h>

#include "fragdem/io/scenario_sections.hpp"

namespace fragdem::io {
namespace {

void read_lattice(const TableReader& r, ReadContext& c, const std::string& material) {
  LatticeGenerator g;
  g.material = material;
  g.where = r.where();
  const auto radius = r.quantity("radius");
  const auto spacing = r.quantity("spacing");
  if (radius) g.radius = *radius;
  if (spacing) g.spacing = *spacing;
  if (auto v = r.integer_triple("count")) {
    g.count = *v;
    const double total = double(g.count[0]) * g.count[1] * g.count[2];
    if (total > std::numeric_limits<int>::max())
      r.report("count", fmt::format("{} particles is too many; expected at most {} in total", total,
                                    std::numeric_limits<int>::max()));
  }
  if (auto v = r.vector("origin")) g.origin = *v;
  if (auto v = r.quantity("jitter")) g.jitter = *v;
  if (auto v = r.vector("velocity")) g.velocity = *v;
  // Same rule as for explicit particles: neighbours may overlap by the tolerance at most.
  if (radius && spacing && 2 * *radius - *spacing > c.scenario.run.overlap_tolerance * *radius)
    r.report("spacing",
             fmt::format("spacing {} m is less than the diameter {} m, so neighbours would "
                         "overlap; expected spacing >= 2 * radius",
                         *spacing, 2 * *radius));
  c.scenario.generators.emplace_back(std::move(g));
}

void read_particle_file(const TableReader& r, ReadContext& c, const std::string& material) {
  XyzrFileGenerator g;
  g.material = material;
  g.where = r.where();
  if (auto v = r.vector("velocity")) g.velocity = *v;
  if (auto p = r.string("path")) {
    std::filesystem::path resolved(*p);
    if (resolved.is_relative()) resolved = c.base_dir / resolved;
    g.path = resolved.lexically_normal().string();
    // A regular file only: opening a FIFO or device could block or never end.
    std::error_code ec;
    const bool regular = std::filesystem::is_regular_file(resolved, ec);
    if (!regular || !std::ifstream(resolved).good())
      r.report("path",
               fmt::format("cannot read \"{}\" (resolved to \"{}\"); expected a readable text "
                           "file of \"id x y z r\" rows, relative to the scenario file",
                           *p, g.path));
  }
  c.scenario.generators.emplace_back(std::move(g));
}

}  // namespace

void read_particles(const TableReader& root, ReadContext& c) {
  for (const auto& r : entries(root, "particle")) {
    ParticleConfig p;
    p.where = r.where();
    if (auto v = r.string("material")) {
      c.materials.check(r, "material", *v);
      p.material = *v;
    }
    if (auto v = r.quantity("radius")) p.radius = *v;
    if (auto v = r.vector("position")) p.position = *v;
    if (auto v = r.vector("velocity")) p.velocity = *v;
    if (auto v = r.vector("angular_velocity")) p.angular_velocity = *v;
    if (auto v = r.boolean("fixed")) p.fixed = *v;
    c.scenario.particles.push_back(std::move(p));
  }
}

void read_generators(const TableReader& root, ReadContext& c) {
  for (auto r : entries(root, "generate")) {
    const auto kind = r.choice("kind");
    std::string material;
    if (auto v = r.string("material")) {
      c.materials.check(r, "material", *v);
      material = *v;
    }
    if (!kind) continue;
    r.set_kind(*kind);
    if (*kind == "lattice")
      read_lattice(r, c, material);
    else
      read_particle_file(r, c, material);
  }
}

}  // namespace fragdem::io
