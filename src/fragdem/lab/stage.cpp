#include "fragdem/lab/stage.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "fragdem/contact/contact_model.hpp"
#include "fragdem/lab/protocol.hpp"
#include "fragdem/measure/fragments.hpp"

namespace fragdem::lab {

static double axial_gap(const io::StopRule& rule, const world::World& w) {
  const int a = w.wall_index(rule.wall), b = w.wall_index(rule.base_wall);
  if (a < 0 || b < 0) return 0.0;
  const auto& top = w.walls[static_cast<std::size_t>(a)];
  const auto& base = w.walls[static_cast<std::size_t>(b)];
  return std::abs((top.point - base.point).dot(top.normal));
}

StageOrigin stage_origin(const io::StopRule& rule, const world::World& world) {
  StageOrigin o;
  o.step = world.step;
  o.time = world.time;
  for (const auto& w : world.walls) o.wall_points.push_back(w.point);
  if (rule.kind == io::StopKind::kAxialStrain || rule.kind == io::StopKind::kFragmentation)
    o.gap = axial_gap(rule, world);
  o.bonds_broken = static_cast<long long>(world.bond_breaks.size());
  return o;
}

double loading_force(const world::World& w, int a, int b) {
  const auto& top = w.walls[static_cast<std::size_t>(a)];
  const auto& base = w.walls[static_cast<std::size_t>(b)];
  return -0.5 * (top.force.dot(top.normal) + base.force.dot(base.normal));
}

double wall_approach(const world::World& w, int a, int b) {
  const auto& top = w.walls[static_cast<std::size_t>(a)];
  const auto& base = w.walls[static_cast<std::size_t>(b)];
  return std::abs((top.start_point - base.start_point).dot(top.normal)) -
         std::abs((top.point - base.point).dot(top.normal));
}

// Mass fraction of the largest bonded piece among the balls that have or had bonds.
static double bonded_largest_fraction(const world::World& w) {
  const auto& p = w.particles;
  std::vector<std::uint8_t> bonded(p.size(), 0);
  for (std::size_t k = 0; k < w.bonds.size(); ++k)
    bonded[w.bonds.slot_a[k]] = bonded[w.bonds.slot_b[k]] = 1;
  for (const auto& b : w.bond_breaks) {
    bonded[p.slot_of(b.id_a)] = 1;
    bonded[p.slot_of(b.id_b)] = 1;
  }
  return measure::find_fragments(p.x, p.radius, p.mass, w.bonds.slot_a, w.bonds.slot_b, 1.0, bonded)
      .largest_mass_fraction();
}

static double fragmentation_progress(const io::StopRule& rule, StageOrigin& o,
                                     const world::World& w) {
  const int a = w.wall_index(rule.wall), b = w.wall_index(rule.base_wall);
  auto& m = o.monitor;
  m.force = loading_force(w, a, b);
  m.displacement = o.gap - std::abs((w.walls[static_cast<std::size_t>(a)].point -
                                     w.walls[static_cast<std::size_t>(b)].point)
                                        .dot(w.walls[static_cast<std::size_t>(a)].normal));
  if (!m.fragmented) {
    if (m.force > m.peak_force) {
      m.peak_force = m.force;
      m.peak_displacement = m.displacement;
      m.peak_bonds_broken = static_cast<long long>(w.bond_breaks.size());
      m.peak_time = w.time;
    } else if (m.peak_force > 0 && m.force < (1.0 - rule.drop) * m.peak_force &&
               static_cast<long long>(w.bond_breaks.size()) >= rule.min_breaks) {
      m.fragmented = true;
      m.trigger = 1;
      m.fragmentation_displacement = m.displacement;
    }
    // A grain can split while the platens keep loading its pieces, with no drop of the force:
    // count the bonded pieces whenever bonds broke, at most every 50 steps.
    const auto breaks = static_cast<long long>(w.bond_breaks.size());
    if (!m.fragmented && rule.split > 0 && breaks > m.checked_breaks &&
        w.step - m.checked_step >= 50) {
      m.checked_breaks = breaks;
      m.checked_step = w.step;
      m.largest_fraction = bonded_largest_fraction(w);
      if (m.largest_fraction < 1.0 - rule.split) {
        m.fragmented = true;
        m.trigger = 2;
        m.fragmentation_displacement = m.displacement;
      }
    }
  }
  if (rule.max_displacement > 0 && m.displacement >= rule.max_displacement) return 1.0;
  if (!m.fragmented) return 0.0;
  if (rule.then <= 0) return 1.0;
  return (m.displacement - m.fragmentation_displacement) / rule.then;
}

// The equilibrium rule's ratio.  Under gravity the resultant must also be small against the
// weight: while grains are landing, the impacts make the mean contact force large and the first
// ratio small although most grains are still falling (a deposit "ended" after 0.02 s without it).
static double equilibrium_ratio(const engine::Engine& engine) {
  const auto& d = engine.diagnostics();
  return std::max(d.unbalanced_force_ratio(), d.unbalanced_to_weight_ratio());
}

// Every active servo exerts its target force within `tolerance` of it.
static bool servos_on_target(const world::World& w, double tolerance) {
  for (const auto& wall : w.walls)
    if (wall.servo && wall.servo_active) {
      const double target = wall.servo_target_force();
      if (std::abs(wall.servo_measured_force() - target) > tolerance * std::abs(target))
        return false;
    }
  return true;
}

double stop_progress(const io::StopRule& rule, StageOrigin& o, const world::World& w,
                     const engine::Engine& engine) {
  double f = 0;
  switch (rule.kind) {
    case io::StopKind::kTime:
      f = (w.time - o.time) / rule.value;
      // Accumulated float time may fall short of value by rounding: end within 1e-9 dt.
      if (w.time - o.time >= rule.value - 1e-9 * engine.dt()) f = 1.0;
      break;
    case io::StopKind::kSteps:
      f = static_cast<double>(w.step - o.step) / rule.value;
      break;
    case io::StopKind::kWallDisplacement: {
      const int k = w.wall_index(rule.wall);
      f = (w.walls[static_cast<std::size_t>(k)].point - o.wall_points[static_cast<std::size_t>(k)])
              .norm() /
          std::abs(rule.value);
      break;
    }
    case io::StopKind::kAxialStrain:
      f = o.gap > 0 ? (1.0 - axial_gap(rule, w) / o.gap) / rule.value : 0.0;
      break;
    case io::StopKind::kBondsBroken: {
      f = static_cast<double>(static_cast<long long>(w.bond_breaks.size()) - o.bonds_broken) /
          rule.value;
      const int k = rule.wall.empty() ? -1 : w.wall_index(rule.wall);
      if (k >= 0 && rule.max_displacement > 0)
        f = std::max(f, (w.walls[static_cast<std::size_t>(k)].point -
                         o.wall_points[static_cast<std::size_t>(k)])
                                .norm() /
                            rule.max_displacement);
      break;
    }
    case io::StopKind::kFragmentation:
      f = fragmentation_progress(rule, o, w);
      break;
    case io::StopKind::kEquilibrium: {
      if (w.step - o.step < 10) return 0.0;
      const double r = equilibrium_ratio(engine);
      f = r <= rule.value ? 1.0 : rule.value / r;
      if (rule.servo_tolerance > 0 && !servos_on_target(w, rule.servo_tolerance))
        f = std::min(f, 0.999);
      break;
    }
  }
  return std::clamp(f, 0.0, 1.0);
}

ProgressView progress_view(const io::StopRule& rule, const StageOrigin& o, const world::World& w,
                           const engine::Engine& engine, double stop_fraction,
                           double& first_ratio) {
  ProgressView v{stop_fraction, ""};
  if (rule.kind == io::StopKind::kFragmentation) {
    const auto& m = o.monitor;
    const double mm = 1e3;
    if (m.fragmented) {
      v.fraction = 0.5 + 0.5 * std::clamp(stop_fraction, 0.0, 1.0);
      v.detail =
          fmt::format("past the peak ({:.4g} N): F/Fpeak {:.2f}, travel {:.3g} mm", m.peak_force,
                      m.peak_force > 0 ? m.force / m.peak_force : 0.0, mm * m.displacement);
      return v;
    }
    const double fall =
        m.peak_force > 0 && rule.drop > 0 ? (1.0 - m.force / m.peak_force) / rule.drop : 0.0;
    const double travel = rule.max_displacement > 0 ? m.displacement / rule.max_displacement : 0.0;
    v.fraction = 0.5 * std::clamp(std::max(fall, travel), 0.0, 0.999);
    v.detail = fmt::format("F/Fpeak {:.2f} of peak {:.4g} N (ends at {:.2f}), travel {:.3g} mm",
                           m.peak_force > 0 ? m.force / m.peak_force : 0.0, m.peak_force,
                           1.0 - rule.drop, mm * m.displacement);
    return v;
  }
  if (rule.kind == io::StopKind::kEquilibrium) {
    if (w.step - o.step < 10) return {0.0, ""};
    const double r = equilibrium_ratio(engine);
    if (!(r > 0) || !std::isfinite(r)) return {-1, ""};
    if (first_ratio <= 0) first_ratio = r;
    v.fraction = first_ratio <= rule.value
                     ? 1.0
                     : std::clamp(std::log(first_ratio / r) / std::log(first_ratio / rule.value),
                                  0.0, stop_fraction >= 1 ? 1.0 : 0.999);
    v.detail = fmt::format("unbalanced {:.2e} -> {:.1e}", r, rule.value);
  }
  return v;
}

void apply_set(const io::SetAction& a, world::World& w, engine::Engine& engine,
               const Protocol& protocol) {
  const std::string& key = a.key;
  if (key.starts_with("lab.")) {  // a test's own actions (never written in a file)
    if (!protocol.apply_action(a, w, engine)) throw std::logic_error("unknown lab action " + key);
    return;
  }
  auto vec = [&]() { return std::get<Vec3>(a.value); };
  auto num = [&]() { return std::get<double>(a.value); };
  if (key == "run.gravity") {
    w.gravity = vec();
    return;
  }
  if (key == "run.dt") {
    engine.set_dt(num());
    return;
  }
  const auto dot1 = key.find('.');
  const auto dot2 = key.find('.', dot1 + 1);
  const std::string kind = key.substr(0, dot1);
  const std::string name = key.substr(dot1 + 1, dot2 - dot1 - 1);
  const std::string field = dot2 == std::string::npos ? "" : key.substr(dot2 + 1);
  if (kind == "wall") {
    auto& wall = w.walls[static_cast<std::size_t>(w.wall_index(name))];
    // A wall is either velocity- or servo-controlled; setting one switches to it.
    if (field == "velocity") {
      wall.velocity = vec();
      wall.servo_active = false;
    } else if (field == "servo") {
      wall.servo_active = false;  // `= false`: the servo is switched off and the wall stops
      wall.velocity.setZero();
    } else if (field == "servo.target_force") {
      if (!wall.servo) throw std::runtime_error(key + ": the wall has no servo");
      wall.servo->target_force = num();
      wall.servo_target_stress.reset();
      wall.servo_active = true;
    } else if (field == "servo.target_stress") {
      if (!wall.servo || wall.servo_area <= 0)
        throw std::runtime_error(key + ": the wall has no stress servo");
      wall.servo_target_stress = num();
      wall.servo_active = true;
    }
    return;
  }
  if (kind == "material") {
    auto& m = w.materials[static_cast<std::size_t>(w.material_index(name))];
    const auto* p = find_param(contact::material_params(), field);
    if (!p || !p->settable) throw std::runtime_error("unsupported set key " + key);
    m.*p->field = num();
    engine.refresh_materials();
    return;
  }
  throw std::runtime_error("unsupported set key " + key);
}

}  // namespace fragdem::lab
