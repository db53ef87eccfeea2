// Breakage criteria on contact sets whose stresses are worked out by hand.  With V = 4/3 pi R^3
// and d = 2R, one inward force pair F along an axis adds 2 F R / V = 3 F / (2 pi R^2) to the
// normal stress on that axis (seed eq. 2.16, compression positive).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "fragdem/breakage/criteria.hpp"

namespace fragdem::breakage {
namespace {

using measure::GrainContact;
using measure::GrainStress;

constexpr double kRadius = 0.5e-3;  // [m]
constexpr double kD = 2.0 * kRadius;
constexpr double kF = 10.0;  // [N]
const double kGrainVolume = 4.0 / 3.0 * std::numbers::pi * kRadius * kRadius * kRadius;
const double kPair = 3.0 * kF / (2.0 * std::numbers::pi * kRadius * kRadius);  // 2 F R / V [Pa]
constexpr double kRelTol = 1e-12;                                              // relative

constexpr CriterionKind kAll[] = {CriterionKind::kMaxContactForce, CriterionKind::kMeanStress,
                                  CriterionKind::kOctahedralShear, CriterionKind::kTsoungui,
                                  CriterionKind::kMeanNormalForce};

void add_pair(std::vector<GrainContact>& c, const Vec3& axis, double f) {
  c.push_back({kRadius * axis, -f * axis});  // centroid at the origin, force pointing inward
  c.push_back({-kRadius * axis, f * axis});
}

GrainStress stress_of(const std::vector<GrainContact>& contacts) {
  return measure::grain_stress(Vec3::Zero(), kGrainVolume, contacts);
}

double value(CriterionKind kind, const GrainStress& s) { return criterion_stress(kind, s, kD); }

TEST(BreakageCriteria, DiametralPair) {
  std::vector<GrainContact> c;
  add_pair(c, Vec3::UnitZ(), kF);
  const GrainStress s = stress_of(c);
  // Principal stresses (s, 0, 0) with s = 2 F R / V.
  const double fd2 = kF / (4.0 * kRadius * kRadius);  // F / d^2
  EXPECT_NEAR(value(CriterionKind::kMaxContactForce, s), fd2, kRelTol * fd2);
  EXPECT_NEAR(value(CriterionKind::kMeanNormalForce, s), fd2, kRelTol * fd2);
  EXPECT_NEAR(value(CriterionKind::kMeanStress, s), kPair / 3.0, kRelTol * kPair);
  // (s - 3 * 0) / 2.
  EXPECT_NEAR(value(CriterionKind::kTsoungui, s), kPair / 2.0, kRelTol * kPair);
  // (1/3) sqrt(s^2 + 0 + s^2) = sqrt(2) s / 3.
  EXPECT_NEAR(value(CriterionKind::kOctahedralShear, s), std::sqrt(2.0) * kPair / 3.0,
              kRelTol * kPair);
}

TEST(BreakageCriteria, IsotropicCompression) {
  std::vector<GrainContact> c;
  add_pair(c, Vec3::UnitX(), kF);
  add_pair(c, Vec3::UnitY(), kF);
  add_pair(c, Vec3::UnitZ(), kF);
  const GrainStress s = stress_of(c);
  const double fd2 = kF / (kD * kD);
  EXPECT_NEAR(value(CriterionKind::kMeanStress, s), kPair, kRelTol * kPair);  // p = s
  EXPECT_NEAR(value(CriterionKind::kOctahedralShear, s), 0.0, 1e-10 * kPair);
  // (s - 3 s) / 2 = -s: isotropic compression puts the centre in compression, no tension.
  EXPECT_NEAR(value(CriterionKind::kTsoungui, s), -kPair, 1e-10 * kPair);
  EXPECT_NEAR(value(CriterionKind::kMaxContactForce, s), fd2, kRelTol * fd2);
  EXPECT_NEAR(value(CriterionKind::kMeanNormalForce, s), fd2, kRelTol * fd2);
  // A negative criterion stress never reaches a positive strength.
  EXPECT_FALSE(should_break(CriterionKind::kTsoungui, s, kD, 1.0, 0.0));
}

TEST(BreakageCriteria, TwoUnequalPairsSeparateMaxFromMean) {
  // F along z and F/4 along x: sigma = diag(s/4, 0, s), principal (s, s/4, 0).
  std::vector<GrainContact> c;
  add_pair(c, Vec3::UnitZ(), kF);
  add_pair(c, Vec3::UnitX(), 0.25 * kF);
  const GrainStress s = stress_of(c);
  const double d2 = kD * kD;
  EXPECT_NEAR(value(CriterionKind::kMaxContactForce, s), kF / d2, kRelTol * kF / d2);
  EXPECT_NEAR(value(CriterionKind::kMeanNormalForce, s), 0.625 * kF / d2, kRelTol * kF / d2);
  EXPECT_NEAR(value(CriterionKind::kMeanStress, s), 1.25 * kPair / 3.0, kRelTol * kPair);
  EXPECT_NEAR(value(CriterionKind::kTsoungui, s), 0.5 * kPair, kRelTol * kPair);
  // (1/3) sqrt((3/4)^2 + (1/4)^2 + 1) s = sqrt(26) s / 12.
  EXPECT_NEAR(value(CriterionKind::kOctahedralShear, s), std::sqrt(26.0) * kPair / 12.0,
              kRelTol * kPair);
}

TEST(BreakageCriteria, TsounguiGrowsWithLateralTension) {
  // F compresses along z, F/2 pulls along x: principal (s, 0, -s/2).
  std::vector<GrainContact> c;
  add_pair(c, Vec3::UnitZ(), kF);
  add_pair(c, Vec3::UnitX(), -0.5 * kF);
  const GrainStress s = stress_of(c);
  // (s - 3 (-s/2)) / 2 = 5 s / 4, larger than the s / 2 of the lone diametral pair.
  EXPECT_NEAR(value(CriterionKind::kTsoungui, s), 1.25 * kPair, kRelTol * kPair);
  // Normal forces F, F, -F/2, -F/2: max F, mean F/4.
  const double d2 = kD * kD;
  EXPECT_NEAR(value(CriterionKind::kMaxContactForce, s), kF / d2, kRelTol * kF / d2);
  EXPECT_NEAR(value(CriterionKind::kMeanNormalForce, s), 0.25 * kF / d2, kRelTol * kF / d2);
  EXPECT_NEAR(value(CriterionKind::kMeanStress, s), kPair / 6.0, kRelTol * kPair);
}

TEST(BreakageCriteria, ReadsTheGivenPrincipalStresses) {
  // Independent of grain_stress: principal (5, 2, -1) MPa.
  GrainStress s;
  s.sigma = Vec3(5e6, 2e6, -1e6).asDiagonal();
  s.principal = Vec3(5e6, 2e6, -1e6);
  s.max_normal_force = 3.0;
  s.mean_normal_force = 1.5;
  EXPECT_NEAR(value(CriterionKind::kMeanStress, s), 2e6, 1e-6);
  EXPECT_NEAR(value(CriterionKind::kTsoungui, s), 4e6, 1e-6);  // (5 + 3) / 2
  EXPECT_NEAR(value(CriterionKind::kOctahedralShear, s), std::sqrt(54.0) / 3.0 * 1e6, 1e-6);
  EXPECT_NEAR(criterion_stress(CriterionKind::kMaxContactForce, s, 2e-3), 3.0 / 4e-6, 1e-6);
  EXPECT_NEAR(criterion_stress(CriterionKind::kMeanNormalForce, s, 2e-3), 1.5 / 4e-6, 1e-6);
}

TEST(BreakageCriteria, BreaksAtStrengthAndAboveMinimumSize) {
  GrainStress s;
  s.max_normal_force = 8.0;  // F_max / d^2 = 8 / 2^2 = 2 Pa exactly
  const CriterionKind k = CriterionKind::kMaxContactForce;
  EXPECT_TRUE(should_break(k, s, 2.0, 2.0, 0.0));  // equal: breaks (>=)
  EXPECT_TRUE(should_break(k, s, 2.0, 1.9, 0.0));
  EXPECT_FALSE(should_break(k, s, 2.0, 2.0 * (1 + 1e-12), 0.0));
  EXPECT_TRUE(should_break(k, s, 2.0, 2.0, 2.0));                 // d = d_min may break
  EXPECT_FALSE(should_break(k, s, 2.0, 2.0, 2.0 * (1 + 1e-12)));  // smaller than d_min never
  EXPECT_FALSE(should_break(k, GrainStress{}, 2.0, 1e-30, 0.0));  // unloaded grain
}

TEST(BreakageCriteria, InvalidArgumentsThrow) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const GrainStress s;
  for (const CriterionKind k : kAll) {
    for (const double bad_d : {0.0, -1e-3, nan}) {
      EXPECT_THROW(criterion_stress(k, s, bad_d), std::invalid_argument);
      EXPECT_THROW(should_break(k, s, bad_d, 1.0, 0.0), std::invalid_argument);
    }
    for (const double bad_strength : {0.0, -1.0, nan}) {
      EXPECT_THROW(should_break(k, s, kD, bad_strength, 0.0), std::invalid_argument);
    }
    for (const double bad_min : {-1e-3, nan}) {
      EXPECT_THROW(should_break(k, s, kD, 1.0, bad_min), std::invalid_argument);
    }
  }
}

TEST(BreakageCriteria, NamesRoundTrip) {
  for (const CriterionKind k : kAll) EXPECT_EQ(parse_criterion(criterion_name(k)), k);
  EXPECT_EQ(criterion_name(CriterionKind::kMaxContactForce), "max_contact_force");
  EXPECT_EQ(criterion_name(CriterionKind::kMeanStress), "mean_stress");
  EXPECT_EQ(criterion_name(CriterionKind::kOctahedralShear), "octahedral_shear");
  EXPECT_EQ(criterion_name(CriterionKind::kTsoungui), "tsoungui");
  EXPECT_EQ(criterion_name(CriterionKind::kMeanNormalForce), "mean_normal_force");
  for (const char* unknown : {"", "Max_Contact_Force", "max contact force", "tsoungui ", "q"}) {
    EXPECT_FALSE(parse_criterion(unknown).has_value()) << '"' << unknown << '"';
  }
}

}  // namespace
}  // namespace fragdem::breakage
