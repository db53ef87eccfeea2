// What a contact law receives and returns.  Laws are pure functions of these (STYLE.md).
#pragma once
#include "fragdem/core/vec3.hpp"

namespace fragdem::contact {

// Normal part of a law, evaluated at the current overlap.
struct NormalResponse {
  double force_elastic;  // F_n^e [N], repulsive positive
  double force_damping;  // F_n^d [N], -eta_n v_n
  double strain_energy;  // energy stored by the normal spring [J]
  double stiffness;      // tangent normal stiffness dF/ddelta [N/m] (density scaling, dt)
  double kt;             // tangential stiffness at this overlap [N/m]
  double eta_t;          // tangential dashpot coefficient [N s/m]
  double eta_n;          // normal dashpot coefficient [N s/m]
};

// Energy bookkeeping of one contact in one step.
struct ContactEnergy {
  double strain = 0;         // stored now (normal + tangential) [J]
  double viscous_power = 0;  // dissipated by the dashpots per unit time [W]
  double slip = 0;           // dissipated by Coulomb slip this step [J]
};

}  // namespace fragdem::contact
