// Synthetic crushed-rock aggregate shapes, standing in for the seed's 20 X-ray scans (sec.
// 6.3.3) that are not available.  Reproducible from a seed; the command `fragdem aggregates`
// (run/aggregate_command.hpp) writes them as PLY files.
//
// Shape classes after Zingg (1935), from the box edges a >= b >= c (genesis/min_box.hpp):
//   elongation EI = b/a, flatness FI = c/b, threshold 2/3 on each:
//   equant EI > 2/3, FI > 2/3;  elongated (prolate) EI < 2/3, FI > 2/3;
//   flat (oblate) EI > 2/3, FI < 2/3;  bladed EI < 2/3, FI < 2/3.
// Template k gets class kPattern[k mod 10] = equant x5, elongated x2, flat x2, bladed x1 per ten:
// crushed granite is mostly cubical, with a minority of flaky and elongated pieces (the reason
// EN 933-3 and EN 933-4 limit them); EI and FI are drawn uniformly from the class's box
//   equant EI, FI in [0.70, 0.95];  elongated EI in [0.45, 0.62], FI in [0.70, 0.92];
//   flat EI in [0.70, 0.92], FI in [0.40, 0.60];  bladed EI in [0.48, 0.62], FI in [0.45, 0.60],
// kept clear of 2/3 so the class survives the cuts below, and above 0.4 (a/c <= 1/(0.45*0.40)):
// thinner slivers are screened out of concrete aggregate.
//
// Shape of one template (all draws from random_stream(seed, "synthetic aggregates")):
//   1. N = 400..700 directions u uniform on the unit sphere;
//   2. a lumpy radius r(u) = 1 + sum_j A_j exp(-(1 - u.c_j) / w_j^2) + e, with 8 bumps of
//      random centres c_j, amplitude A_j in [-0.12, 0.12], width w_j in [0.3, 0.6], and a
//      surface roughness e in [-0.01, 0.01];
//   3. the points r(u) (a u_x, b u_y, c u_z) of a perturbed ellipsoid, a = 10 mm, b = EI a,
//      c = FI b;
//   4. 5..10 fracture planes: random unit normal n, offset h = s (0.70 + 0.20 v) where s is the
//      current support max(p.n); every point beyond the plane is projected onto it, which leaves a
//      flat fracture face bounded by sharp edges, as on crushed rock;
//   5. the convex hull (genesis/convex_hull.hpp); its measured EI, FI must fall in the target
//      class, else the template is drawn again (at most 50 times, then the class is dropped
//      for the last draw, counted in `attempts`; rare with the ranges above).
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fragdem/genesis/aggregate_template.hpp"

namespace fragdem::genesis {

enum class ZinggClass { kEquant, kElongated, kFlat, kBladed };

std::string_view zingg_name(ZinggClass c);  // "equant", "elongated", "flat", "bladed"
ZinggClass zingg_class(double elongation, double flatness);

struct SyntheticAggregate {
  std::string name;             // "granite_01", ...
  ZinggClass target;            // class drawn for it
  double drawn_elongation = 0;  // EI of the ellipsoid before cuts [-]
  double drawn_flatness = 0;    // FI of the ellipsoid before cuts [-]
  int cuts = 0;                 // fracture planes
  int attempts = 0;             // draws until the class matched (1 = first)
  std::vector<Vec3> cloud;      // the cut point cloud [mm]
  AggregateTemplate shape;      // its hull, normalised (measured EI, FI, volume factor)
};

// `count` >= 1 templates from `seed`.  Throws std::invalid_argument for count < 1.
std::vector<SyntheticAggregate> synthetic_aggregates(int count, std::uint64_t seed);

}  // namespace fragdem::genesis
