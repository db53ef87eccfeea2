#include "fragdem/lab/start_checks.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

namespace fragdem::lab {

namespace {

// A few reports per wall or rule say enough; the rest are the same mistake.
constexpr int kReportsPerWall = 3;

// Where `dotted` (e.g. "run.dt") is written in the scenario file; the file alone if not there.
SourcePosition key_position(const io::Scenario& s, const std::string& dotted) {
  SourcePosition at{s.file, 0, 0};
  try {
    const toml::table t = toml::parse(s.source_text, s.file);
    if (const auto node = t.at_path(dotted); node) {
      at.line = static_cast<int>(node.node()->source().begin.line);
      at.column = static_cast<int>(node.node()->source().begin.column);
    }
  } catch (const std::exception&) {
  }
  return at;
}

SourcePosition wall_position(const io::Scenario& s, const world::World& w, std::size_t k) {
  const std::string& name = w.walls[k].name;
  for (const auto& wc : s.walls)
    if (wc.name == name) return wc.where;
  return s.lab.where;  // a preset's wall
}

const char* shape_name(world::WallShape shape) {
  switch (shape) {
    case world::WallShape::kPlane:
      return "plane";
    case world::WallShape::kDisk:
      return "disk";
    case world::WallShape::kCylinder:
      return "cylinder";
  }
  return "wall";
}

// How a wall is driven at a stage's start, as far as the `set` actions before it tell.
struct Drive {
  Vec3 velocity = Vec3::Zero();
  bool servo = false;
  bool known = true;  // a preset's own action (lab.*) may drive it in ways not followed here
  [[nodiscard]] bool moves() const { return !known || servo || velocity.norm() > 0; }
};

}  // namespace

void check_walls_clear_of_particles(const io::Scenario& s, const world::World& w,
                                    std::vector<ScenarioIssue>& issues) {
  const auto& p = w.particles;
  const double tolerance = s.run.overlap_tolerance;
  for (std::size_t k = 0; k < w.walls.size(); ++k) {
    const auto& wall = w.walls[k];
    // The cylinder's inside is checked where the particles are made (world_builder.cpp).
    if (wall.shape == world::WallShape::kCylinder) continue;
    int reports = 0;
    std::size_t cut = 0;
    double worst = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const auto g = wall.probe(p.x[i], p.radius[i], 0.0);
      if (!g || g->overlap <= tolerance * p.radius[i]) continue;
      ++cut;
      worst = std::max(worst, g->overlap / p.radius[i]);
      if (++reports > kReportsPerWall) continue;
    }
    if (cut == 0) continue;
    issues.push_back(
        {wall_position(s, w, k), "wall." + wall.name,
         fmt::format(
             "the {} wall cuts through {} particle{} at the start (up to {:.3g} % of a radius; "
             "run.overlap_tolerance allows {} %): the first step would fling them off. "
             "Move the wall (or the particles) so that it touches none",
             shape_name(wall.shape), cut, cut == 1 ? "" : "s", 100 * worst, 100 * tolerance)});
  }
}

void check_stop_rules_reachable(const std::vector<io::StageConfig>& stages, const world::World& w,
                                std::vector<ScenarioIssue>& issues) {
  std::vector<Drive> drive(w.walls.size());
  for (std::size_t k = 0; k < w.walls.size(); ++k) {
    drive[k].velocity = w.walls[k].velocity;
    drive[k].servo = w.walls[k].servo.has_value() && w.walls[k].servo_active;
  }
  for (const auto& stage : stages) {
    for (const auto& a : stage.set) {
      if (a.key.starts_with("lab.")) {
        for (auto& d : drive) d.known = false;
        continue;
      }
      if (!a.key.starts_with("wall.")) continue;
      const auto dot = a.key.find('.', 5);
      const int k = w.wall_index(a.key.substr(5, dot - 5));
      if (k < 0) continue;
      auto& d = drive[static_cast<std::size_t>(k)];
      const std::string field = dot == std::string::npos ? "" : a.key.substr(dot + 1);
      if (field == "velocity" && std::holds_alternative<Vec3>(a.value)) {
        d.velocity = std::get<Vec3>(a.value);
        d.servo = false;
      } else if (field == "servo") {
        d.servo = false;
        d.velocity.setZero();
      } else if (field.starts_with("servo.")) {
        d.servo = true;
      }
    }
    const auto& rule = stage.until;
    const bool moving_rule = rule.kind == io::StopKind::kWallDisplacement ||
                             rule.kind == io::StopKind::kAxialStrain ||
                             rule.kind == io::StopKind::kFragmentation;
    if (!moving_rule) continue;
    const int k = w.wall_index(rule.wall);
    const int b = rule.base_wall.empty() ? -1 : w.wall_index(rule.base_wall);
    if (k < 0) continue;  // the reader reports unknown names
    const auto& dw = drive[static_cast<std::size_t>(k)];
    const Drive db = b >= 0 ? drive[static_cast<std::size_t>(b)] : Drive{};
    const char* kind = rule.kind == io::StopKind::kWallDisplacement ? "wall_displacement"
                       : rule.kind == io::StopKind::kAxialStrain    ? "axial_strain"
                                                                    : "fragmentation";
    if (!dw.moves() && !db.moves()) {
      issues.push_back(
          {stage.where, fmt::format("stage.{}.until.{}", stage.name, kind),
           fmt::format(
               "can never be met: wall \"{}\"{} neither moves nor has a servo in this stage; "
               "give it a velocity (set = {{ \"wall.{}.velocity\" = \"0 0 -1 mm/s\" }}) or a servo",
               rule.wall, b >= 0 ? fmt::format(" (nor \"{}\")", rule.base_wall) : "", rule.wall)});
      continue;
    }
    // Strain and approach grow only while the gap between the walls closes.
    if (rule.kind != io::StopKind::kWallDisplacement && b >= 0 && dw.known && db.known &&
        !dw.servo && !db.servo) {
      const auto& ww = w.walls[static_cast<std::size_t>(k)];
      const auto& wb = w.walls[static_cast<std::size_t>(b)];
      const double side = (ww.point - wb.point).dot(ww.normal) >= 0 ? 1.0 : -1.0;
      const double opening = side * (dw.velocity - db.velocity).dot(ww.normal);
      if (opening > 0)
        issues.push_back(
            {stage.where, fmt::format("stage.{}.until.{}", stage.name, kind),
             fmt::format(
                 "can never be met: wall \"{}\" moves away from \"{}\" (the gap opens at {:.3g} "
                 "m/s); reverse its velocity",
                 rule.wall, rule.base_wall, opening)});
    }
  }
}

TimeStepCheck check_time_step(const io::Scenario& s, double dt_critical) {
  TimeStepCheck out;
  if (!(dt_critical > 0) || !std::isfinite(dt_critical) || s.run.density_scaling) return out;
  const auto judge = [&](double dt, const SourcePosition& where, const std::string& key) {
    if (dt > dt_critical)
      out.errors.push_back(
          {where, key,
           fmt::format("{:.4g} s is {:.3g} times the critical time step {:.4g} s: the run would "
                       "blow up; expected at most {:.4g} s (half the critical step), or \"auto\"",
                       dt, dt / dt_critical, dt_critical, 0.5 * dt_critical)});
    else if (dt > 0.5 * dt_critical)
      out.warnings.push_back(
          {where, key,
           fmt::format("{:.4g} s is {:.0f} % of the critical time step {:.4g} s; above half of "
                       "it the explicit integration loses energy accuracy (the default is "
                       "run.dt_safety = 0.2 of it)",
                       dt, 100 * dt / dt_critical, dt_critical)});
  };
  if (s.run.dt) judge(*s.run.dt, key_position(s, "run.dt"), "run.dt");
  for (const auto& st : s.stages)
    for (const auto& a : st.set)
      if (a.key == "run.dt" && std::holds_alternative<double>(a.value))
        judge(std::get<double>(a.value), a.where, fmt::format("stage.{}.set.\"run.dt\"", st.name));
  return out;
}

// The peak resident size of `fragdem run` on touching cubic lattices (six contacts a sphere),
// by /usr/bin/time: 533 MB for 10^6 spheres, 3.92 GB for 8 x 10^6, about 0.5 kB a sphere with
// Verlet lists and contact history.  Twice that allows for a dense random packing's twelve
// or so neighbours within the skin and for the output buffers.
constexpr std::size_t kBytesPerParticle = 1024;
std::size_t memory_estimate(std::size_t particles) {
  return particles * kBytesPerParticle + (std::size_t{64} << 20);
}

std::size_t particle_estimate(const io::Scenario& s) {
  double n = static_cast<double>(s.particles.size());
  for (const auto& g : s.generators) {
    if (const auto* l = std::get_if<io::LatticeGenerator>(&g)) {
      n += static_cast<double>(l->count[0]) * l->count[1] * l->count[2];
    } else if (const auto* b = std::get_if<io::BondedSpecimenGenerator>(&g)) {
      // Balls of radii uniform on [R_min, ratio R_min] at about 60 % solid.
      const double r_mean = 0.5 * (1 + b->radius_ratio) * b->min_radius;
      const double volume = std::numbers::pi * 0.25 * b->diameter * b->diameter * b->length;
      if (r_mean > 0) n += 0.6 * volume / (4.0 / 3.0 * std::numbers::pi * r_mean * r_mean * r_mean);
    } else if (const auto* f = std::get_if<io::RandomFillGenerator>(&g)) {
      if (const auto* c = std::get_if<genesis::GrainCount>(&f->target))
        n += static_cast<double>(c->count);
    }
  }
  return n > 1e18 ? std::size_t{1} << 60 : static_cast<std::size_t>(n);
}

std::size_t machine_memory() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::size_t kb = 0;
  std::string unit;
  while (in >> key >> kb >> unit)
    if (key == "MemTotal:") return kb * 1024;
  return 0;
}

void check_memory(const io::Scenario& s, std::vector<ScenarioIssue>& issues) {
  const std::size_t n = particle_estimate(s);
  const std::size_t need = memory_estimate(n);
  const std::size_t have = machine_memory();
  if (have == 0 || need <= have) return;
  SourcePosition where{s.file, 0, 0};
  for (const auto& g : s.generators) std::visit([&](const auto& gen) { where = gen.where; }, g);
  const double gib = 1024.0 * 1024.0 * 1024.0;
  issues.push_back(
      {where, "generate",
       fmt::format(
           "about {:.3g} particles need about {:.1f} GiB (1 kB each), more than the {:.1f} GiB "
           "this machine has: nothing was allocated. Make fewer or larger particles",
           static_cast<double>(n), need / gib, have / gib)});
}

}  // namespace fragdem::lab
