// Laboratory paths for the breakage mechanics material point (breakage_mechanics.hpp), as in
// the seed's figs. 5.1-5.4, and the energy record of each increment.
//   isotropic:   q = 0, eps_s = 0; either the volumetric strain is imposed in equal increments
//                (robust through the perfectly plastic plateau of omega = 90 deg) or the
//                pressure is (each increment solved for its strain by bracketing and bisection).
//   oedometric:  axial strain imposed, lateral strains zero: d eps_v = d eps_a,
//                d eps_s = (2/3) d eps_a.
// Energies per unit volume [J/m^3], integrated by the trapezoidal rule over each increment:
//   work W = sum p d eps_v + q d eps_s,  Phi_B = sum E_B dB,  Phi_P = sum p d eps_v^p + q d
//   eps_s^p,
// and Psi the free energy (exact), so that W - (Psi - Psi_0) - Phi_B - Phi_P -> 0 as the
// increments shrink (seed eq. 5.1): a check on the model, not an identity of the bookkeeping.
#pragma once
#include <vector>

#include "fragdem/theory/breakage_mechanics.hpp"

namespace fragdem::theory {

enum class LoadingPath { kIsotropic, kOedometric };
enum class LoadingControl { kStrain, kPressure };  // kPressure: isotropic only

struct LoadingRequest {
  LoadingPath path = LoadingPath::kIsotropic;
  LoadingControl control = LoadingControl::kStrain;
  double final_strain = 0;    // eps_v (isotropic) or eps_a (oedometric) from the start [-], > 0
  double final_pressure = 0;  // p [Pa] > p_0, kPressure only
  int increments = 1000;      // >= 1
};

struct BreakageRecord {
  int step = 0;
  double p = 0, q = 0;              // [Pa]
  double volumetric_strain = 0;     // eps_v from the start [-]
  double axial_strain = 0;          // eps_a from the start [-]
  double breakage = 0;              // B [-]
  double breakage_dissipation = 0;  // Phi_B, cumulative [J/m^3]
  double plastic_dissipation = 0;   // Phi_P, cumulative [J/m^3]
  double dissipation_ratio = 0;     // d Phi_P / d Phi_B of this increment [-] (seed eq. 5.10)
  double yield_residual = 0;        // y at the end of the increment [-]
  double work = 0;                  // W, cumulative [J/m^3]
  double stored_energy = 0;         // Psi - Psi_0 [J/m^3]
  bool yielding = false;            // the increment ended on the yield surface
  BreakageState state;
};

// Records for steps 0 (the initial state) to `increments`.  Throws std::invalid_argument for
// bad parameters or requests, std::runtime_error when a pressure cannot be reached (the
// response has a plateau, as for omega = 90 deg) or the return mapping fails.
std::vector<BreakageRecord> run_loading_path(const BreakageParameters& parameters,
                                             const Coupling& coupling,
                                             const LoadingRequest& request);

}  // namespace fragdem::theory
