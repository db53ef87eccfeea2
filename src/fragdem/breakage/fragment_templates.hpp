// Fragment templates of the replacement breakage model: the spheres that replace a broken grain
// (seed sec. 4.4 for the hybrid template, seed sec. 2.4.2 and Fig. 2.12 for the published ones).
//
// Local frame (all lengths in units of the mother radius R):
//   the mother grain is the unit sphere centred at the origin; the breakage plane is z = 0; the
//   local x axis lies in that plane and points towards the contact carrying the maximum force.
//   Fragment (half) 0 is the z > 0 side, fragment 1 the z < 0 side.  place_template() maps this
//   frame onto a grain: x_world = c + R Q x_local, Q = [axis' | normal x axis' | normal].
//
// Templates (r_i the sphere radii, volume_ratio = sum r_i^3, the retained fraction of the
// mother's volume; the rest is the fines the replacement deletes):
//
//   "hybrid17" (seed sec. 4.4, Fig. 4.8): per half, 1 central sphere and 16 smaller spheres of two
//   sizes, all 16 internally tangent to the mother; no sphere crosses the breakage plane; spheres
//   of one half are joined by parallel bonds into one bonded cluster, so there are 2 bodies.  The
//   seed gives the arrangement only as a figure; the geometry below is this project's design
//   (half 0; half 1 is its mirror z -> -z, same sphere order, spheres 17..33):
//     central  a  = 1/2       at (0, 0, 1/2): the largest sphere in a hemisphere, tangent to
//                              the plane and to the mother at the pole
//     ring 1   r1 = 1/4       8 at azimuth i pi/4 (i = 0..7), height r1, axial distance
//                              rho1 = 1/sqrt2: tangent to the plane, the mother and the central
//                              sphere (rho1^2 = 1 - 2 r1 from the mother, = 2 r1 from the centre)
//     ring 2   r2 = 0.151250  8 at azimuth (i + 1/2) pi/4, height z2, axial distance rho2,
//                              nestled in the pocket of the mother, the central sphere and two
//                              ring-1 spheres and tangent to all four.  Mother minus centre
//                              tangency gives z2 = 1 - 3 r2, hence rho2^2 = 4 r2 - 8 r2^2; the
//                              ring-1 tangency then reduces to 1 - r2 = sqrt(k) rho2 with
//                              k = 1 + 1/sqrt2 = 2 cos^2(pi/8), i.e. the quadratic
//                              (1 + 8k) r2^2 - (2 + 4k) r2 + 1 = 0, smaller root:
//                                r2 = (1 + 2k - 2 sqrt(k (k - 1))) / (1 + 8k),
//                                z2 = 1 - 3 r2 = 0.546251,  rho2 = (1 - r2)/sqrt(k) = 0.649605
//   Touching pairs inside a half (bonded): 8 central-ring1, 8 central-ring2, 16 ring1-ring2 = 32.
//   Ring-1 neighbours keep a gap 2 rho1 sin(pi/8) - 2 r1 = 0.0412, ring-2 neighbours 0.195.
//   volume_ratio = 2 (1/8 + 8/64 + 8 r2^3) = 0.555361
//
//   "mcdowell_de_bono" (McDowell & de Bono 2013, Geotechnique 63(11):895; seed Fig. 2.12a): two
//   equal spheres of radius 2^(-1/3) (volume conserved, ratio 1) centred at +-(1 - 2^(-1/3)) on
//   the plane normal (their minor principal stress direction), each internally tangent to the
//   mother.  The two overlap by 2 (2^(-1/3)) - 2 (1 - 2^(-1/3)) = 1.175 R: that is the published
//   configuration, and the source of its known jump in elastic energy.  Unbonded, 2 bodies.
//
//   "lobo_guerrero" (Lobo-Guerrero & Vallejo 2005, Geotechnique 55(3):245; seed Fig. 2.12b): the
//   2D eight-disc model, as eight spheres whose centres lie in the x-z plane (the plane holding the
//   maximum-force direction x and the plane normal z).  "The axis joining the two largest fragments
//   is perpendicular to the direction of maximum contact force" (seed sec. 2.4.2), so
//     2 of radius 1/2 at (0, 0, +-1/2);  2 of radius 1/3 at (+-2/3, 0, 0);
//     4 of radius 1/6 at (+-2/3, 0, +-1/2)  (Descartes: curvature -1 + 2 + 3 + 2 sqrt(1) = 6).
//   volume_ratio = 2/8 + 2/27 + 4/216 = 0.342593.  Unbonded, 8 bodies.
//
//   "ciantia14" (Ciantia et al. 2015, Geotechnique 65(2):91; seed Fig. 2.12d; REFERENCES.md 5):
//   6 spheres of radius r1 = 1/(1 + sqrt2) at distance 1 - r1 on +-x, +-y, +-z (neighbours
//   tangent: sqrt2 (1 - r1) = 2 r1), and 8 of radius r2 on the diagonals (+-1,+-1,+-1)/sqrt3 at
//   distance 1 - r2, tangent to the mother and to three large spheres.  With d1 = 1 - r1 and
//   s = 2 d1 / sqrt3, the tangency |(t,t,t) - (d1,0,0)| = r1 + r2 with t = (1 - r2)/sqrt3 is
//   linear in r2:  r2 = (1 + d1^2 - r1^2 - s) / (2 + 2 r1 - s) = 0.230093.
//   volume_ratio = 6 r1^3 + 8 r2^3 = 0.52386.  A large sphere lies on the local x axis, i.e. on
//   the maximum-force direction (Ciantia's rotation bringing the configuration's axis onto the
//   contact force; by cubic symmetry x, y and z are equivalent).  Unbonded, 14 bodies.
//
// Fragment label of unbonded templates: the half of the sphere centre, z > 0 -> 0, z < 0 -> 1;
// a centre on the plane (lobo_guerrero's and ciantia14's equatorial spheres) goes to 0 if x > 0,
// or x = 0 and y > 0, else 1.  Bodies: a bonded template has one body per fragment (`fragments`
// = 2); an unbonded one has one body per sphere (`fragments` = number of spheres).
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fragdem/core/vec3.hpp"

namespace fragdem::breakage {

struct TemplateSphere {
  Vec3 centre = Vec3::Zero();  // in the local frame [R]
  double radius = 0;           // [R]
  int fragment = 0;            // half: 0 for the z > 0 side, 1 for the z < 0 side
};

struct FragmentTemplate {
  std::string name;  // scenario keyword
  std::vector<TemplateSphere> spheres;
  std::vector<std::pair<int, int>> bonds;  // sphere index pairs (i < j) joined by parallel bonds,
                                           // always within one fragment
  double volume_ratio = 0;                 // sum r^3 [-], retained fraction of the mother volume
  bool bonded = false;                     // true: each fragment is one bonded cluster
  int fragments = 0;                       // number of separate bodies
};

enum class TemplateKind { kHybrid17, kMcDowellDeBono2, kLoboGuerrero8, kCiantia14 };

// "hybrid17" | "mcdowell_de_bono" | "lobo_guerrero" | "ciantia14"
std::optional<TemplateKind> parse_template_kind(std::string_view name);
std::string template_kind_name(TemplateKind kind);

// The template, built once on first use and shared afterwards (read-only, thread-safe).
const FragmentTemplate& fragment_template(TemplateKind kind);

// Two spheres of a template are taken as touching, and bonded when in the same fragment, when
// their gap |ci - cj| - ri - rj is below this [R]; the designed tangencies are exact to ~1e-16.
inline constexpr double kTouchingGap = 1e-9;

struct PlacedSphere {
  Vec3 centre = Vec3::Zero();  // [m]
  double radius = 0;           // [m]
  int fragment = 0;            // copied from the template
};

// The template on a grain of centre c and radius R: local z -> plane_normal, local x -> the
// component of plane_axis normal to plane_normal, both normalised; scaled by R, moved to c.
// Throws std::invalid_argument for R <= 0 or non-finite input, a zero normal, or an axis
// (anti)parallel to the normal (its normal-free part below 1e-9 of its length) or zero.
std::vector<PlacedSphere> place_template(const FragmentTemplate& tmpl, const Vec3& mother_centre,
                                         double mother_radius, const Vec3& plane_normal,
                                         const Vec3& plane_axis);

}  // namespace fragdem::breakage
