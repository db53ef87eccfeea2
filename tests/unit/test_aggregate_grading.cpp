// Grading and placement: seed eq. 6.11 by hand, the eta iteration's fraction against a brute
// force recount on a lattice packing, non-overlap, rotations uniform, reproducibility.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fragdem/core/random.hpp"
#include "fragdem/genesis/concrete_specimen.hpp"
#include "fragdem/genesis/synthetic_aggregates.hpp"

namespace fragdem::genesis {

namespace {

const std::vector<AggregateTemplate>& templates() {
  static const auto t = [] {
    std::vector<AggregateTemplate> out;
    for (auto& s : synthetic_aggregates(6, 11)) out.push_back(s.shape);
    return out;
  }();
  return t;
}

// Simple cubic lattice in a cylinder R = 20 mm, H = 40 mm, spacing 1 mm, radii 0.3-0.5 mm.
struct Packing {
  std::vector<Vec3> x;
  std::vector<double> r;
};
const Packing& packing() {
  static const Packing p = [] {
    Packing q;
    auto rng = fragdem::random_stream(5, "test packing");
    for (double z = 0.5e-3; z < 40e-3; z += 1e-3)
      for (double y = -19.5e-3; y < 20e-3; y += 1e-3)
        for (double x = -19.5e-3; x < 20e-3; x += 1e-3) {
          if (x * x + y * y > 20e-3 * 20e-3) continue;
          q.x.emplace_back(x, y, z);
          q.r.push_back(0.3e-3 + 0.2e-3 * fragdem::uniform01(rng));
        }
    return q;
  }();
  return p;
}

ConcreteOptions options() {
  ConcreteOptions o;
  o.region = FillCylinder{Vec3::Zero(), 20e-3, 40e-3};
  o.grading = {{4e-3, 6.3e-3, 8e-3}, {0, 50, 100}};
  return o;
}

}  // namespace

TEST(AggregateGrading, Eq611CountsByHand) {
  // V_t = 1e-3 m^3, eta = 0.4, kbar = 0.5; fractions 5-10 mm (40 %) and 10-20 mm (60 %):
  // E[d^3] = (d1 + d2)(d1^2 + d2^2) / 4 = 468.75 and 3750 mm^3, V_i = 234.375 and 1875 mm^3,
  // n_1 = 1e-3 * 0.4 * 0.4 / 234.375e-9 = 682.67 -> 683, n_2 = 1e-3 * 0.4 * 0.6 / 1875e-9 = 128.
  const GradingCurve g{{5e-3, 10e-3, 20e-3}, {0, 40, 100}};
  const auto f = fraction_counts(g, 1e-3, 0.4, 0.5);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_NEAR(f[0].mean_volume, 234.375e-9, 1e-18);
  EXPECT_NEAR(f[0].expected, 682.6666667, 1e-6);
  EXPECT_EQ(f[0].count, 683u);
  EXPECT_NEAR(f[1].mean_volume, 1875e-9, 1e-17);
  EXPECT_NEAR(f[1].expected, 128.0, 1e-9);
  EXPECT_EQ(f[1].count, 128u);
  EXPECT_DOUBLE_EQ(f[1].share, 0.6);

  EXPECT_THROW(validate_grading({{5e-3, 4e-3}, {0, 100}}), std::invalid_argument);
  EXPECT_THROW(validate_grading({{5e-3, 10e-3}, {10, 100}}), std::invalid_argument);
  EXPECT_THROW(validate_grading({{5e-3, 10e-3, 20e-3}, {0, 60, 50}}), std::invalid_argument);
  try {
    validate_grading({{5e-3, 10e-3, 20e-3}, {0, 60, 90}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("row 3"), std::string::npos) << e.what();
  }
}

TEST(AggregateGrading, MeanVolumeFactorAveragesTemplates) {
  const auto& t = templates();
  double sum = 0, sum_eq = 0;
  for (const auto& a : t) {
    sum += a.volume;
    sum_eq += std::numbers::pi / 6;  // V / d_eq^3 is pi/6 for any shape
  }
  EXPECT_NEAR(mean_volume_factor(t, SizeMeasure::kSieve), sum / t.size(), 1e-14);
  EXPECT_NEAR(mean_volume_factor(t, SizeMeasure::kEquivalentDiameter), sum_eq / t.size(), 1e-12);
}

TEST(AggregateGrading, EtaIterationHitsTargetOnLatticePacking) {
  const Packing& p = packing();
  const ConcreteOptions o = options();
  const AggregateFit fit = fit_aggregates(p.x, p.r, templates(), o, 2024);
  const double phi = fit.labels.volume_fraction();
  EXPECT_NEAR(phi, 0.45, 0.01 * 0.45);
  EXPECT_GE(fit.steps.size(), 1u);
  EXPECT_DOUBLE_EQ(fit.steps.back().volume_fraction, phi);

  // Independent recount: the fraction re-summed from the labels, and every 4th sphere's label
  // against every aggregate in placement order (no grid, no prefilter).
  const AggregateSet& a = fit.aggregates;
  double in = 0, all = 0;
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    const double v = std::pow(p.r[i], 3);
    all += v;
    if (fit.labels.label[i] >= 0) in += v;
    if (i % 4 != 0) continue;
    int first = -1;
    for (std::size_t k = 0; k < a.count() && first < 0; ++k) {
      const Vec3 q = a.rotation[k].transpose() * (p.x[i] - a.centre[k]) / a.scale[k];
      if (templates()[a.shape[k]].contains(q)) first = static_cast<int>(k);
    }
    ASSERT_EQ(fit.labels.label[i], first) << "sphere " << i;
  }
  EXPECT_NEAR(phi, in / all, 1e-12);

  // Equivalent spheres do not overlap; sizes lie in their fractions; rotations are proper.
  for (std::size_t k = 0; k < a.count(); ++k) {
    const double rk = 0.5 * a.scale[k] * templates()[a.shape[k]].equivalent_diameter();
    const auto& f = o.grading.sieve;
    EXPECT_GE(a.size[k], f[a.fraction[k]]);
    EXPECT_LE(a.size[k], f[a.fraction[k] + 1u]);
    EXPECT_NEAR(a.rotation[k].determinant(), 1, 1e-12);
    for (std::size_t j = 0; j < k; ++j) {
      const double rj = 0.5 * a.scale[j] * templates()[a.shape[j]].equivalent_diameter();
      ASSERT_GE((a.centre[k] - a.centre[j]).norm(), rk + rj - 1e-12);
    }
  }
  // Reproducible.
  const AggregateFit again = fit_aggregates(p.x, p.r, templates(), o, 2024);
  EXPECT_EQ(again.labels.label, fit.labels.label);
}

TEST(AggregateGrading, InsideBoundaryKeepsHullsInTheRegion) {
  ConcreteOptions o = options();
  o.placement.boundary = AggregateBoundary::kInside;
  o.target_fraction = 0.30;
  const auto f = fraction_counts(o.grading, region_volume(o.region), 0.3,
                                 mean_volume_factor(templates(), SizeMeasure::kSieve));
  const AggregateSet a = place_aggregates(o.region, f, templates(), o.placement, 9);
  EXPECT_GT(a.count(), 50u);
  for (std::size_t k = 0; k < a.count(); ++k) {
    for (const Vec3& v : templates()[a.shape[k]].vertices) {
      const Vec3 x = a.centre[k] + a.scale[k] * (a.rotation[k] * v);
      ASSERT_LE(x.head<2>().norm(), 20e-3 + 1e-12);
      ASSERT_GE(x.z(), -1e-12);
      ASSERT_LE(x.z(), 40e-3 + 1e-12);
    }
  }
}

TEST(AggregateGrading, UnreachableTargetIsAClearError) {
  ConcreteOptions o = options();
  o.target_fraction = 0.75;  // beyond random sequential addition of spheres
  o.placement.max_attempts = 200;
  try {
    fit_aggregates(packing().x, packing().r, templates(), o, 1);
    FAIL() << "no error";
  } catch (const AggregateFitError& e) {
    EXPECT_NE(std::string(e.what()).find("jammed"), std::string::npos) << e.what();
    EXPECT_FALSE(e.steps().empty());
  }
}

TEST(AggregateGrading, RandomRotationsAreUniform) {
  auto rng = fragdem::random_stream(1, "rotations");
  const int n = 20000;
  Vec3 mean = Vec3::Zero();
  Mat3 second = Mat3::Zero();
  for (int i = 0; i < n; ++i) {
    const Vec3 e = random_rotation(rng) * Vec3::UnitZ();
    mean += e / n;
    second += e * e.transpose() / n;
  }
  // A uniform direction has mean 0 and second moment I / 3; sd of each estimate ~ 0.004.
  EXPECT_LT(mean.norm(), 0.02);
  EXPECT_LT((second - Mat3::Identity() / 3).cwiseAbs().maxCoeff(), 0.015);
}

}  // namespace fragdem::genesis
