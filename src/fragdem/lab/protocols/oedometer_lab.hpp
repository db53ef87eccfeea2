// The oedometer preset of seed ch. 4 (sec. 4.5.1), `[lab] test = "oedometer"`: grains (any
// generator, usually random_fill) rain into a cylindrical cell, settle under gravity, are trimmed
// to the sample height, and a top platen then compresses them at constant velocity to a target
// axial strain while the cell wall holds them laterally.
//
// Walls added (names reserved):  cell   cylinder, axis z, base at z = 0, diameter cell_diameter
//                                bottom plane z = 0, normal +z
//                                top    plane, normal -z, parked at the cell top, then lowered
//                                       onto the sample
// Stages, run before any [[stage]] of the file:
//   deposit    gravity (run.gravity, or 9.81 m/s^2 down if none is set) until the unbalanced-
//              force ratio falls below deposit_ratio; the grains' friction is deposit_friction
//              if given (restored when the platen is placed)
//   trim       (sample_height set) grains whose centre lies above sample_height are removed
//   place      the top platen is moved onto the highest grain (no load yet)
//   compress   the top platen moves down at platen_velocity until axial_strain, with the
//              time step compress_dt if given
// Measurements (history.csv columns oedometer.*):
//   axial stress on each platen      sigma_a = F_z / (pi R^2)                          [Pa]
//   radial stress on the cell        sigma_r = sum F_n / (2 pi R h)                    [Pa]
//   axial strain                     (h0 - h) / h0, h the platen gap, h0 at compress start
//   void ratio                       e = (pi R^2 h - V_s) / V_s, V_s the solid volume
//   coordination number              Z = 2 N_c / N over sphere-sphere contacts (bonds excluded)
// PSD snapshots at the listed strains: psd/psd_<k>.csv, one row per bonded component.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "fragdem/core/error.hpp"
#include "fragdem/engine/engine.hpp"
#include "fragdem/io/scenario.hpp"
#include "fragdem/world/world.hpp"

namespace fragdem::lab {

// The stage that compresses the sample (PSD snapshots are taken in it).
inline constexpr const char* kCompressStage = "compress";

bool is_oedometer(const io::Scenario& s);
void add_oedometer_walls(const io::Scenario& s, world::World& w,
                         std::vector<ScenarioIssue>& issues);
std::vector<io::StageConfig> oedometer_stages(const io::Scenario& s, const world::World& w);
// The preset's own stage actions ("lab.trim_above", "lab.place_top_platen"); false if `a` is
// not one of them.
bool apply_oedometer_action(const io::SetAction& a, world::World& w, engine::Engine& engine);

std::vector<std::string> oedometer_history_columns();
void oedometer_history_values(const io::Scenario& s, const world::World& w, const engine::Engine& e,
                              std::vector<double>& out);
// Axial strain since the top platen was placed (0 before).
double oedometer_axial_strain(const world::World& w);
std::vector<std::pair<std::string, double>> oedometer_results(const io::Scenario& s,
                                                              const world::World& w,
                                                              const engine::Engine& e);
// The PSD of the assembly now, one row per bonded component (unbonded spheres are components of
// one): label, balls, mass, volume-equivalent diameter, intermediate diameter of the equivalent
// ellipsoid, generation of its first ball.
std::string assembly_psd_csv(const world::World& w);

}  // namespace fragdem::lab
