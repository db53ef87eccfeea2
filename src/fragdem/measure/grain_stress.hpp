// Average stress tensor of one grain from its contact forces (seed eq. 2.16; Christoffersen,
// Mehrabadi & Nemat-Nasser 1981, J. Appl. Mech. 48:339):
//
//   sigma_ij = -(1/V) sum_c (x_i^c - x_i^p) F_j^c,     symmetrised: (sigma + sigma^T)/2
//
// with V the grain volume, x^c the contact point, x^p the grain centroid and F^c the force the
// neighbour exerts ON the grain at c.  The leading minus sign makes compression positive (the
// geomechanics convention used in seed ch. 4: sigma1 >= sigma2 >= sigma3, sigma3 the minor,
// possibly tensile, principal stress).  For a grain in static equilibrium the unsymmetrised
// tensor is already symmetric; symmetrising removes the skew part left by unbalanced moments.
//
// Normal contact force: the compressive component along the grain's outward contact normal,
// Fn^c = -F^c . n^c (n^c the unit vector from x^p to x^c for a sphere), positive in compression.
// Measurements read the world and never change it: these functions take plain data.
#pragma once
#include <span>

#include "fragdem/core/vec3.hpp"

namespace fragdem::measure {

struct GrainContact {
  Vec3 point = Vec3::Zero();  // contact point x^c [m]
  Vec3 force = Vec3::Zero();  // force on the grain at x^c [N]
};

struct GrainStress {
  Mat3 sigma = Mat3::Zero();       // symmetric, compression positive [Pa]
  Vec3 principal = Vec3::Zero();   // sigma1 >= sigma2 >= sigma3 [Pa]
  Mat3 directions = Mat3::Zero();  // column k: unit direction of principal[k]
  int coordination = 0;            // number of contacts carrying a non-zero force
  int max_force_contact = -1;      // index of the largest normal force, -1 if none is compressive
  double max_normal_force = 0;     // Fn of that contact [N], 0 if none
  double mean_normal_force = 0;    // mean Fn over the coordination contacts [N]

  [[nodiscard]] double mean_stress() const { return sigma.trace() / 3.0; }  // p [Pa]
  // Octahedral shear stress q = 1/3 sqrt[(s1-s2)^2 + (s2-s3)^2 + (s1-s3)^2] (seed sec. 2.4.2;
  // McDowell & de Bono 2013).
  [[nodiscard]] double octahedral_shear() const;
  // Tsoungui et al. 1999 tensile stress at the grain centre, (sigma1 - 3 sigma3)/2 (seed
  // sec. 2.4.2).
  [[nodiscard]] double tsoungui_tensile() const {
    return 0.5 * (principal[0] - 3.0 * principal[2]);
  }
};

// V > 0 [m^3].  Contacts whose force is exactly zero do not count in the coordination number.
// Throws std::invalid_argument when V <= 0.
GrainStress grain_stress(const Vec3& centroid, double volume,
                         std::span<const GrainContact> contacts);

}  // namespace fragdem::measure
