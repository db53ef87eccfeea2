// Contact parameters for every pair of materials, mixed once when the World is built so that
// the force loop only does a table look-up.
//
// Mixing rules (documented in docs/model-reference.md):
//   Hertz-Mindlin  1/E* = (1-nu1^2)/E1 + (1-nu2^2)/E2        (Johnson 1985, eq. 4.22)
//                  1/G* = (2-nu1)/G1 + (2-nu2)/G2             (Mindlin 1949; Di Renzo & Di Maio
//                  2004)
//   linear         k = k1 k2 / (k1 + k2)  (two springs in series, as in PFC's linear model)
//   linear, moduli k_n = 4 E_h R*, k_s = 4 G_h R*, E_h = 2 E1 E2 / (E1 + E2), R* = R1 R2 / (R1 +
//   R2):
//                  the series of the balls' 4 R E springs (seed eq. 6.6), exact when E1 = E2
//                  or R1 = R2; a wall (R2 = inf) gives 4 E_h R1
//   friction       mu = min(mu1, mu2)    (the weaker surface governs, PFC convention)
//   restitution    e  = min(e1, e2)      (the more dissipative material governs)
// A wall is a body of its own material with infinite radius and mass.  Two materials with
// different laws in contact use the linear law with the series rule, where the Hertz side
// contributes k = E (its Young's modulus times 1 m, a documented fallback); an [[interaction]]
// entry overrides friction, restitution and the linear stiffnesses of any pair.
#pragma once
#include <vector>

#include "fragdem/world/material.hpp"
#include "fragdem/world/world.hpp"

namespace fragdem::contact {

struct PairParams {
  world::LawKind law = world::LawKind::kHertzMindlin;
  double e_star = 0;  // E* [Pa]           (Hertz-Mindlin)
  double g_star = 0;  // G* [Pa]           (Hertz-Mindlin)
  double kn = 0;      // k_n [N/m]         (linear)
  double ks = 0;      // k_s [N/m]         (linear)
  // Linear law from moduli: the stiffness grows with the contact's effective radius,
  // k_n = kn + kn_per_radius R*, k_s = ks + ks_per_radius R* (one of each pair is zero).
  double kn_per_radius = 0;  // [N/m^2]
  double ks_per_radius = 0;  // [N/m^2]
  bool undefined = false;    // no mixing rule applies: an [[interaction]] must give kn, ks
  double friction = 0;       // mu [-]
  double restitution = 1;    // e [-]
  double zeta = 0;           // damping ratio that yields e for this law (contact/restitution.hpp)
  double rolling_friction = 0;  // mu_r [-] (contact/rolling_resistance.hpp)
  double rolling_damping = 0;   // eta_r [-]
  double damping_ratio_t = 0;   // eta_t / eta_n = sqrt(k_t / k_n): sqrt(4 G*/E*) or sqrt(k_s/k_n)
};

class PairTable {
 public:
  PairTable() = default;
  explicit PairTable(const world::World& world);

  [[nodiscard]] const PairParams& operator()(int mat_a, int mat_b) const {
    return table_[static_cast<std::size_t>(mat_a) * n_ + static_cast<std::size_t>(mat_b)];
  }
  [[nodiscard]] int size() const { return static_cast<int>(n_); }
  // True when every pair uses the same law: the force loop then compiles for that law only.
  [[nodiscard]] bool uniform_law(world::LawKind* law) const;

 private:
  std::size_t n_ = 0;
  std::vector<PairParams> table_;
};

PairParams mix(const world::Material& a, const world::Material& b);

}  // namespace fragdem::contact
