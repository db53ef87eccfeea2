// Layouts of shielding walls: small disk walls of radius a tangent to a spherical grain of radius
// R, standing in for the neighbours of a grain in the single-grain crushing study (seed sec.
// 3.3.1, fig. 3.7, table 3.2; seed: a = 0.05 mm, R = 0.729 mm / 2).  Pure geometry that the lab
// presets read; the walls are later pushed towards the grain and held (seed sec. 3.3.1 step 3).
//
// A wall with unit direction u (from the grain centre c) is the disk of radius a centred at
// c + R u in the plane tangent to the sphere there; its normal -u points at the grain centre.
//
// Overlap criterion (exact for two such disks).  Take c = 0.  Every point p of disk i lies in its
// plane u_i.p = R at distance s <= a from R u_i, so the angle between p and u_i is atan(s / R)
// <= alpha = atan(a / R): the disk lies in the cone of half-angle alpha around u_i.  Let gamma be
// the angle between u_1 and u_2 (0 < gamma < pi).  The two planes meet in a line perpendicular to
// span(u_1, u_2) through q = R (u_1 + u_2) / (1 + cos gamma), the point on the bisector at distance
// R / cos(gamma / 2).  Every point of that line lies at in-plane distance >= R tan(gamma / 2) from
// either disk centre, with equality at q.  Two planar disks can only share points of that line, so
//     the disks intersect  <=>  R tan(gamma / 2) <= a  <=>  gamma <= 2 atan(a / R).
// At equality they touch in the single rim point q, which we accept (not an overlap); walls
// overlap when gamma < 2 atan(a / R).  A wall moved inwards to distance h < R from the centre
// needs 2 atan(a / h): pass the radius at which the walls will finally sit to be safe.
#pragma once
#include <cstdint>
#include <numbers>
#include <span>
#include <utility>
#include <vector>

#include "fragdem/core/vec3.hpp"

namespace fragdem::measure {

struct ShieldingWall {
  Vec3 center = Vec3::Zero();  // disk centre, c + R u [m]
  Vec3 normal = Vec3::Zero();  // unit, -u: from the disk towards the grain centre
};

// Latitude spacing of table 3.2: circles at 0, +-15, +-30, +-45 deg.
inline constexpr double kShieldingLatitudeStep = std::numbers::pi / 12;  // 15 deg [rad]

// The smallest angle 2 atan(a / R) allowed between the normals of two walls [rad].
double shielding_separation_angle(double wall_radius, double grain_radius);

// Symmetric n1 x n2 layout (fig. 3.7): n2 horizontal circles at latitudes k * 15 deg,
// k = -(n2-1)/2 .. (n2-1)/2 (table 3.2: n2 = 1 -> {0}; 3 -> {0, +-15}; 5 -> {0, +-15, +-30};
// 7 -> {0, +-15, +-30, +-45}), and on each circle n1 walls at longitudes 2 pi j / n1 from +x.
// The circles are NOT staggered: fig. 3.7 cuts the grain into n1 longitudinal slices and puts a
// wall where every circle crosses a slice line, so walls of adjacent circles sit on one meridian,
// 15 deg apart.  Order: circle by circle from the lowest latitude, then by longitude.  n1 >= 1,
// n2 odd in [1, 11]; throws std::invalid_argument otherwise.  Sum of normals is 0 for n1 >= 2.
std::vector<ShieldingWall> symmetric_shielding(int n1, int n2, double grain_radius,
                                               Vec3 grain_center);

// The (n1, n2) layouts of table 3.2 in the order of the table (increasing n1 * n2):
// 4x1 8x1 10x1 12x1 15x1 6x3 8x3 10x3 12x3 8x5 15x3 10x5 8x7 12x5 10x7 15x5 12x7 15x7.
std::span<const std::pair<int, int>> table_3_2_layouts();

// Whether two walls of the symmetric n1 x n2 layout overlap (criterion above).
bool symmetric_layout_overlaps(int n1, int n2, double wall_radius, double grain_radius);

// Random layout (seed fig. 3.8): directions picked uniformly on the sphere (Marsaglia 1972, Ann.
// Math. Stat. 43:645; seed ref. [101]) and accepted in turn unless the new disk would overlap an
// accepted one or its rim reach |z - c_z| > z_limit.  The rim's highest point lies
// R |sin lat| + a cos lat from the grain's centre plane; the caller passes z_limit with the
// clearance it needs (e.g. the platens' half-gap minus their travel during crushing).
// Deterministic for the seed (stream "shielding_layout", raw 64-bit draws, no library
// distribution).  Random sequential placement jams near 55 % coverage by the caps of half-angle
// atan(a / R) (Feder 1980, J. Theor. Biol. 87:237), so this throws std::runtime_error when a wall
// is still unplaced after 1e5 consecutive rejected draws, or when z_limit <= a (no wall fits);
// std::invalid_argument on a negative count or non-positive radii.
std::vector<ShieldingWall> random_shielding(int count, double wall_radius, double grain_radius,
                                            Vec3 grain_center, double z_limit, std::uint64_t seed);

// Smallest angle between the normals of any two walls [rad]; +infinity for fewer than two walls.
double min_normal_angle(std::span<const ShieldingWall> walls);

}  // namespace fragdem::measure
