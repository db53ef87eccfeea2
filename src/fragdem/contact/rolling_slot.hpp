// The rolling slot of a contact model (contact/contact_model.hpp): what a rolling sub-model
// receives and returns, and NoRolling, the sub-model of a world without rolling resistance.
#pragma once
#include <cstddef>

#include "fragdem/contact/pair_table.hpp"
#include "fragdem/core/param_spec.hpp"
#include "fragdem/core/vec3.hpp"

namespace fragdem::contact {

// What a rolling sub-model receives (only when it is active: the force loops skip all of this
// for NoRolling at compile time).
struct RollingInput {
  Vec3 normal;                     // contact normal, from the first body to the second
  Vec3 w_rel;                      // w_1 - w_2 [rad/s] (the second body's spin is 0 for a wall)
  double dt;                       // the spring increment's step [s] (0 when only evaluating)
  double fn;                       // total normal force [N]
  double r_eff;                    // R* [m]
  double normal_stiffness;         // S_n now [N/m]
  double normal_stiffness_before;  // S_n one step earlier (ledger: spring stiffening)
  double inertia_eff;              // I_r = 1 / (1/(I_1 + m_1 r_1^2) + 1/(I_2 + m_2 r_2^2)) [kg m^2]
};

// What it returns: the moment on the first body (the second takes its opposite).
struct RollingResult {
  Vec3 moment;          // [N m]
  Vec3 damping_moment;  // the dashpot's share of `moment`: the engine books its power
  double strain;        // stored now [J]
  double slip;          // dissipated by the limit this step [J] (ledger.rolling)
  double stiffness;     // rotational stiffness [N m/rad] (density scaling, critical step)
  double stiffening;    // energy the spring gained from a change of its stiffness [J]
};

// I_r of Ai, Chen, Rotter & Ooi (2011, eq. 12) for two spheres, I = 2/5 m r^2 about the centre,
// so I + m r^2 = 7/5 m r^2; a fixed body or a wall (inverse mass 0) adds nothing.
inline double rolling_inertia(double inv_m1, double r1, double inv_m2, double r2) {
  const double s = inv_m1 / (1.4 * r1 * r1) + (inv_m2 > 0 ? inv_m2 / (1.4 * r2 * r2) : 0.0);
  return s > 0 ? 1.0 / s : 0.0;
}

// No rolling resistance: spheres roll freely (the tangential force still resists slip).
struct NoRolling {
  static constexpr bool active = false;
  static constexpr std::size_t history_size = 0;
  static constexpr ParamList<world::Material> params = {};
  static void mix(const world::Material&, const world::Material&, PairParams&) {}
  static bool used_by(const PairParams&) { return true; }
};

}  // namespace fragdem::contact
