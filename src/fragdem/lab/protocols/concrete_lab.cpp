#include "fragdem/lab/protocols/concrete_lab.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>

#include "fragdem/io/crack_vtk.hpp"
#include "fragdem/lab/concrete_aggregates.hpp"
#include "fragdem/lab/protocols/platen_stage.hpp"

namespace fragdem::lab {

namespace {

bool brazilian(const io::Scenario& s) { return s.lab.as<io::BrazilianTest>() != nullptr; }

// The loaded length: the disc's diameter (loaded across it; between its flats' planes), the
// cylinder's height.
double loaded_length(const io::Scenario& s, const io::BondedSpecimenGenerator& g) {
  if (!brazilian(s)) return g.length;
  return g.flat_angle > 0 ? 2.0 * flat_distance(g) : g.diameter;
}

// Seed eqs. 6.1 and 6.2: the stress a platen force stands for.  A flattened disc keeps eq. 6.1,
// as the ISRM jaws' contact of about 10 deg does (ISRM 1978); the flats only spread the load.
double stress_of(const io::Scenario& s, const io::BondedSpecimenGenerator& g, double force) {
  if (brazilian(s)) return 2.0 * force / (std::numbers::pi * g.diameter * g.length);
  return force / (0.25 * std::numbers::pi * g.diameter * g.diameter);
}

// Least-squares slope through the points (no intercept forced: the curve may start with a
// seating offset).
double slope(const std::vector<LoadPoint>& pts) {
  if (pts.size() < 3) return 0.0;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& p : pts)
    sx += p.strain, sy += p.stress, sxx += p.strain * p.strain, sxy += p.strain * p.stress;
  const double n = static_cast<double>(pts.size());
  const double den = n * sxx - sx * sx;
  return den > 0 ? (n * sxy - sx * sy) / den : 0.0;
}

}  // namespace

bool is_concrete_test(const io::Scenario& s) { return s.lab.as<io::ConcreteTest>() != nullptr; }

const io::BondedSpecimenGenerator* concrete_specimen(const io::Scenario& s) {
  for (const auto& g : s.generators)
    if (const auto* b = std::get_if<io::BondedSpecimenGenerator>(&g)) return b;
  return nullptr;
}

void add_concrete_walls(const io::Scenario& s, world::World& w,
                        std::vector<ScenarioIssue>& issues) {
  const auto* g = concrete_specimen(s);
  if (!g) return;  // reported by the reader
  const auto& lab = *s.lab.as<io::ConcreteTest>();
  // The specimen's balls: mortar, and in concrete the aggregates' own material.
  std::vector<int> spec_mats{w.material_index(g->material)};
  if (const int a = aggregate_material(*g, w); a != spec_mats[0]) spec_mats.push_back(a);
  auto of_specimen = [&](int m) {
    return std::find(spec_mats.begin(), spec_mats.end(), m) != spec_mats.end();
  };
  const int mat =
      lab.platen_material.empty() ? spec_mats[0] : w.material_index(lab.platen_material);
  if (lab.wall_friction) {
    if (of_specimen(mat)) {
      issues.push_back(
          {s.lab.where, "lab.wall_friction",
           "wall_friction needs a platen_material of its own (the specimen's material would change "
           "the friction between its balls too)"});
    } else {
      for (const int m : spec_mats) {
        world::InteractionOverride o;
        o.material_a = m;
        o.material_b = mat;
        o.friction = *lab.wall_friction;
        w.overrides.push_back(o);
      }
    }
  }
  // The platens touch the extreme balls of the specimen along z (an aggregate's ball too: a
  // platen placed by the mortar's alone would start inside the aggregates that stand out).
  double lo = std::numeric_limits<double>::max(), hi = -lo;
  const auto& p = w.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (of_specimen(p.material[i])) {
      lo = std::min(lo, p.x[i].z() - p.radius[i]);
      hi = std::max(hi, p.x[i].z() + p.radius[i]);
    }
  if (lo > hi) {  // not made (`fragdem check`): the nominal faces
    const double half = 0.5 * (brazilian(s) ? g->diameter : g->length);
    lo = g->center.z() - half;
    hi = g->center.z() + half;
  }
  auto plane = [&](const char* name, double z, double nz) {
    world::Wall wall;
    wall.name = name;
    wall.shape = world::WallShape::kPlane;
    wall.point = wall.start_point = Vec3(g->center.x(), g->center.y(), z);
    wall.normal = Vec3(0, 0, nz);
    wall.material = mat;
    w.walls.push_back(wall);
  };
  plane("bottom", lo, 1.0);
  plane("top", hi, -1.0);
}

std::vector<io::StageConfig> concrete_stages(const io::Scenario& s, const world::World& /*w*/) {
  std::vector<io::StageConfig> out;
  const auto* g = concrete_specimen(s);
  if (!g) return out;
  const auto& lab = *s.lab.as<io::ConcreteTest>();
  const SourcePosition at = s.lab.where;
  if (lab.settle_steps > 0) {
    io::StageConfig st;
    st.name = "settle";
    st.where = at;
    st.until.kind = io::StopKind::kSteps;
    st.until.value = lab.settle_steps;
    out.push_back(st);
  }
  // The cut freed the outer balls of the bonds that held them: the specimen relaxes before the
  // platens move (seed sec. 6.3.2: "we relax the material").
  io::StageConfig relax;
  relax.name = "relax";
  relax.where = at;
  relax.until.kind = io::StopKind::kEquilibrium;
  relax.until.value = g->relax_ratio;
  out.push_back(relax);
  io::StageConfig load;
  load.name = "load";
  load.where = at;
  load_until_fragmentation(load, lab, lab, at);
  // A bonded specimen fails by breaking bonds: a drop of the load while all bonds hold is the
  // platens seating or the specimen shifting between them (a 40 mm disc of 1 mm balls, loaded
  // at 0.01 m/s on its rough rim, tipped over at 117 N with no bond broken).
  load.until.min_breaks = 1;
  load.until.split = 0;  // counting fragments of 10^5 balls every 50 steps costs more than the test
  load.until.then = lab.post_peak_displacement.value_or(0.0);
  load.until.max_displacement = lab.max_displacement.value_or(0.02 * loaded_length(s, *g));
  out.push_back(load);
  return out;
}

std::vector<std::string> concrete_history_columns() {
  return {"lab.platen_force", "lab.platen_displacement", "lab.strain", "lab.stress",
          "lab.broken_bonds"};
}

void concrete_history_values(const io::Scenario& s, const world::World& w,
                             std::vector<double>& out) {
  const auto* g = concrete_specimen(s);
  const int a = w.wall_index("top"), b = w.wall_index("bottom");
  const double f = loading_force(w, a, b), u = wall_approach(w, a, b);
  out.push_back(f);
  out.push_back(u);
  out.push_back(g ? u / loaded_length(s, *g) : 0.0);
  out.push_back(g ? stress_of(s, *g, f) : 0.0);
  out.push_back(static_cast<double>(w.bond_breaks.size()));
}

ConcreteResults concrete_results(const io::Scenario& s, const world::World& w,
                                 const FragmentationMonitor& m, const std::vector<LoadPoint>& curve,
                                 const std::string& out) {
  ConcreteResults r;
  const auto* g = concrete_specimen(s);
  if (!g) return r;
  auto add = [&](std::string name, double v) { r.values.emplace_back(std::move(name), v); };
  const double length = loaded_length(s, *g);
  const double peak = m.peak_force;
  const double strength = stress_of(s, *g, peak);
  add("peak_force", peak);
  add(brazilian(s) ? "tensile_strength" : "compressive_strength", strength);
  add("strength", strength);
  add("strain_at_peak", m.peak_displacement / length);
  add("displacement_at_peak", m.peak_displacement);
  add("failed", m.fragmented ? 1.0 : 0.0);
  // The pre-peak part of the curve, and the modulus from its 10-50 % segment.
  std::size_t peak_index = 0;
  for (std::size_t k = 0; k < curve.size(); ++k)
    if (curve[k].force > curve[peak_index].force) peak_index = k;
  std::vector<LoadPoint> linear;
  for (std::size_t k = 0; k <= peak_index && k < curve.size(); ++k)
    if (curve[k].force >= 0.1 * peak && curve[k].force <= 0.5 * peak) linear.push_back(curve[k]);
  add(brazilian(s) ? "apparent_modulus" : "young_modulus", slope(linear));
  add("modulus_points", static_cast<double>(linear.size()));
  std::size_t tensile = 0;
  for (const auto& b : w.bond_breaks) tensile += b.tensile;
  add("bonds_initial", static_cast<double>(w.bonds.size() + w.bond_breaks.size()));
  add("bonds_broken", static_cast<double>(w.bond_breaks.size()));
  add("bonds_broken_tensile", static_cast<double>(tensile));
  add("bonds_broken_shear", static_cast<double>(w.bond_breaks.size() - tensile));
  // By bond type: in concrete, where the cracks run (mortar, aggregate, interface).
  if (s.bond_types.size() > 1)
    for (std::size_t t = 0; t < s.bond_types.size(); ++t) {
      std::size_t n = 0;
      for (const auto& b : w.bond_breaks) n += b.type == static_cast<int>(t);
      add("bonds_broken_" + s.bond_types[t].name, static_cast<double>(n));
    }

  // Crack maps at the first pre-peak moments the load reached 50, 90 and 100 % of the peak.
  auto first_time_at = [&](double fraction) {
    for (std::size_t k = 0; k <= peak_index && k < curve.size(); ++k)
      if (curve[k].force >= fraction * peak) return curve[k].time;
    return curve.empty() ? 0.0 : curve[peak_index].time;
  };
  const double mid = g->center.z();
  std::filesystem::create_directories(std::filesystem::path(out) / "cracks");
  const std::pair<const char*, double> stages[] = {{"50", first_time_at(0.5)},
                                                   {"90", first_time_at(0.9)},
                                                   {"100", first_time_at(1.0)},
                                                   {"end", std::numeric_limits<double>::max()}};
  for (const auto& [name, time] : stages) {
    ConcreteResults::CrackMap map;
    map.name = name;
    map.time = std::min(time, w.time);
    std::vector<world::BondBreak> upto;
    for (const auto& b : w.bond_breaks) {
      if (b.time > time) continue;
      upto.push_back(b);
      const double dz = std::abs(b.position.z() - mid);
      map.near_platens += dz > length / 3.0;
      map.central_third += dz < length / 6.0;
      map.tensile += b.tensile;
    }
    map.count = upto.size();
    map.shear = map.count - map.tensile;
    io::write_crack_points_vtk(
        (std::filesystem::path(out) / "cracks" / (std::string("cracks_") + name + ".vtk")).string(),
        upto);
    const std::string p = std::string("cracks_") + name + "_";
    add(p + "time", map.time);
    add(p + "count", static_cast<double>(map.count));
    add(p + "near_platens", static_cast<double>(map.near_platens));
    add(p + "central_third", static_cast<double>(map.central_third));
    add(p + "tensile", static_cast<double>(map.tensile));
    r.maps.push_back(map);
  }
  return r;
}

}  // namespace fragdem::lab
