// [[particle]] and [[generate]].
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <system_error>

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

void read_hcp_cluster(const TableReader& r, ReadContext& c, const std::string& material) {
  HcpClusterGenerator g;
  g.material = material;
  g.where = r.where();
  if (auto v = r.quantity("radius")) g.radius = *v;
  if (auto v = r.quantity("diameter")) g.diameter = *v;
  if (auto v = r.vector("center")) g.center = *v;
  if (auto v = r.quantity("layer_angle")) g.layer_angle = *v;
  if (auto v = r.quantity("flatten")) g.flatten = *v;
  if (auto v = r.quantity("porosity")) g.porosity = *v;
  if (auto v = r.integer("flaw_count"))
    g.flaw_count = static_cast<int>(std::min<std::int64_t>(*v, 1'000'000'000));
  if (auto v = r.integer("flaw_size"))
    g.flaw_size = static_cast<int>(std::min<std::int64_t>(*v, 1'000'000'000));
  if (g.porosity > 0 && g.flaw_count > 0)
    r.report("flaw_count", "both porosity and flaw_count given; expected one way of making flaws");
  if (r.has("flaw_size") && g.flaw_count == 0)
    r.report("flaw_size", "flaw_size without flaw_count; expected flaw_count = N as well");
  if (auto v = r.string("bond")) {
    c.bond_types.check(r, "bond", *v);
    g.bond = *v;
  }
  g.bond_gap = r.quantity("bond_gap").value_or(1e-6 * g.radius);
  if (auto v = r.vector("velocity")) g.velocity = *v;
  if (g.radius > 0 && g.diameter > 0 && g.diameter < 2 * g.radius)
    r.report("diameter",
             fmt::format("diameter {} m is smaller than one ball ({} m); expected D >= 2 x radius",
                         g.diameter, 2 * g.radius));
  else if (g.radius > 0 && g.diameter > 0 && std::pow(g.diameter / (2 * g.radius), 3) * 0.75 > 5e7)
    r.report("diameter",
             fmt::format("about {:.3g} balls; expected at most 5e7 (a larger ball radius or a "
                         "smaller grain)",
                         std::pow(g.diameter / (2 * g.radius), 3) * 0.74));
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
    else if (*kind == "hcp_cluster")
      read_hcp_cluster(r, c, material);
    else if (*kind == "random_fill")
      read_random_fill(r, c, material);
    else if (*kind == "bonded_specimen")
      read_bonded_specimen(r, c, material);
    else
      read_particle_file(r, c, material);
  }
}

}  // namespace fragdem::io
