// The triaxial test ([lab] test = "triaxial", io/lab_tests/triaxial.hpp) as a Protocol.
//
// Walls: two platens (planes, normal +-z) on the specimen's top and bottom, and a membrane, a
// cylinder around it whose radius a servo moves (world/wall.hpp).  They have a material of
// their own, a copy of platen_material, so that wall_friction applies to them alone.
// Stages: "consolidate" (all three walls servo-controlled to sigma_3, until equilibrium with
// both stresses within consolidation_tolerance), then "shear" (the platens approach at the
// strain rate times the consolidated height; the membrane keeps sigma_3, or for a
// constant-volume test a radius R = R0 sqrt(h0 / h)).
// Measures (compression positive, soil mechanics' convention; e.g. Wood 1990, ch. 1):
//   sigma_a = (F_top + F_bottom) / (2 pi R^2),  sigma_r = sum F_n,membrane / (2 pi R h),
//   q = sigma_a - sigma_r,  p' = (sigma_a + 2 sigma_r) / 3,
//   eps_a = 1 - h / h0,  eps_v = 1 - R^2 h / (R0^2 h0)  (h0, R0: the consolidated specimen),
//   mobilised friction sin(phi') = 3 eta / (6 + eta), eta = q / p' (triaxial compression),
//   dilatancy D = -d eps_v / d eps_a (> 0: the specimen dilates).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>

#include "fragdem/io/csv_table.hpp"
#include "fragdem/lab/protocol.hpp"
#include "fragdem/lab/stage.hpp"

namespace fragdem::lab {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr const char* kWallMaterial = "triaxial_walls";
// The shear stage's actions: the shearing starts at a strain rate (the value); the membrane
// then holds the volume instead of sigma_3.
constexpr const char* kStartShearing = "lab.start_shearing";
constexpr const char* kHoldVolume = "lab.hold_volume";
// The servos (world/wall.hpp) close this fraction of their force error per step, whatever the
// stiffness of the specimen (loose sand or bonded rock): the grains' response lags the wall,
// and 0.7 was seen to make the platens chatter between +-max_velocity, 0.1 not.  Their top
// speed, before they touch the specimen and far from the target, is a few times the pace
// the shearing strains it (strain rate x the wall's dimension).
constexpr double kServoStepFraction = 0.05;
constexpr double kServoMaxSpeed = 4;
// A drained test's membrane must expand with the shearing: a proportional servo alone would
// lag by the error that gives that speed.  An integral action moves
// its target by this fraction of the remaining error per step, so that sigma_r settles on
// sigma_3 (the servo's target is checkpointed with the wall).
constexpr double kMembraneIntegral = 2e-3;
// The strain window of the critical state: the last fifth of the shearing.
constexpr double kCriticalWindow = 0.2;
// Dilatancy is the slope of eps_v over this much axial strain, or a twentieth of the test's
// if less (a bonded specimen fails within 1 %): a difference over single rows would follow
// the noise of a few hundred grains.
constexpr double kDilatancySpan = 0.01;

const io::TriaxialTest& config(const io::Scenario& s) { return *s.lab.as<io::TriaxialTest>(); }

// The three walls of the test (const or not, as the world).
template <class World>
auto walls_of(World& w) {
  auto at = [&](const char* name) {
    return &w.walls[static_cast<std::size_t>(w.wall_index(name))];
  };
  struct Walls {
    decltype(at("")) top, bottom, membrane;
  };
  return Walls{at("top"), at("bottom"), at("membrane")};
}

// Constant volume: R^2 h stays R0^2 h0, so dR/dt = -R / (2 h) dh/dt with the platens' dh/dt.
// (First order per step: the volume drifts by (eps_a-rate dt)^2 per step, 1e-12 over a test.)
template <class Walls>
void follow_volume(const Walls& k) {
  const double h = k.top->point.z() - k.bottom->point.z();
  const double dh_dt = k.top->velocity.z() - k.bottom->velocity.z();
  k.membrane->radial_velocity = h > 0 ? -k.membrane->radius / (2 * h) * dh_dt : 0.0;
}

// The state of the specimen now.
struct Measures {
  double sigma_a = 0, sigma_r = 0, q = 0, p = 0, eps_a = 0, eps_v = 0, porosity = 0;
};

Measures measure(const world::World& w) {
  const auto k = walls_of(w);
  Measures m;
  const double h = k.top->point.z() - k.bottom->point.z(), R = k.membrane->radius;
  if (!(h > 0) || !(R > 0)) return m;
  const double area = kPi * R * R;
  m.sigma_a = 0.5 * (k.top->servo_measured_force() + k.bottom->servo_measured_force()) / area;
  m.sigma_r = k.membrane->normal_force_sum / (2 * kPi * R * h);
  m.q = m.sigma_a - m.sigma_r;
  m.p = (m.sigma_a + 2 * m.sigma_r) / 3;
  // The strains count from the consolidated specimen, recorded when the shearing starts.
  const double R0 = k.membrane->start_radius;
  const double h0 = k.top->start_point.z() - k.bottom->start_point.z();
  if (R0 > 0 && h0 > 0) {
    m.eps_a = 1 - h / h0;
    m.eps_v = 1 - R * R * h / (R0 * R0 * h0);
  }
  m.porosity = 1 - w.particles.solid_volume() / (area * h);
  return m;
}

// The specimen's extent: its axis through the mean centre, its radius and z range.
struct Extent {
  double cx = 0, cy = 0, radius = 0, zmin = 0, zmax = 0;
};

Extent extent(const world::ParticleStore& p) {
  Extent e;
  if (p.size() == 0) return e;
  for (std::size_t i = 0; i < p.size(); ++i) {
    e.cx += p.x[i].x();
    e.cy += p.x[i].y();
  }
  e.cx /= static_cast<double>(p.size());
  e.cy /= static_cast<double>(p.size());
  e.zmin = std::numeric_limits<double>::max();
  e.zmax = -e.zmin;
  for (std::size_t i = 0; i < p.size(); ++i) {
    e.radius = std::max(e.radius, std::hypot(p.x[i].x() - e.cx, p.x[i].y() - e.cy) + p.radius[i]);
    e.zmin = std::min(e.zmin, p.x[i].z() - p.radius[i]);
    e.zmax = std::max(e.zmax, p.x[i].z() + p.radius[i]);
  }
  return e;
}

// A stress servo on `wall` aiming at sigma_3 over `area`; `pace` is the shearing's pace of this
// wall (strain rate x its dimension).
void confine(world::Wall& wall, double sigma3, double area, double pace) {
  wall.servo = world::WallServo{sigma3 * area, 0.0, kServoMaxSpeed * pace, kServoStepFraction};
  wall.servo_target_stress = sigma3;
  wall.servo_area = area;
  wall.servo_active = true;
}

// The servos' areas follow the specimen: the platens press on pi R^2, the membrane on 2 pi R h.
void update_areas(world::World& w) {
  const auto k = walls_of(w);
  const double R = k.membrane->radius, h = k.top->point.z() - k.bottom->point.z();
  k.top->servo_area = k.bottom->servo_area = kPi * R * R;
  k.membrane->servo_area = 2 * kPi * R * std::max(h, 0.0);
}

// The shearing as history.csv recorded it: the rows after the consolidation (eps_a > 0, and
// the first one).  A partial last line of a killed run is skipped.
struct ShearPoint {
  double eps_a, eps_v, q, p, sigma_r, porosity;
};

std::vector<ShearPoint> shear_curve(const std::string& history) {
  const auto table = io::read_csv(history);
  std::vector<int> col;
  for (const char* name : {"lab.axial_strain", "lab.volumetric_strain", "lab.deviator_stress",
                           "lab.mean_stress", "lab.radial_stress", "lab.porosity"})
    col.push_back(table.column(name));
  std::vector<ShearPoint> curve;
  if (std::find(col.begin(), col.end(), -1) != col.end()) return curve;
  for (const auto& row : table.rows) {
    try {
      double v[6];
      for (int k = 0; k < 6; ++k) v[k] = std::stod(row[static_cast<std::size_t>(col[k])]);
      if (v[0] > 0 || (!curve.empty())) curve.push_back({v[0], v[1], v[2], v[3], v[4], v[5]});
    } catch (const std::exception&) {
    }
  }
  return curve;
}

// D = -d eps_v / d eps_a over `span` of axial strain centred on row k.
double dilatancy_at(const std::vector<ShearPoint>& c, std::size_t k, double span) {
  std::size_t a = k, b = k;
  while (a > 0 && c[k].eps_a - c[a].eps_a < 0.5 * span) --a;
  while (b + 1 < c.size() && c[b].eps_a - c[k].eps_a < 0.5 * span) ++b;
  const double de = c[b].eps_a - c[a].eps_a;
  return de > 0.5 * span ? -(c[b].eps_v - c[a].eps_v) / de : 0.0;
}

Results shear_results(const io::TriaxialTest& t, const std::vector<ShearPoint>& c) {
  Results r;
  r.emplace_back("confining_stress", t.confining_stress);
  if (c.size() < 2) return r;
  r.emplace_back("consolidated_void_ratio", c.front().porosity / (1 - c.front().porosity));
  const double span = std::min(kDilatancySpan, 0.05 * c.back().eps_a);
  std::size_t peak = 0, peak_ratio = 0;
  double max_dilatancy = -1e300;
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (c[k].q > c[peak].q) peak = k;
    if (c[k].p > 0 && c[k].q / c[k].p > c[peak_ratio].q / std::max(c[peak_ratio].p, 1e-300))
      peak_ratio = k;
    max_dilatancy = std::max(max_dilatancy, dilatancy_at(c, k, span));
  }
  r.emplace_back("peak_deviator_stress", c[peak].q);
  r.emplace_back("peak_mean_stress", c[peak].p);
  r.emplace_back("axial_strain_at_peak", c[peak].eps_a);
  r.emplace_back("peak_stress_ratio", c[peak_ratio].q / c[peak_ratio].p);
  r.emplace_back("dilatancy_ratio_at_peak", dilatancy_at(c, peak, span));
  r.emplace_back("max_dilatancy_ratio", max_dilatancy);
  // The critical state: the means over the last fifth of the shearing.
  const double from = (1 - kCriticalWindow) * c.back().eps_a;
  double q = 0, p = 0, n = 0;
  for (const auto& x : c)
    if (x.eps_a >= from) {
      q += x.q;
      p += x.p;
      ++n;
    }
  r.emplace_back("critical_deviator_stress", q / n);
  r.emplace_back("critical_mean_stress", p / n);
  r.emplace_back("critical_stress_ratio", p > 0 ? q / p : 0.0);
  r.emplace_back("final_axial_strain", c.back().eps_a);
  r.emplace_back("final_volumetric_strain", c.back().eps_v);
  // A constant-volume test stands for an undrained one: the fall of the radial stress is the
  // pore pressure a saturated specimen would have built.
  if (t.constant_volume())
    r.emplace_back("final_excess_pore_stress", t.confining_stress - c.back().sigma_r);
  return r;
}

class Triaxial final : public Protocol {
 public:
  void add_walls(const io::Scenario& s, world::World& w,
                 std::vector<ScenarioIssue>& issues) const override {
    const auto& t = config(s);
    for (const auto& wall : w.walls)
      if (wall.name == "top" || wall.name == "bottom" || wall.name == "membrane")
        issues.push_back({s.lab.where, "lab",
                          fmt::format("the triaxial test adds a wall named \"{}\", which the "
                                      "file defines too; rename the file's wall",
                                      wall.name)});
    const Extent e = extent(w.particles);
    // No grains yet: `fragdem check` builds no bonded specimen (its genesis is a simulation);
    // the reader has checked that the file generates one.
    if (e.radius <= 0) return;
    const int source = t.platen_material.empty()
                           ? (w.particles.size() ? w.particles.material[0] : 0)
                           : w.material_index(t.platen_material);
    if (source < 0) return;  // reported by the reader
    world::Material walls_material = w.materials[static_cast<std::size_t>(source)];
    walls_material.name = kWallMaterial;
    const int grains = static_cast<int>(w.materials.size());
    w.materials.push_back(walls_material);
    for (int m = 0; m < grains; ++m) {
      world::InteractionOverride o;
      o.material_a = m;
      o.material_b = grains;
      o.friction = t.wall_friction;
      w.overrides.push_back(o);
    }
    const double h = e.zmax - e.zmin;
    const double axial_pace = t.strain_rate * h, radial_pace = t.strain_rate * e.radius;
    auto platen = [&](const char* name, double z, double nz) {
      world::Wall d;
      d.name = name;
      d.shape = world::WallShape::kPlane;
      d.point = d.start_point = Vec3(e.cx, e.cy, z);
      d.normal = Vec3(0, 0, nz);
      d.material = grains;
      confine(d, t.confining_stress, kPi * e.radius * e.radius, axial_pace);
      w.walls.push_back(d);
    };
    platen("bottom", e.zmin, 1.0);
    platen("top", e.zmax, -1.0);
    world::Wall m;
    m.name = "membrane";
    m.shape = world::WallShape::kCylinder;
    m.point = m.start_point = Vec3(e.cx, e.cy, e.zmin - 0.5 * h);  // reaches past the platens
    m.normal = Vec3::UnitZ();
    m.radius = e.radius;
    m.height = 2 * h;
    m.material = grains;
    confine(m, t.confining_stress, 2 * kPi * e.radius * h, radial_pace);
    w.walls.push_back(m);
  }

  std::vector<io::StageConfig> stages(const io::Scenario& s,
                                      const world::World& /*w*/) const override {
    const auto& t = config(s);
    const SourcePosition at = s.lab.where;
    io::StageConfig consolidate;
    consolidate.name = "consolidate";
    consolidate.where = at;
    consolidate.until.kind = io::StopKind::kEquilibrium;
    consolidate.until.value = t.consolidation_ratio;
    consolidate.until.servo_tolerance = t.consolidation_tolerance;
    io::StageConfig shear;
    shear.name = "shear";
    shear.where = at;
    // A friction lowered while consolidating (a denser specimen) is restored for the shearing.
    if (t.consolidation_friction)
      for (const auto& m : s.materials) {
        const std::string key = "material." + m.name + ".friction";
        consolidate.set.push_back({key, io::SetValue(*t.consolidation_friction), at});
        shear.set.push_back({key, io::SetValue(m.friction), at});
      }
    shear.set.push_back({kStartShearing, io::SetValue(t.strain_rate), at});
    if (t.constant_volume()) shear.set.push_back({kHoldVolume, io::SetValue(true), at});
    shear.until.kind = io::StopKind::kAxialStrain;
    shear.until.value = t.axial_strain;
    shear.until.wall = "top";
    shear.until.base_wall = "bottom";
    return {consolidate, shear};
  }

  // The shearing starts from the consolidated specimen: its height and radius become the
  // strains' reference, the platens approach, and the membrane keeps sigma_3 (drained) or
  // follows the volume (constant_volume, after_step).
  bool apply_action(const io::SetAction& a, world::World& w, engine::Engine& /*e*/) const override {
    const auto k = walls_of(w);
    if (a.key == kHoldVolume) {
      k.membrane->servo_active = false;
      follow_volume(k);
      return true;
    }
    if (a.key != kStartShearing) return false;
    k.top->start_point = k.top->point;
    k.bottom->start_point = k.bottom->point;
    k.membrane->start_radius = k.membrane->radius;
    const double rate = std::get<double>(a.value);
    const double speed = 0.5 * rate * (k.top->point.z() - k.bottom->point.z());
    for (auto* platen : {k.top, k.bottom}) {
      platen->servo_active = false;
      platen->velocity = speed * platen->normal;
    }
    return true;
  }

  void after_step(StepView& v) const override {
    update_areas(v.world);
    const auto k = walls_of(v.world);
    if (k.membrane->start_radius <= 0) return;  // consolidating
    if (!k.membrane->servo_active) return follow_volume(k);
    const double sigma3 = config(v.scenario).confining_stress;
    *k.membrane->servo_target_stress += kMembraneIntegral * (sigma3 - measure(v.world).sigma_r);
  }

  std::vector<std::string> history_columns(const io::Scenario& /*s*/) const override {
    return {"lab.axial_stress", "lab.radial_stress",     "lab.deviator_stress", "lab.mean_stress",
            "lab.axial_strain", "lab.volumetric_strain", "lab.porosity"};
  }
  void history_values(const io::Scenario& /*s*/, const world::World& w, const engine::Engine& /*e*/,
                      std::vector<double>& out) const override {
    const auto m = measure(w);
    out.insert(out.end(), {m.sigma_a, m.sigma_r, m.q, m.p, m.eps_a, m.eps_v, m.porosity});
  }
  // Also so far, for a run stopped while shearing.
  Results report(const io::Scenario& s, const world::World& /*w*/,
                 const FragmentationMonitor& /*loading*/, RunFiles& files,
                 bool /*complete*/) const override {
    files.flush_history();
    return shear_results(config(s),
                         shear_curve((std::filesystem::path(files.dir) / "history.csv").string()));
  }
};

}  // namespace

const Protocol& triaxial_protocol() {
  static const Triaxial p;
  return p;
}

}  // namespace fragdem::lab
