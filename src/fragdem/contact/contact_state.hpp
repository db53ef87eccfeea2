// What the sub-models of a contact receive and return.  They are pure functions of these
// (STYLE.md); contact/contact_model.hpp composes them.
#pragma once
#include "fragdem/core/vec3.hpp"

namespace fragdem::contact {

// The elastic part of a law (normal spring, and the tangential stiffness it implies) at the
// current overlap.
struct ElasticResponse {
  double force;          // F_n^e [N], repulsive positive
  double strain_energy;  // energy stored by the normal spring [J]
  double stiffness;      // tangent normal stiffness dF/ddelta [N/m] (density scaling, dt, damping)
  double kt;             // tangential stiffness at this overlap [N/m]
};

// Normal part of a contact: the law's spring with the damping sub-model's dashpots.
struct NormalResponse {
  double force_elastic;  // F_n^e [N], repulsive positive
  double force_damping;  // F_n^d [N], -eta_n v_n
  double strain_energy;  // energy stored by the normal spring [J]
  double stiffness;      // tangent normal stiffness dF/ddelta [N/m] (density scaling, dt)
  double kt;             // tangential stiffness at this overlap [N/m]
  double eta_t;          // tangential dashpot coefficient [N s/m]
  double eta_n;          // normal dashpot coefficient [N s/m]
};

// What a contact needs to know about its two bodies besides the pair's parameters.
struct ContactBodies {
  double r_eff;  // R* = R_i R_j / (R_i + R_j) [m] (R_i for a wall)
  double m_eff;  // m* [kg]; 0 when both are fixed
};

}  // namespace fragdem::contact
