#include "fragdem/io/history_columns.hpp"

#include <limits>

namespace fragdem::io {

namespace {

constexpr std::array<std::string_view, 6> kWallSuffixes = {"fx", "fy", "fz", "ux", "uy", "uz"};
constexpr std::array<std::string_view, 12> kProbeSuffixes = {"x",  "y",  "z",  "vx", "vy", "vz",
                                                             "wx", "wy", "wz", "fx", "fy", "fz"};

void push3(std::vector<double>& out, const Vec3& v) {
  out.push_back(v.x());
  out.push_back(v.y());
  out.push_back(v.z());
}

}  // namespace

std::vector<std::string> history_columns(const world::World& world, std::span<const int> probes) {
  std::vector<std::string> cols;
  cols.reserve(kHistoryCoreColumns.size() + kHistoryLedgerColumns.size() + 6 * world.walls.size() +
               12 * probes.size());
  for (auto c : kHistoryCoreColumns) cols.emplace_back(c);
  for (auto c : kHistoryLedgerColumns) cols.emplace_back(c);
  // Built by appending: GCC 12 gives a false -Wrestrict on `"p" + std::to_string(i)`.
  auto dotted = [&](std::string prefix, std::string_view suffix) {
    prefix += '.';
    prefix += suffix;
    cols.push_back(std::move(prefix));
  };
  for (const auto& wall : world.walls) {
    for (auto s : kWallSuffixes) dotted("wall." + wall.name, s);
  }
  for (int i : probes) {
    std::string prefix = "p";
    prefix += std::to_string(i);
    for (auto s : kProbeSuffixes) dotted(prefix, s);
  }
  return cols;
}

void history_row(const world::World& world, const engine::Engine& engine,
                 std::span<const int> probes, std::vector<double>& out) {
  const engine::EnergyLedger& e = engine.energy();
  const engine::StepDiagnostics& d = engine.diagnostics();
  const world::ParticleStore& p = world.particles;
  out.clear();
  // Same order as kHistoryCoreColumns.
  out.push_back(world.time);
  out.push_back(static_cast<double>(world.step));
  out.push_back(engine.dt());
  out.push_back(static_cast<double>(p.size()));
  out.push_back(static_cast<double>(d.contacts));
  out.push_back(static_cast<double>(world.bonds.size()));
  out.push_back(e.kinetic());
  out.push_back(e.strain);
  out.push_back(e.friction);
  out.push_back(e.damping());
  out.push_back(e.boundary_work);
  out.push_back(e.gravity_work);
  out.push_back(e.residual());
  out.push_back(d.unbalanced_force_ratio());
  // Same order as kHistoryLedgerColumns.
  out.push_back(e.kinetic_translational);
  out.push_back(e.kinetic_rotational);
  out.push_back(e.viscous);
  out.push_back(e.local_damping);
  out.push_back(e.bond_strain);
  out.push_back(e.bond_breakage);
  out.push_back(static_cast<double>(world.bond_breaks.size()));
  out.push_back(e.spring_stiffening);
  out.push_back(e.mass_scaling);
  out.push_back(e.rolling);
  for (const auto& wall : world.walls) {
    push3(out, wall.force);
    push3(out, wall.displacement());
  }
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  for (int i : probes) {
    // Probes name scenario particle indices, which are the stable ids; the slot may move.
    const bool known = i >= 0 && static_cast<std::uint32_t>(i) < p.next_id();
    const std::uint32_t slot = known ? p.slot_of(static_cast<std::uint32_t>(i))
                                     : std::numeric_limits<std::uint32_t>::max();
    if (slot >= p.size()) {
      out.insert(out.end(), kProbeSuffixes.size(), kNaN);
      continue;
    }
    push3(out, p.x[slot]);
    push3(out, p.v[slot]);
    push3(out, p.w[slot]);
    push3(out, p.f_contact[slot]);
  }
}

}  // namespace fragdem::io
