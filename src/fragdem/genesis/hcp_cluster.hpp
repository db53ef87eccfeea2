// Quasi-spherical cluster of equal balls in hexagonal close packing (HCP): the crushable-grain
// model of seed sec. 3.2.2 ("we arranged the rigid balls into a Hexagonal Close Packing (HCP) in
// order to maximize the density of the cluster"), flattened at top and bottom ("the diameter of
// the cluster was reduced by 5 % in the axial direction") and optionally tilted (the 0, 30, 45,
// 60 and 90 deg "HCP orientations" of sec. 3.2.2, Fig. 3.1).
//
// Lattice (ball radius r, touching neighbours at 2r):
//   basal layers in the xy plane, a triangular net with in-plane vectors a1 = (2r, 0, 0),
//   a2 = (r, sqrt(3) r, 0); layers stacked ABAB along z with spacing h = 2r sqrt(2/3);
//   layer A (even k) has a site at the origin, layer B (odd k) is shifted by (a1 + a2) / 3
//   = (r, r / sqrt(3), 0). So a lattice site (layer A) sits exactly at the cluster centre.
//   The lattice is then rotated about the x axis by layer_angle and translated to `center`.
// Each ball has 12 touching neighbours: 6 in its layer, 3 above, 3 below.
#pragma once
#include <numbers>
#include <vector>

#include "fragdem/core/vec3.hpp"

namespace fragdem::genesis {

struct HcpClusterSpec {
  double ball_radius = 0;  // r [m], > 0; all balls equal, touching neighbours at 2r
  double diameter = 0;     // D [m], > 0: diameter of the enclosing sphere
  double layer_angle = 0;  // [rad] tilt of the HCP basal layers from the horizontal xy plane
                           // (rotation of the lattice about the x axis)
  double flatten = 0;      // [-] in [0, 1): fraction of D trimmed off in total in z (seed: 0.05,
                           // height 0.95 D); keeps |z - cz| + r <= (1 - flatten) D / 2
  Vec3 center = Vec3::Zero();  // [m]
};

// Centres of the balls that lie wholly inside the sphere (|x - c| + r <= D/2) and inside the
// flattening planes (|z - cz| + r <= (1 - flatten) D/2), both up to a tolerance of 1e-9 r so that
// balls exactly touching a boundary are kept whatever the rounding of the rotation.
// Deterministic; sorted by z, then y, then x. Empty if not even the centre ball fits.
// Throws std::invalid_argument for r <= 0, D <= 0, flatten outside [0, 1) or non-finite input.
std::vector<Vec3> hcp_cluster(const HcpClusterSpec& spec);

// Packing fraction of HCP (and FCC): pi / (3 sqrt 2) = 0.74048 (Kepler density; the seed's
// "solid volume fraction of about 74 %, i.e. maximum packing density", sec. 3.4.1).
constexpr double kHcpPackingFraction = std::numbers::pi / (3 * std::numbers::sqrt2);

}  // namespace fragdem::genesis
