#include "fragdem/lab/protocols/crush_lab.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "fragdem/core/random.hpp"
#include "fragdem/lab/protocols/platen_stage.hpp"
#include "fragdem/measure/fragments.hpp"
#include "fragdem/measure/shielding_layout.hpp"

namespace fragdem::lab {

namespace {

const io::HcpClusterGenerator* grain_generator(const io::Scenario& s, int* index) {
  for (std::size_t k = 0; k < s.generators.size(); ++k)
    if (const auto* h = std::get_if<io::HcpClusterGenerator>(&s.generators[k])) {
      if (index) *index = static_cast<int>(k);
      return h;
    }
  return nullptr;
}

// The grain-crushing presets of this file (the oedometer has its own, oedometer_lab.cpp).
bool is_lab(const io::Scenario& s) { return s.lab.as<io::SingleGrainCrushTest>() != nullptr; }

std::string shield_name(std::size_t k) { return fmt::format("shield_{:03d}", k); }

// Symmetric layout "N1xN2" or random.
std::vector<measure::ShieldingWall> shield_layout(const io::Scenario& s, const GrainInfo& g,
                                                  double z_limit,
                                                  std::vector<ScenarioIssue>& issues) {
  const auto& lab = *s.lab.as<io::ShieldingTest>();
  const double radius = 0.5 * g.diameter;
  try {
    if (lab.shield_layout == "random")
      return measure::random_shielding(lab.shield_count, lab.shield_radius, radius, g.center,
                                       z_limit,
                                       mix_seed(s.run.seed ^ hash_name("shielding_layout")));
    // Walls do not interact with walls, so the slight overlap of neighbouring circles in the
    // seed's own layouts (0.05 mm disks 15 deg apart on a 0.729 mm grain) is accepted as the
    // seed did; only random layouts reject overlaps (seed sec. 3.3.1).
    auto walls = measure::symmetric_shielding(lab.shield_n1, lab.shield_n2, radius, g.center);
    return walls;
  } catch (const std::exception& e) {
    issues.push_back({s.lab.where, "lab.shield_layout", e.what()});
    return {};
  }
}

}  // namespace

GrainInfo grain_info(const io::Scenario& s, const world::World& w) {
  GrainInfo g;
  const auto* h = grain_generator(s, &g.generator);
  if (!h) return g;
  g.diameter = h->diameter;
  g.center = h->center;
  // Solid volume of the grain's balls as built (before any breakage: balls are never removed).
  double solid = 0;
  const auto& p = w.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.cluster[i] == g.generator)
      solid += 4.0 / 3.0 * std::numbers::pi * std::pow(p.radius[i], 3);
  const double bulk = std::numbers::pi / 6.0 * std::pow(g.diameter, 3);
  g.solid_fraction = std::clamp(solid / bulk, 1e-6, 1.0);
  return g;
}

void add_lab_walls(const io::Scenario& s, world::World& w, std::vector<ScenarioIssue>& issues) {
  if (!is_lab(s)) return;
  const auto g = grain_info(s, w);
  if (g.generator < 0) return;  // reported by the reader
  const auto& lab = *s.lab.as<io::SingleGrainCrushTest>();
  const auto* h =
      std::get_if<io::HcpClusterGenerator>(&s.generators[static_cast<std::size_t>(g.generator)]);
  for (const auto& wall : w.walls)
    if (wall.name == "top" || wall.name == "bottom" || wall.name.starts_with("shield_"))
      issues.push_back(
          {s.lab.where, "lab",
           fmt::format("the lab preset adds a wall named \"{}\", which the file defines too; "
                       "rename the file's wall",
                       wall.name)});
  const std::string platen_mat = lab.platen_material.empty() ? h->material : lab.platen_material;
  double zmin = std::numeric_limits<double>::max(), zmax = -zmin;
  const auto& p = w.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.cluster[i] != g.generator) continue;
    zmin = std::min(zmin, p.x[i].z() - p.radius[i]);
    zmax = std::max(zmax, p.x[i].z() + p.radius[i]);
  }
  // Platens: disks of the grain's diameter touching its top and bottom balls (seed sec. 3.2.2).
  auto platen = [&](const char* name, double z, double nz) {
    world::Wall d;
    d.name = name;
    d.shape = world::WallShape::kDisk;
    d.point = d.start_point = Vec3(g.center.x(), g.center.y(), z);
    d.normal = Vec3(0, 0, nz);
    d.radius = 0.5 * g.diameter;
    d.one_sided = true;  // a PFC wall has one active side: a ball is never pushed through
    d.material = w.material_index(platen_mat);
    w.walls.push_back(d);
  };
  platen("top", zmax, -1.0);
  platen("bottom", zmin, 1.0);
  const auto* shielding = s.lab.as<io::ShieldingTest>();
  if (!shielding) return;
  // Random shields start clear of the platens (one ball radius below them).  Walls do not
  // interact with walls, so a platen later passing a shield's rim changes nothing; the
  // symmetric layouts of table 3.2 are taken as they are.
  const double z_limit = 0.5 * (zmax - zmin) - h->radius;
  const auto layout = shield_layout(s, g, std::max(z_limit, 0.0), issues);
  const std::string mat =
      shielding->shield_material.empty() ? platen_mat : shielding->shield_material;
  for (std::size_t k = 0; k < layout.size(); ++k) {
    world::Wall d;
    d.name = shield_name(k);
    d.shape = world::WallShape::kDisk;
    d.point = d.start_point = layout[k].center;
    d.normal = layout[k].normal;
    d.radius = shielding->shield_radius;
    // Two-sided: a ball squeezed past the rim of a small shield touches the rim, whereas a
    // one-sided disk would push it back across the whole disk at once.
    d.material = w.material_index(mat);
    w.walls.push_back(d);
  }
}

std::vector<io::StageConfig> lab_stages(const io::Scenario& s, const world::World& w) {
  std::vector<io::StageConfig> out;
  if (!is_lab(s)) return out;
  const auto& lab = *s.lab.as<io::SingleGrainCrushTest>();
  const auto g = grain_info(s, w);
  const SourcePosition at = s.lab.where;
  if (lab.settle_steps > 0) {
    io::StageConfig st;
    st.name = "settle";
    st.until.kind = io::StopKind::kSteps;
    st.until.value = lab.settle_steps;
    st.where = at;
    out.push_back(st);
  }
  std::vector<std::string> shields;
  for (const auto& wall : w.walls)
    if (wall.name.starts_with("shield_")) shields.push_back(wall.name);
  if (const auto* shielding = s.lab.as<io::ShieldingTest>()) {
    io::StageConfig st;
    st.name = "shield";
    st.where = at;
    st.until.kind = io::StopKind::kBondsBroken;
    st.until.value = 1;
    // A shield pressing on a few balls loads their bonds mostly in compression, which never
    // breaks a bond: the walls also stop after a set travel, so they confine without punching.
    const auto* h =
        std::get_if<io::HcpClusterGenerator>(&s.generators[static_cast<std::size_t>(g.generator)]);
    if (!shields.empty()) st.until.wall = shields.front();
    st.until.max_displacement = shielding->shield_max_travel.value_or(0.5 * h->radius);
    const double v = shielding->shield_velocity.value_or(lab.platen_velocity);
    for (const auto& name : shields) {
      const auto& wall = w.walls[static_cast<std::size_t>(w.wall_index(name))];
      st.set.push_back({"wall." + name + ".velocity", io::SetValue(Vec3(v * wall.normal)), at});
    }
    out.push_back(st);
  }
  io::StageConfig crush;
  crush.name = "crush";
  crush.where = at;
  for (const auto& name : shields)
    crush.set.push_back({"wall." + name + ".velocity", io::SetValue(Vec3(Vec3::Zero())), at});
  load_until_fragmentation(crush, lab, lab, at);
  crush.until.split = lab.split_fraction;
  crush.until.then = lab.post_peak_displacement.value_or(0.02 * g.diameter);
  crush.until.max_displacement = lab.max_displacement.value_or(0.25 * g.diameter);
  out.push_back(crush);
  return out;
}

Results lab_results(const io::Scenario& s, const world::World& w, const FragmentationMonitor& m) {
  Results r;
  if (!is_lab(s)) return r;
  const auto g = grain_info(s, w);
  const double d = g.diameter;
  r.emplace_back("grain_diameter", d);
  r.emplace_back("fragmented", m.fragmented ? 1.0 : 0.0);
  r.emplace_back("fragmentation_trigger", m.trigger);  // 1: force drop, 2: split
  r.emplace_back("fragmentation_displacement", m.fragmentation_displacement);
  r.emplace_back("first_peak_force", m.peak_force);
  r.emplace_back("displacement_at_peak", m.peak_displacement);
  r.emplace_back("broken_bonds_at_peak", static_cast<double>(m.peak_bonds_broken));
  const double kappa = s.lab.as<io::SingleGrainCrushTest>()->kappa;
  r.emplace_back("kappa", kappa);
  r.emplace_back("tensile_strength", d > 0 ? kappa * m.peak_force / (d * d) : 0.0);  // seed eq. 3.1
  // Bonds are only ever removed, so intact + broken is the count the grain started with.
  r.emplace_back("bonds_initial", static_cast<double>(w.bonds.size() + w.bond_breaks.size()));
  r.emplace_back("bonds_broken", static_cast<double>(w.bond_breaks.size()));
  const auto& p = w.particles;
  std::vector<std::uint8_t> include(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) include[i] = p.cluster[i] == g.generator;
  const auto f = measure::find_fragments(p.x, p.radius, p.mass, w.bonds.slot_a, w.bonds.slot_b,
                                         g.solid_fraction, include);
  std::size_t big = 0;
  for (const auto& fr : f.fragments) big += fr.balls >= 10;
  r.emplace_back("fragment_count", static_cast<double>(f.fragments.size()));
  r.emplace_back("fragments_of_10_balls_or_more", static_cast<double>(big));
  r.emplace_back("largest_fragment_mass_fraction", f.largest_mass_fraction());
  if (s.lab.as<io::ShieldingTest>()) {
    double n = 0;
    for (const auto& wall : w.walls) n += wall.name.starts_with("shield_");
    r.emplace_back("shielding_walls", n);
  }
  return r;
}

std::vector<std::string> lab_history_columns(const io::Scenario& s) {
  if (!is_lab(s)) return {};
  return {"lab.platen_force", "lab.platen_displacement", "lab.broken_bonds"};
}

void lab_history_values(const io::Scenario& s, const world::World& w, std::vector<double>& out) {
  if (!is_lab(s)) return;
  const int a = w.wall_index("top"), b = w.wall_index("bottom");
  out.push_back(loading_force(w, a, b));
  out.push_back(wall_approach(w, a, b));
  out.push_back(static_cast<double>(w.bond_breaks.size()));
}

namespace {

class GrainCrushing final : public Protocol {
 public:
  void add_walls(const io::Scenario& s, world::World& w,
                 std::vector<ScenarioIssue>& issues) const override {
    add_lab_walls(s, w, issues);
  }
  std::vector<io::StageConfig> stages(const io::Scenario& s, const world::World& w) const override {
    return lab_stages(s, w);
  }
  std::vector<std::string> history_columns(const io::Scenario& s) const override {
    return lab_history_columns(s);
  }
  void history_values(const io::Scenario& s, const world::World& w, const engine::Engine& /*e*/,
                      std::vector<double>& out) const override {
    lab_history_values(s, w, out);
  }
  Results results(const io::Scenario& s, const world::World& w, const engine::Engine& /*e*/,
                  const FragmentationMonitor& loading) const override {
    return lab_results(s, w, loading);
  }
};

}  // namespace

const Protocol& grain_crushing_protocol() {
  static const GrainCrushing p;
  return p;
}

}  // namespace fragdem::lab
