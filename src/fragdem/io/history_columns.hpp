// The columns of history.csv (SCENARIO.md, "Outputs in DIR") and one row of them.
//   1. the contract columns, always present, in this order (kHistoryCoreColumns);
//   2. the ledger split: kinetic_translational, kinetic_rotational, viscous_dissipated,
//      local_damping_dissipated, bond_strain_energy, bond_breakage_energy (J), bonds_broken
//      (cumulative count), spring_stiffening_energy, mass_scaling_energy, rolling_dissipated
//      (by the rolling model's limit; 0 without rolling resistance); `bonds` counts the intact
//      bonds;
//   3. per wall, in World order: wall.<name>.fx .fy .fz (force by particles on the wall, N)
//      and .ux .uy .uz (displacement from the start, m);
//   4. per probe: p<i>.x .y .z (m), .vx .vy .vz (m/s), .wx .wy .wz (rad/s), .fx .fy .fz
//      (contact force, N), where i is the particle index of the scenario, i.e. its stable id.
// A probe whose particle no longer exists (removed by breakage) or never existed reads NaN,
// so the columns stay aligned for the whole run.
#pragma once
#include <array>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fragdem/engine/engine.hpp"
#include "fragdem/world/world.hpp"

namespace fragdem::io {

inline constexpr std::array<std::string_view, 14> kHistoryCoreColumns = {"time",
                                                                         "step",
                                                                         "dt",
                                                                         "particles",
                                                                         "contacts",
                                                                         "bonds",
                                                                         "kinetic_energy",
                                                                         "strain_energy",
                                                                         "friction_dissipated",
                                                                         "damping_dissipated",
                                                                         "boundary_work",
                                                                         "gravity_work",
                                                                         "energy_residual",
                                                                         "unbalanced_force_ratio"};

inline constexpr std::array<std::string_view, 10> kHistoryLedgerColumns = {
    "kinetic_translational", "kinetic_rotational",
    "viscous_dissipated",    "local_damping_dissipated",
    "bond_strain_energy",    "bond_breakage_energy",
    "bonds_broken",          "spring_stiffening_energy",
    "mass_scaling_energy",   "rolling_dissipated"};

// Column names for this world's walls and the given probes (particle indices).
[[nodiscard]] std::vector<std::string> history_columns(const world::World& world,
                                                       std::span<const int> probes);

// The values of one row, in the order of history_columns(); `out` is resized and reused.
void history_row(const world::World& world, const engine::Engine& engine,
                 std::span<const int> probes, std::vector<double>& out);

[[nodiscard]] inline std::vector<double> history_row(const world::World& world,
                                                     const engine::Engine& engine,
                                                     std::span<const int> probes) {
  std::vector<double> out;
  history_row(world, engine, probes, out);
  return out;
}

}  // namespace fragdem::io
