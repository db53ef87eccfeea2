// A material: density and the parameters of its contact law, SI units.  The scenario keys,
// defaults and documentation of these fields are declared once, by the models that use them
// (contact/material_params.hpp); mixing between two materials is done once, in
// contact/pair_table.
#pragma once
#include <limits>
#include <string>

namespace fragdem::world {

enum class LawKind { kHertzMindlin, kLinear };

struct Material {
  static constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();
  std::string name;
  double density = 0;  // rho [kg/m^3]
  LawKind law = LawKind::kHertzMindlin;
  // Elastic constants and linear stiffnesses: NaN until given or derived (complete_material).
  double young = kUnset;          // E [Pa] (Hertz-Mindlin)
  double shear_modulus = kUnset;  // G [Pa] (Hertz-Mindlin); G = E / (2 (1 + nu))
  double poisson = 0.25;          // nu [-]
  double kn = kUnset;             // linear normal stiffness [N/m]
  double ks = kUnset;             // linear tangential stiffness [N/m]
  // Linear law from moduli (Potyondy & Cundall 2004; seed eqs. 6.6-6.7): a ball of radius R
  // has k_n = 4 R E and k_s = 4 R G, and a contact joins its two balls' springs in series.
  // True when `young` (not kn) defines the linear law; kn, ks are then unused.
  bool stiffness_from_moduli = false;
  double friction = 0.5;        // mu [-]
  double restitution = 1.0;     // e [-]
  double local_damping = 0;     // alpha [-] (Cundall's local non-viscous damping)
  double rolling_friction = 0;  // mu_r [-] (contact/rolling_resistance.hpp); 0: none
  double rolling_damping = 0;   // eta_r [-], fraction of the critical rolling dashpot
};

}  // namespace fragdem::world
