// The Potyondy & Cundall (2004) specimen compaction (lab/compacted_assembly.hpp) checked from
// the returned geometry alone, by brute force and by hand-written contact mechanics:
//  - the stress on every wall, recomputed as k delta summed over the spheres that cross the wall
//    plane (linear law, series rule: a pair of one material of stiffness k_m has k = k_m / 2),
//    and the average stress tensor of the assembly, (1/V) sum_c f_c (x) l_c over all contacts,
//    are within 5 % of sigma0 on every axis;
//  - no sphere has fewer than 3 contacts (every pair tested, wall contacts counted), and the
//    rattlers removed to get there are a few % (a jammed frictionless packing has 2-5 %,
//    more along walls);
//  - the radii lie in the requested band times the reported uniform scale, and the porosity is
//    that of a dense random packing away from the walls, less the rattlers removed;
//  - a seed reproduces the assembly bit for bit; another seed gives another.
// The mortar of seed sec. 6.3.2: R_min = 1 mm, R_max / R_min = 1.66, n0 = 35 %, sigma0 = 1 % of
// UCS 61.42 MPa, a contact stiffness of the order of 4 R E (E = 36.8 GPa).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "fragdem/lab/compacted_assembly.hpp"

namespace fragdem::lab {
namespace {

constexpr double kSigma0 = 0.6142e6;  // [Pa]
constexpr double kMaterialKn = 3e8;   // [N/m]; a pair: 1.5e8 N/m

CompactionSpec mortar_spec(double edge, std::uint64_t seed) {
  CompactionSpec s;
  s.box_hi = Vec3(edge, edge, edge);
  s.r_min = 1e-3;
  s.radius_ratio = 1.66;
  s.porosity = 0.35;
  s.target_stress = kSigma0;
  s.material.law = world::LawKind::kLinear;
  s.material.density = 2400;
  s.material.kn = kMaterialKn;
  s.material.ks = kMaterialKn / 6;
  s.seed = seed;
  return s;
}

const CompactedAssembly& mortar() {
  static const CompactedAssembly a = compacted_assembly(mortar_spec(0.024, 3));  // ~900 spheres
  return a;
}

// Contacts of every sphere, by brute force over all pairs and the six planes of the box.
std::vector<int> contact_counts(const CompactedAssembly& a) {
  const std::size_t n = a.centres.size();
  std::vector<int> c(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j)
      if ((a.centres[i] - a.centres[j]).norm() < a.radii[i] + a.radii[j]) {
        ++c[i];
        ++c[j];
      }
    for (int axis = 0; axis < 3; ++axis) {
      c[i] += a.centres[i][axis] - a.box_lo[axis] < a.radii[i];
      c[i] += a.box_hi[axis] - a.centres[i][axis] < a.radii[i];
    }
  }
  return c;
}

void SettlesWithinItsBudget() {
  const auto& a = mortar();
  // `converged` also requires no floater (see LeavesNoFloaters): the stress stages must end
  // well within the step budget.
  EXPECT_LT(a.steps, CompactionSpec{}.max_steps / 10);
  EXPECT_EQ(a.centres.size(), a.radii.size());
  EXPECT_EQ(a.centres.size() + a.removed_floaters, a.placed);
  EXPECT_GT(a.placed, 800u);
}

void EveryWallCarriesTheTargetStress() {
  const auto& a = mortar();
  const double k = 0.5 * kMaterialKn;  // two springs k_m in series
  const Vec3 e = a.box_hi - a.box_lo;
  for (int axis = 0; axis < 3; ++axis) {
    const double area = e[(axis + 1) % 3] * e[(axis + 2) % 3];
    double f_lo = 0, f_hi = 0;
    for (std::size_t i = 0; i < a.centres.size(); ++i) {
      f_lo += k * std::max(0.0, a.radii[i] - (a.centres[i][axis] - a.box_lo[axis]));
      f_hi += k * std::max(0.0, a.radii[i] - (a.box_hi[axis] - a.centres[i][axis]));
    }
    EXPECT_NEAR(f_lo / area, kSigma0, 0.05 * kSigma0) << "axis " << axis << " low wall";
    EXPECT_NEAR(f_hi / area, kSigma0, 0.05 * kSigma0) << "axis " << axis << " high wall";
    // The reported values are the engine's measurement of the same forces.
    EXPECT_NEAR(a.wall_stress[2 * axis], f_lo / area, 0.01 * kSigma0);
    EXPECT_NEAR(a.wall_stress[2 * axis + 1], f_hi / area, 0.01 * kSigma0);
  }
}

void AverageStressTensorIsIsotropicSigma0() {
  // sigma = (1/V) sum_c f_c (x) l_c (Christoffersen et al. 1981), compression positive: for a
  // pair, f = k delta along the unit normal and l the centre-to-centre vector; for a wall
  // contact, l from the centre to the contact point.
  const auto& a = mortar();
  const double k = 0.5 * kMaterialKn;
  Mat3 s = Mat3::Zero();
  const std::size_t n = a.centres.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const Vec3 d = a.centres[j] - a.centres[i];
      const double dist = d.norm();
      const double overlap = a.radii[i] + a.radii[j] - dist;
      if (overlap > 0) s += k * overlap * (d / dist) * d.transpose();
    }
    for (int axis = 0; axis < 3; ++axis) {
      const double lo = a.radii[i] - (a.centres[i][axis] - a.box_lo[axis]);
      const double hi = a.radii[i] - (a.box_hi[axis] - a.centres[i][axis]);
      // The branch to the contact point has length R - delta / 2 along the axis.
      if (lo > 0) s(axis, axis) += k * lo * (a.radii[i] - 0.5 * lo);
      if (hi > 0) s(axis, axis) += k * hi * (a.radii[i] - 0.5 * hi);
    }
  }
  const Vec3 e = a.box_hi - a.box_lo;
  s /= e.x() * e.y() * e.z();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(s(r, c), r == c ? kSigma0 : 0.0, 0.05 * kSigma0) << "component " << r << c;
}

void LeavesNoFloaters() {
  const auto& a = mortar();
  const auto c = contact_counts(a);
  EXPECT_EQ(std::count_if(c.begin(), c.end(), [](int v) { return v < 3; }), 0);
  EXPECT_EQ(a.floaters, 0u);
  EXPECT_TRUE(a.converged);
  // Rattlers removed: a few % of a box ~9 diameters wide, most of them along its walls.
  EXPECT_LT(static_cast<double>(a.removed_floaters), 0.08 * static_cast<double>(a.placed));
}

void ADenseContactNetwork() {
  const auto& a = mortar();
  const auto c = contact_counts(a);
  // A dense frictionless packing: about 6 contacts per sphere (isostatic), fewer by the box.
  std::size_t pairs2 = 0;
  for (int v : c) pairs2 += static_cast<std::size_t>(v);
  const double z = (static_cast<double>(pairs2) - static_cast<double>(a.wall_contacts)) /
                   static_cast<double>(c.size());
  EXPECT_NEAR(z, a.coordination, 1e-12);
  EXPECT_GT(z, 4.5);
  EXPECT_LT(z, 7.0);
}

void RadiiStayInTheBandAndThePackingIsDense() {
  const auto& a = mortar();
  const auto [lo, hi] = std::minmax_element(a.radii.begin(), a.radii.end());
  EXPECT_NEAR(a.r_min, 1e-3 * a.radius_scale, 1e-15);
  EXPECT_NEAR(a.r_max / a.r_min, 1.66, 1e-12);
  EXPECT_GE(*lo, a.r_min * (1 - 1e-12));
  EXPECT_LE(*hi, a.r_max * (1 + 1e-12));
  // Drawn across the band, not bunched at one end.
  EXPECT_LT(*lo, 1.05 * a.r_min);
  EXPECT_GT(*hi, 0.95 * a.r_max);
  double solid = 0;
  for (double r : a.radii) solid += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const Vec3 e = a.box_hi - a.box_lo;
  const double n = 1 - solid / (e.x() * e.y() * e.z());
  EXPECT_NEAR(n, a.porosity, 1e-12);
  // The box is only ~9 diameters wide: the layers along the walls are looser.  Away from them
  // (two largest diameters in), sampled on a grid, the packing is that of a dense random
  // packing of frictionless spheres.
  const double margin = 4.0 * a.r_max;
  const int m = 40;
  std::size_t inside = 0;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k) {
        Vec3 q;
        for (int ax = 0; ax < 3; ++ax) {
          const int idx = ax == 0 ? i : (ax == 1 ? j : k);
          q[ax] = a.box_lo[ax] + margin + (idx + 0.5) / m * (e[ax] - 2 * margin);
        }
        for (std::size_t s = 0; s < a.centres.size(); ++s)
          if ((q - a.centres[s]).squaredNorm() < a.radii[s] * a.radii[s]) {
            ++inside;
            break;
          }
      }
  const double n_core = 1.0 - static_cast<double>(inside) / (m * m * m);
  EXPECT_GT(n, n_core);
  // A dense random packing of frictionless spheres is 0.36-0.38 porous; the rattlers removed
  // (LeavesNoFloaters) leave their volume empty, the share removed times the solid fraction.
  const double removed = static_cast<double>(a.removed_floaters) / static_cast<double>(a.placed);
  EXPECT_GT(n_core, 0.33);
  EXPECT_LT(n_core, 0.39 + 0.63 * removed);
  EXPECT_LT(n, 0.44 + 0.63 * removed);
}

void ASeedReproducesTheAssembly() {
  const auto& a = mortar();
  const auto b = compacted_assembly(mortar_spec(0.024, 3));
  ASSERT_EQ(a.centres.size(), b.centres.size());
  for (std::size_t i = 0; i < a.centres.size(); ++i) {
    EXPECT_EQ(a.centres[i], b.centres[i]);
    EXPECT_EQ(a.radii[i], b.radii[i]);
  }
  EXPECT_EQ(a.steps, b.steps);
  auto other = mortar_spec(0.024, 4);
  other.max_steps = 1;  // the radii are drawn before any step
  const auto c = compacted_assembly(other);
  EXPECT_NE(a.radii, c.radii);
}

}  // namespace

// One ctest case for all the checks: ctest runs every case in its own process, and each
// would otherwise repeat the runs the checks share.
TEST(CompactedAssembly, MortarBoxMeetsTheGenesisRequirements) {
  {
    SCOPED_TRACE("SettlesWithinItsBudget");
    SettlesWithinItsBudget();
  }
  {
    SCOPED_TRACE("EveryWallCarriesTheTargetStress");
    EveryWallCarriesTheTargetStress();
  }
  {
    SCOPED_TRACE("AverageStressTensorIsIsotropicSigma0");
    AverageStressTensorIsIsotropicSigma0();
  }
  {
    SCOPED_TRACE("LeavesNoFloaters");
    LeavesNoFloaters();
  }
  {
    SCOPED_TRACE("ADenseContactNetwork");
    ADenseContactNetwork();
  }
  {
    SCOPED_TRACE("RadiiStayInTheBandAndThePackingIsDense");
    RadiiStayInTheBandAndThePackingIsDense();
  }
  {
    SCOPED_TRACE("ASeedReproducesTheAssembly");
    ASeedReproducesTheAssembly();
  }
}

}  // namespace fragdem::lab
