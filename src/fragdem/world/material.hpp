// A material: density and the parameters of its contact law, SI units.
// Mixing between two materials is done once, in contact/pair_table.
#pragma once
#include <string>

namespace fragdem::world {

enum class LawKind { kHertzMindlin, kLinear };

struct Material {
  std::string name;
  double density = 0;  // rho [kg/m^3]
  LawKind law = LawKind::kHertzMindlin;
  double young = 0;          // E [Pa] (Hertz-Mindlin)
  double shear_modulus = 0;  // G [Pa] (Hertz-Mindlin); G = E / (2 (1 + nu))
  double poisson = 0.25;     // nu [-]
  double kn = 0;             // linear normal stiffness [N/m]
  double ks = 0;             // linear tangential stiffness [N/m]
  // Linear law from moduli (Potyondy & Cundall 2004; seed eqs. 6.6-6.7): a ball of radius R
  // has k_n = 4 R E and k_s = 4 R G, and a contact joins its two balls' springs in series.
  // True when `young` (not kn) defines the linear law; kn, ks are then unused.
  bool stiffness_from_moduli = false;
  double friction = 0.5;     // mu [-]
  double restitution = 1.0;  // e [-]
  double local_damping = 0;  // alpha [-] (Cundall's local non-viscous damping)
};

}  // namespace fragdem::world
