#include "fragdem/lab/protocols/oedometer_lab.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "fragdem/measure/fragments.hpp"
#include "fragdem/measure/particle_shape.hpp"

namespace fragdem::lab {

namespace {

double cell_radius(const io::Scenario& s) {
  return 0.5 * s.lab.as<io::OedometerTest>()->cell_diameter;
}

// Highest grain top [m].
double top_of_grains(const world::World& w) {
  double z = -std::numeric_limits<double>::max();
  const auto& p = w.particles;
  for (std::size_t i = 0; i < p.size(); ++i) z = std::max(z, p.x[i].z() + p.radius[i]);
  return p.size() > 0 ? z : 0.0;
}

double platen_gap(const world::World& w) {
  const auto& top = w.walls[static_cast<std::size_t>(w.wall_index("top"))];
  const auto& bottom = w.walls[static_cast<std::size_t>(w.wall_index("bottom"))];
  return top.point.z() - bottom.point.z();
}

}  // namespace

bool is_oedometer(const io::Scenario& s) { return s.lab.as<io::OedometerTest>() != nullptr; }

void add_oedometer_walls(const io::Scenario& s, world::World& w,
                         std::vector<ScenarioIssue>& issues) {
  if (!is_oedometer(s)) return;
  const auto& lab = *s.lab.as<io::OedometerTest>();
  for (const auto& wall : w.walls)
    if (wall.name == "top" || wall.name == "bottom" || wall.name == "cell")
      issues.push_back(
          {s.lab.where, "lab",
           fmt::format("the oedometer preset adds a wall named \"{}\", which the file defines too; "
                       "rename the file's wall",
                       wall.name)});
  const double R = cell_radius(s), H = lab.cell_height;
  const auto& p = w.particles;
  std::size_t outside = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double rho = std::hypot(p.x[i].x(), p.x[i].y());
    if (rho + p.radius[i] > R * (1 + 1e-9) || p.x[i].z() - p.radius[i] < -1e-9 * H ||
        p.x[i].z() + p.radius[i] > H * (1 + 1e-9))
      ++outside;
  }
  if (outside > 0)
    issues.push_back(
        {s.lab.where, "lab.cell_diameter",
         fmt::format(
             "{} of {} particles are not inside the cell (a cylinder of diameter {} m and "
             "height {} m standing on z = 0 around the z axis); place the grains inside it, "
             "e.g. with a random_fill generator of the same cylinder",
             outside, p.size(), lab.cell_diameter, H)});
  const int mat = w.material_index(lab.cell_material);
  if (mat < 0) return;  // reported by the reader
  if (lab.wall_friction)
    for (int m = 0; m < static_cast<int>(w.materials.size()); ++m)
      if (m != mat) {
        world::InteractionOverride o;
        o.material_a = m;
        o.material_b = mat;
        o.friction = *lab.wall_friction;
        w.overrides.push_back(o);
      }
  world::Wall cell;
  cell.name = "cell";
  cell.shape = world::WallShape::kCylinder;
  cell.point = cell.start_point = Vec3::Zero();
  cell.normal = Vec3::UnitZ();
  cell.radius = R;
  cell.height = H;
  cell.material = mat;
  w.walls.push_back(cell);
  auto plane = [&](const char* name, double z, double nz) {
    world::Wall d;
    d.name = name;
    d.shape = world::WallShape::kPlane;
    d.point = d.start_point = Vec3(0, 0, z);
    d.normal = Vec3(0, 0, nz);
    d.material = mat;
    w.walls.push_back(d);
  };
  plane("bottom", 0.0, 1.0);
  plane("top", H, -1.0);
}

std::vector<io::StageConfig> oedometer_stages(const io::Scenario& s, const world::World& w) {
  std::vector<io::StageConfig> out;
  if (!is_oedometer(s)) return out;
  const auto& lab = *s.lab.as<io::OedometerTest>();
  const SourcePosition at = s.lab.where;
  io::StageConfig deposit;
  deposit.name = "deposit";
  deposit.where = at;
  if (w.gravity.squaredNorm() == 0)
    deposit.set.push_back({"run.gravity", io::SetValue(Vec3(0, 0, -9.81)), at});
  deposit.until.kind = io::StopKind::kEquilibrium;
  deposit.until.value = lab.deposit_ratio;
  // A lower friction while the grains settle packs them denser, as a DEM user controls the
  // initial porosity (the seed's 44-45 %); the friction of the test is restored after it.
  std::vector<io::SetAction> restore;
  if (lab.deposit_friction)
    for (const auto& m : s.materials) {
      if (m.name == lab.cell_material) continue;
      deposit.set.push_back(
          {"material." + m.name + ".friction", io::SetValue(*lab.deposit_friction), at});
      restore.push_back({"material." + m.name + ".friction", io::SetValue(m.friction), at});
    }
  out.push_back(deposit);
  if (lab.sample_height) {
    io::StageConfig trim;
    trim.name = "trim";
    trim.where = at;
    trim.set.push_back({"lab.trim_above", io::SetValue(*lab.sample_height), at});
    trim.until.kind = io::StopKind::kSteps;
    trim.until.value = 1;
    out.push_back(trim);
  }
  io::StageConfig place;
  place.name = "place platen";
  place.where = at;
  place.set.push_back({"lab.place_top_platen", io::SetValue(true), at});
  place.set.insert(place.set.end(), restore.begin(), restore.end());
  place.until.kind = io::StopKind::kSteps;
  place.until.value = 1;
  out.push_back(place);
  io::StageConfig compress;
  compress.name = kCompressStage;
  compress.where = at;
  compress.set.push_back({"wall.top.velocity", io::SetValue(Vec3(0, 0, -lab.platen_velocity)), at});
  if (lab.compress_dt) compress.set.push_back({"run.dt", io::SetValue(*lab.compress_dt), at});
  compress.until.kind = io::StopKind::kAxialStrain;
  compress.until.value = lab.axial_strain;
  compress.until.wall = "top";
  compress.until.base_wall = "bottom";
  out.push_back(compress);
  return out;
}

bool apply_oedometer_action(const io::SetAction& a, world::World& w, engine::Engine& engine) {
  if (a.key == "lab.trim_above") {
    const double h = std::get<double>(a.value);
    // Removing grains changes the particle set: the Engine books their energy (ledger term
    // `replacement`) and rebuilds its lists.
    engine.change_particles([&](world::World& world) {
      auto& p = world.particles;
      std::vector<std::uint8_t> flag(p.size(), 0);
      for (std::size_t i = 0; i < p.size(); ++i) flag[i] = p.x[i].z() > h;
      if (!world.bonds.empty()) {
        std::vector<std::uint8_t> bond_flag(world.bonds.size(), 0);
        for (std::size_t k = 0; k < world.bonds.size(); ++k)
          bond_flag[k] =
              flag[p.slot_of(world.bonds.id_a[k])] || flag[p.slot_of(world.bonds.id_b[k])];
        world.bonds.remove(bond_flag);
      }
      p.remove(flag);
      world.bonds.refresh_slots(p);
    });
    return true;
  }
  if (a.key == "lab.place_top_platen") {
    auto& top = w.walls[static_cast<std::size_t>(w.wall_index("top"))];
    top.point = top.start_point = Vec3(0, 0, top_of_grains(w));
    top.velocity.setZero();
    // The lists were built with the platen far away: rebuild them with it in place.
    engine.change_particles([](world::World&) {});
    return true;
  }
  return false;
}

std::vector<std::string> oedometer_history_columns() {
  return {"oedometer.axial_stress_top", "oedometer.axial_stress_bottom", "oedometer.radial_stress",
          "oedometer.axial_strain",     "oedometer.void_ratio",          "oedometer.coordination"};
}

double oedometer_axial_strain(const world::World& w) {
  const auto& top = w.walls[static_cast<std::size_t>(w.wall_index("top"))];
  const auto& bottom = w.walls[static_cast<std::size_t>(w.wall_index("bottom"))];
  const double h0 = top.start_point.z() - bottom.start_point.z();
  return h0 > 0 ? (h0 - platen_gap(w)) / h0 : 0.0;
}

void oedometer_history_values(const io::Scenario& s, const world::World& w, const engine::Engine& e,
                              std::vector<double>& out) {
  const double R = cell_radius(s);
  const double area = std::numbers::pi * R * R;
  const double h = platen_gap(w);
  const auto& top = w.walls[static_cast<std::size_t>(w.wall_index("top"))];
  const auto& bottom = w.walls[static_cast<std::size_t>(w.wall_index("bottom"))];
  const auto& cell = w.walls[static_cast<std::size_t>(w.wall_index("cell"))];
  out.push_back(-top.force.dot(top.normal) / area);  // particles push the platen against its normal
  out.push_back(-bottom.force.dot(bottom.normal) / area);
  out.push_back(h > 0 ? cell.normal_force_sum / (2 * std::numbers::pi * R * h) : 0.0);
  out.push_back(oedometer_axial_strain(w));
  double solid = 0;
  const auto& p = w.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    solid += 4.0 / 3.0 * std::numbers::pi * std::pow(p.radius[i], 3);
  out.push_back(solid > 0 ? (area * h - solid) / solid : 0.0);
  // Touching sphere pairs of the neighbour list.
  const auto& pl = e.neighbors().pairs;
  std::size_t contacts = 0;
  for (std::size_t i = 0; i + 1 < pl.offset.size(); ++i)
    for (std::uint32_t k = pl.offset[i]; k < pl.offset[i + 1]; ++k) {
      const std::uint32_t j = pl.partner[k];
      const double rs = p.radius[i] + p.radius[j];
      contacts += (p.x[j] - p.x[i]).squaredNorm() < rs * rs;
    }
  out.push_back(p.size() > 0 ? 2.0 * static_cast<double>(contacts) / static_cast<double>(p.size())
                             : 0.0);
}

std::vector<std::pair<std::string, double>> oedometer_results(const io::Scenario& s,
                                                              const world::World& w,
                                                              const engine::Engine& e) {
  std::vector<double> v;
  oedometer_history_values(s, w, e, v);
  const auto names = oedometer_history_columns();
  std::vector<std::pair<std::string, double>> r;
  for (std::size_t k = 0; k < names.size(); ++k)
    r.emplace_back(names[k].substr(std::string("oedometer.").size()), v[k]);
  r.emplace_back("sample_height", platen_gap(w));
  return r;
}

std::string assembly_psd_csv(const world::World& w) {
  const auto& p = w.particles;
  const auto f = measure::find_fragments(p.x, p.radius, p.mass, w.bonds.slot_a, w.bonds.slot_b);
  std::vector<std::vector<std::uint32_t>> members(f.fragments.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    if (f.label_of[i] >= 0)
      members[static_cast<std::size_t>(f.label_of[i])].push_back(static_cast<std::uint32_t>(i));
  std::string s =
      "label,balls,mass,equivalent_diameter,ellipsoid_intermediate_diameter,generation\n";
  std::vector<Vec3> c;
  std::vector<double> r;
  for (std::size_t k = 0; k < f.fragments.size(); ++k) {
    c.clear();
    r.clear();
    int generation = std::numeric_limits<int>::max();
    for (auto i : members[k]) {
      c.push_back(p.x[i]);
      r.push_back(p.radius[i]);
      generation = std::min(generation, p.generation[i]);
    }
    const auto e = measure::equivalent_ellipsoid(c, r);
    const auto& fr = f.fragments[k];
    s += fmt::format("{},{},{},{},{},{}\n", fr.label, fr.balls, fr.mass, fr.equivalent_diameter,
                     e.intermediate_diameter(), generation);
  }
  return s;
}

}  // namespace fragdem::lab
