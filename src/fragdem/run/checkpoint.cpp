#include "fragdem/run/checkpoint.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "fragdem/contact/contact_model.hpp"
#include "fragdem/core/digest.hpp"
#include "fragdem/run/binary_stream.hpp"

namespace fragdem::run {

namespace fs = std::filesystem;
static constexpr std::uint64_t kMagic = 0x4652414744454d31ULL;  // "FRAGDEM1"
static constexpr std::uint32_t kVersion = 11;  // 2: bonds and the break log; 3: grain replacement;
                                               // 4: scaled_mass_ratio in the diagnostics
                                               // 5: ledger terms, bond break areas
                                               // 6: softening bonds (model, damage, openings)
                                               // 7: softening bonds: a damage per mode
                                               // 8: material densities, specimen reports
                                               // 9: softening bonds: contact_shear per bond
                                               // 10: material parameters by key, contact
                                               //     history of the model's size
                                               // 11: wall radii (a cylinder's servo), wall
                                               //     contact stiffness (the servo's gain)

static void write_particles(BinaryWriter& w, const world::ParticleStore& p) {
  w.pod<std::uint32_t>(p.next_id());
  w.vec(p.id);
  w.vec(p.x);
  w.vec(p.v);
  w.vec(p.w);
  w.vec(p.f);
  w.vec(p.torque);
  w.vec(p.f_contact);
  w.vec(p.radius);
  w.vec(p.mass);
  w.vec(p.inv_mass);
  w.vec(p.inv_inertia);
  w.vec(p.material);
  w.vec(p.fixed);
  w.vec(p.cluster);
  w.vec(p.generation);
}

static void read_particles(BinaryReader& r, world::ParticleStore& p) {
  const auto next_id = r.pod<std::uint32_t>();
  r.vec(p.id);
  r.vec(p.x);
  r.vec(p.v);
  r.vec(p.w);
  r.vec(p.f);
  r.vec(p.torque);
  r.vec(p.f_contact);
  r.vec(p.radius);
  r.vec(p.mass);
  r.vec(p.inv_mass);
  r.vec(p.inv_inertia);
  r.vec(p.material);
  r.vec(p.fixed);
  r.vec(p.cluster);
  r.vec(p.generation);
  // The scenario's particles come first; replacement breakage only adds ids after them.
  if (next_id < p.next_id())
    throw std::runtime_error("checkpoint does not match the scenario (particle ids)");
  for (auto id : p.id)
    if (id >= next_id)
      throw std::runtime_error("checkpoint is damaged (particle id beyond the id count)");
  p.restore_slot_map(next_id);
}

// The bond store's columns by name (world/bond_store.hpp lists them once).
static void write_bonds(BinaryWriter& w, const world::World& world) {
  const auto& b = world.bonds;
  w.pod(b.model);
  std::uint64_t n = 0;
  b.for_each_column([&n](const char*, const auto&) { ++n; });
  w.pod(n);
  b.for_each_column([&w](const char* name, const auto& column) {
    w.str(name);
    w.vec(column);
  });
  w.vec(world.bond_breaks);
}

static void read_bonds(BinaryReader& r, world::World& world) {
  auto& b = world.bonds;
  b.model = r.pod<world::BondModel>();
  const auto n = r.pod<std::uint64_t>();
  for (std::uint64_t k = 0; k < n; ++k) {
    const std::string name = r.str();
    bool found = false;
    b.for_each_column([&](const char* column_name, auto& column) {
      if (!found && name == column_name) {
        r.vec(column);
        found = true;
      }
    });
    if (!found) throw std::runtime_error("checkpoint has a bond column this build lacks: " + name);
  }
  r.vec(world.bond_breaks);
}

static void write_walls(BinaryWriter& w, const std::vector<world::Wall>& walls) {
  w.pod<std::uint64_t>(walls.size());
  for (const auto& wall : walls) {
    w.pod(wall.point);
    w.pod(wall.normal);
    w.pod(wall.velocity);
    w.pod(wall.radius);
    w.pod(wall.radial_velocity);
    w.pod(wall.start_radius);
    w.pod(wall.start_point);
    w.pod(wall.force);
    w.pod(wall.torque);
    w.pod(wall.normal_force_sum);
    w.pod(wall.normal_stiffness_sum);
    w.pod<std::uint8_t>(wall.servo ? 1 : 0);
    if (wall.servo) w.pod(*wall.servo);
    w.pod<std::uint8_t>(wall.servo_target_stress ? 1 : 0);
    w.pod(wall.servo_target_stress.value_or(0.0));
    w.pod(wall.servo_area);
    w.pod<std::uint8_t>(wall.servo_active ? 1 : 0);
  }
}

static void read_walls(BinaryReader& r, std::vector<world::Wall>& walls) {
  if (r.pod<std::uint64_t>() != walls.size())
    throw std::runtime_error("checkpoint does not match the scenario (walls)");
  for (auto& wall : walls) {
    wall.point = r.pod<Vec3>();
    wall.normal = r.pod<Vec3>();
    wall.velocity = r.pod<Vec3>();
    wall.radius = r.pod<double>();
    wall.radial_velocity = r.pod<double>();
    wall.start_radius = r.pod<double>();
    wall.start_point = r.pod<Vec3>();
    wall.force = r.pod<Vec3>();
    wall.torque = r.pod<Vec3>();
    wall.normal_force_sum = r.pod<double>();
    wall.normal_stiffness_sum = r.pod<double>();
    if (r.pod<std::uint8_t>())
      wall.servo = r.pod<world::WallServo>();
    else
      wall.servo.reset();
    const bool has_stress = r.pod<std::uint8_t>();
    const double stress = r.pod<double>();
    if (has_stress)
      wall.servo_target_stress = stress;
    else
      wall.servo_target_stress.reset();
    wall.servo_area = r.pod<double>();
    wall.servo_active = r.pod<std::uint8_t>() != 0;
  }
}

static void write_specimen_reports(BinaryWriter& w,
                                   const std::vector<lab::SpecimenReport>& reports) {
  w.pod<std::uint64_t>(reports.size());
  for (const auto& r : reports) {
    w.pod<std::uint64_t>(r.values.size());
    for (const auto& [name, value] : r.values) {
      w.str(name);
      w.pod(value);
    }
  }
}

static std::vector<lab::SpecimenReport> read_specimen_reports(BinaryReader& r) {
  const auto count = r.pod<std::uint64_t>();
  if (count > (1u << 16)) throw std::runtime_error("checkpoint is corrupt (specimen count)");
  std::vector<lab::SpecimenReport> reports(count);
  for (auto& report : reports) {
    const auto n = r.pod<std::uint64_t>();
    if (n > (1u << 16)) throw std::runtime_error("checkpoint is corrupt (specimen report size)");
    report.values.resize(n);
    for (auto& [name, value] : report.values) {
      name = r.str();
      value = r.pod<double>();
    }
  }
  return reports;
}

std::string text_checksum(const std::string& text) { return digest_hex(text); }

namespace {

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::trunc | std::ios::binary);
  out << text;
  out.flush();
  if (!out) throw std::runtime_error("cannot write checkpoint file " + path.string());
}

bool complete(const fs::path& cdir) {
  return fs::exists(cdir / "state.bin") && fs::exists(cdir / "meta.json") &&
         fs::exists(cdir / "scenario.toml");
}

// The checkpoint to read: checkpoint/, or the kept previous one when a kill came between the
// two renames of the swap.
fs::path readable_checkpoint(const std::string& dir) {
  const fs::path cdir = fs::path(dir) / "checkpoint";
  if (complete(cdir)) return cdir;
  if (complete(fs::path(dir) / "checkpoint.old")) return fs::path(dir) / "checkpoint.old";
  return cdir;
}

}  // namespace

void write_checkpoint(const std::string& dir, const world::World& world, engine::Engine& engine,
                      const DriverState& d, const CheckpointMeta& meta,
                      const std::string& scenario_text) {
  const fs::path cdir = fs::path(dir) / "checkpoint.new";
  fs::remove_all(cdir);
  fs::create_directories(cdir);
  const fs::path tmp = cdir / "state.bin.tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    BinaryWriter w(out);
    w.pod(kMagic);
    w.pod(kVersion);
    write_particles(w, world.particles);
    write_walls(w, world.walls);
    write_bonds(w, world);
    w.pod<std::uint64_t>(world.materials.size());
    // Every declared parameter by key: `set` actions may have changed some, and a bonded
    // specimen's genesis sets the density from its porosity (seed eq. 6.8).
    const auto params = contact::material_params();
    w.pod<std::uint64_t>(params.size());
    for (const auto& p : params) w.str(std::string(p.key));
    for (const auto& m : world.materials)
      for (const auto& p : params) w.pod(m.*p.field);
    w.pod(world.gravity);
    w.pod(world.time);
    w.pod(world.step);
    const auto s = engine.state();
    w.pod(s.dt);
    w.pod<std::uint8_t>(s.dt_set ? 1 : 0);
    w.pod(s.ledger);
    w.pod(s.diagnostics);
    w.pod(s.domain_lo);
    w.pod(s.domain_hi);
    w.vec(s.scaled_inv_mass);
    w.vec(s.scaled_inv_inertia);
    auto& list = engine.neighbors_mutable();
    w.pod(list.skin);
    w.pod(list.builds);
    w.vec(list.pairs.offset);
    w.vec(list.pairs.partner);
    // The contact history, as many doubles per contact as the contact model declares.
    w.pod<std::uint64_t>(list.history_stride());
    w.vec(list.pairs.history.values);
    w.vec(list.wall_pairs.particle);
    w.vec(list.wall_pairs.wall);
    w.vec(list.wall_pairs.history.values);
    w.vec(list.built_positions());
    w.vec(list.built_wall_points());
    w.vec(list.built_wall_radii());
    w.pod(d.stage);
    w.pod(d.origin.step);
    w.pod(d.origin.time);
    w.vec(d.origin.wall_points);
    w.pod(d.origin.gap);
    w.pod(d.history_rows);
    w.pod(d.snapshots);
    w.pod(d.next_snapshot_time);
    w.vec(d.snapshot_times);
    w.vec(d.stage_wall_seconds);
    w.vec(d.stage_steps);
    w.pod(d.wall_seconds);
    w.pod(d.origin.bonds_broken);
    w.pod(d.origin.monitor);
    w.pod(d.crush);
    w.vec(d.grain_breaks);
    w.pod(d.next_cluster);
    w.pod(d.protocol.snapshots_written);
    write_specimen_reports(w, d.specimens);
    w.pod(kMagic);
    out.flush();
    if (!out) throw std::runtime_error("cannot write checkpoint " + tmp.string());
  }
  fs::rename(tmp, cdir / "state.bin");
  write_text(cdir / "scenario.toml", scenario_text);
  nlohmann::json j = {{"scenario_file", meta.scenario_file},
                      {"overrides", meta.overrides},
                      {"threads", meta.threads},
                      {"step", world.step},
                      {"time", world.time},
                      {"scenario_checksum", text_checksum(scenario_text)},
                      {"changes", meta.changes}};
  write_text(cdir / "meta.json", j.dump(2) + "\n");
  // The swap: the previous checkpoint stays whole (as checkpoint.old) until the new one is in.
  const fs::path live = fs::path(dir) / "checkpoint", old = fs::path(dir) / "checkpoint.old";
  fs::remove_all(old);
  if (fs::exists(live)) fs::rename(live, old);
  fs::rename(cdir, live);
  fs::remove_all(old);
}

void remove_checkpoints(const std::string& dir) {
  std::error_code ec;
  for (const char* name : {"checkpoint", "checkpoint.new", "checkpoint.old"})
    fs::remove_all(fs::path(dir) / name, ec);
}

CheckpointMeta read_checkpoint_meta(const std::string& dir, std::string* scenario_text) {
  const fs::path cdir = readable_checkpoint(dir);
  std::ifstream in(cdir / "meta.json");
  if (!in) throw std::runtime_error("no checkpoint in " + dir + " (missing checkpoint/meta.json)");
  const auto j = nlohmann::json::parse(in);
  CheckpointMeta m;
  m.scenario_file = j.at("scenario_file").get<std::string>();
  m.overrides = j.at("overrides").get<std::vector<std::string>>();
  m.threads = j.at("threads").get<int>();
  if (j.contains("changes")) m.changes = j["changes"];
  std::ifstream st(cdir / "scenario.toml", std::ios::binary);
  if (!st) throw std::runtime_error("checkpoint/scenario.toml missing in " + dir);
  scenario_text->assign(std::istreambuf_iterator<char>(st), std::istreambuf_iterator<char>());
  if (!j.contains("scenario_checksum") ||
      j["scenario_checksum"].get<std::string>() != text_checksum(*scenario_text))
    throw std::runtime_error(
        cdir.string() +
        "/scenario.toml differs from the scenario the checkpoint was written "
        "with (edited by hand?); a resumed run must continue the state it saved. Change a "
        "key with `fragdem resume " +
        dir + " --set KEY=VALUE` instead");
  return m;
}

DriverState read_checkpoint_state(const std::string& dir, world::World& world,
                                  engine::Engine& engine) {
  std::ifstream in(readable_checkpoint(dir) / "state.bin", std::ios::binary);
  if (!in) throw std::runtime_error("no checkpoint/state.bin in " + dir);
  BinaryReader r(in);
  if (r.pod<std::uint64_t>() != kMagic || r.pod<std::uint32_t>() != kVersion)
    throw std::runtime_error("checkpoint/state.bin is not a fragdem checkpoint of this version");
  read_particles(r, world.particles);
  read_walls(r, world.walls);
  read_bonds(r, world);
  if (r.pod<std::uint64_t>() != world.materials.size())
    throw std::runtime_error("checkpoint does not match the scenario (materials)");
  // By key: a parameter this build declares and the checkpoint lacks keeps its scenario value.
  const auto declared = r.pod<std::uint64_t>();
  if (declared > 4096) throw std::runtime_error("checkpoint is corrupt (material parameters)");
  std::vector<const Param<world::Material>*> fields(declared);
  for (auto& f : fields) f = find_param(contact::material_params(), r.str());
  for (auto& m : world.materials)
    for (const auto* f : fields) {
      const double v = r.pod<double>();
      if (f) m.*f->field = v;
    }
  world.gravity = r.pod<Vec3>();
  world.time = r.pod<double>();
  world.step = r.pod<long long>();
  engine::Engine::State s;
  s.dt = r.pod<double>();
  s.dt_set = r.pod<std::uint8_t>() != 0;
  s.ledger = r.pod<engine::EnergyLedger>();
  s.diagnostics = r.pod<engine::StepDiagnostics>();
  s.domain_lo = r.pod<Vec3>();
  s.domain_hi = r.pod<Vec3>();
  r.vec(s.scaled_inv_mass);
  r.vec(s.scaled_inv_inertia);
  auto& list = engine.neighbors_mutable();
  list.skin = r.pod<double>();
  list.builds = r.pod<long long>();
  r.vec(list.pairs.offset);
  r.vec(list.pairs.partner);
  list.set_history_stride(static_cast<std::size_t>(r.pod<std::uint64_t>()));
  r.vec(list.pairs.history.values);
  r.vec(list.wall_pairs.particle);
  r.vec(list.wall_pairs.wall);
  r.vec(list.wall_pairs.history.values);
  r.vec(list.built_positions());
  r.vec(list.built_wall_points());
  r.vec(list.built_wall_radii());
  engine.restore(s);
  DriverState d;
  d.stage = r.pod<int>();
  d.origin.step = r.pod<long long>();
  d.origin.time = r.pod<double>();
  r.vec(d.origin.wall_points);
  d.origin.gap = r.pod<double>();
  d.history_rows = r.pod<long long>();
  d.snapshots = r.pod<long long>();
  d.next_snapshot_time = r.pod<double>();
  r.vec(d.snapshot_times);
  r.vec(d.stage_wall_seconds);
  r.vec(d.stage_steps);
  d.wall_seconds = r.pod<double>();
  d.origin.bonds_broken = r.pod<long long>();
  d.origin.monitor = r.pod<lab::FragmentationMonitor>();
  d.crush = r.pod<lab::FragmentationMonitor>();
  r.vec(d.grain_breaks);
  d.next_cluster = r.pod<std::int32_t>();
  d.protocol.snapshots_written = r.pod<int>();
  d.specimens = read_specimen_reports(r);
  if (r.pod<std::uint64_t>() != kMagic)
    throw std::runtime_error("checkpoint/state.bin is corrupt (trailer)");
  return d;
}

}  // namespace fragdem::run
