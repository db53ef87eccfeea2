// Fragments of a bonded grain: the connected components of the bond graph, whose vertices are the
// balls and whose edges are the intact bonds.  An unbonded ball is a fragment of one ball.  This is
// how bonded-cluster crushing studies count and size fragments (seed ch. 3; Cheng, Bolton & Nakata
// 2003, Geotechnique 53:633).
//
// Per fragment f with member balls i:
//   mass                m_f = sum m_i                                   [kg]
//   solid volume        V_f = sum 4/3 pi r_i^3                          [m^3]
//   centroid            x_f = sum m_i x_i / m_f  (mean of x_i if m_f = 0) [m]
//   equivalent diameter d_f = (6 V_f / (pi phi))^(1/3)                  [m]
// phi is the solid fraction of the intact cluster (seed sec. 3.4.1: about 0.74 for HCP), so d_f is
// the diameter of a sphere with the fragment's bulk volume V_f / phi; phi = 1 gives the plain
// solid-volume diameter.
//
// Algorithm: union-find with path compression and union by size (Tarjan 1975, J. ACM 22:215),
// O(N + B alpha(N)) for N balls and B bonds.  Measurements read the world and never change it.
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "fragdem/core/vec3.hpp"

namespace fragdem::measure {

struct Fragment {
  // 0..count-1, ordered by mass, largest first (ties: smallest member slot).
  std::int32_t label = 0;
  std::size_t balls = 0;
  double mass = 0;                 // m_f [kg]
  double solid_volume = 0;         // V_f, sum of ball volumes 4/3 pi r^3 [m^3]
  double equivalent_diameter = 0;  // d_f = (6 V_f / (pi phi))^(1/3) [m]
  Vec3 centroid = Vec3::Zero();    // mass-weighted x_f [m]
};

struct FragmentSet {
  std::vector<Fragment> fragments;     // largest first; fragments[k].label == k
  std::vector<std::int32_t> label_of;  // per particle slot: its fragment label, -1 if excluded
  double total_mass = 0;               // of the included balls [kg]
  // m of fragment 0 over total_mass; 0 when there is no mass.
  [[nodiscard]] double largest_mass_fraction() const;
};

// x, radius, mass: per particle slot (equal sizes).  a[k], b[k]: the slots of intact bond k.
// include[i] (empty = all balls) restricts the search to the balls of the grain, e.g. to ignore
// other bodies; a bond with an excluded end is ignored.  solid_fraction phi in (0, 1].
// Throws std::invalid_argument on mismatched sizes, a slot out of range or phi outside (0, 1].
FragmentSet find_fragments(std::span<const Vec3> x, std::span<const double> radius,
                           std::span<const double> mass, std::span<const std::uint32_t> a,
                           std::span<const std::uint32_t> b, double solid_fraction = 1.0,
                           std::span<const std::uint8_t> include = {});

// The fragments as CSV text, one row per fragment, largest first, under the header
// label,balls,mass,solid_volume,equivalent_diameter,cx,cy,cz (SI units, shortest round-trip
// numbers).  The caller writes the file (writers own the file system).
std::string fragments_csv(const FragmentSet& s);

}  // namespace fragdem::measure
