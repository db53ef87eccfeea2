#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "fragdem/measure/psd.hpp"
#include "support/units.hpp"

namespace fragdem::measure {
namespace {

using test_support::kMm;

// Four particles: sizes 2, 1, 4, 1 mm with masses 3, 1, 4, 2 kg (total 10).  Sorted and merged:
// 1 mm holds 1 + 2 = 3 kg (30 %), 2 mm 3 kg (60 %), 4 mm 4 kg (100 %).
Psd four_particles() {
  const std::vector<double> size{2 * kMm, 1 * kMm, 4 * kMm, 1 * kMm};
  const std::vector<double> mass{3, 1, 4, 2};
  return Psd::from_particles(size, mass);
}

TEST(Psd, CumulativeMassPercentFinerSortedAndMerged) {
  const Psd psd = four_particles();
  ASSERT_EQ(psd.points().size(), 3u);
  const double want_size[] = {1 * kMm, 2 * kMm, 4 * kMm};
  const double want_percent[] = {30, 60, 100};
  for (int k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(psd.points()[k].size, want_size[k]);
    EXPECT_NEAR(psd.points()[k].percent_passing, want_percent[k], 1e-12);
  }
  EXPECT_DOUBLE_EQ(psd.min_size(), 1 * kMm);
  EXPECT_DOUBLE_EQ(psd.max_size(), 4 * kMm);
}

TEST(Psd, InputOrderDoesNotMatter) {
  const std::vector<double> size{4 * kMm, 1 * kMm, 1 * kMm, 2 * kMm};
  const std::vector<double> mass{4, 2, 1, 3};
  const Psd a = Psd::from_particles(size, mass);
  const Psd b = four_particles();
  ASSERT_EQ(a.points().size(), b.points().size());
  for (std::size_t k = 0; k < a.points().size(); ++k) {
    EXPECT_DOUBLE_EQ(a.points()[k].size, b.points()[k].size);
    EXPECT_NEAR(a.points()[k].percent_passing, b.points()[k].percent_passing, 1e-12);
  }
}

TEST(Psd, PercentPassingIsLinearInLogSize) {
  const Psd psd = four_particles();
  EXPECT_EQ(psd.percent_passing(0.5 * kMm), 0.0);  // below the smallest particle
  EXPECT_NEAR(psd.percent_passing(1 * kMm), 30.0, 1e-12);
  // sqrt(2) mm is half way between 1 and 2 mm in log size: (30 + 60) / 2.
  EXPECT_NEAR(psd.percent_passing(std::sqrt(2.0) * kMm), 45.0, 1e-12);
  // 2^(1/4) of the way from 2 to 4 mm is a quarter of the log interval: 60 + 40/4.
  EXPECT_NEAR(psd.percent_passing(2 * std::pow(2.0, 0.25) * kMm), 70.0, 1e-12);
  EXPECT_EQ(psd.percent_passing(4 * kMm), 100.0);
  EXPECT_EQ(psd.percent_passing(9 * kMm), 100.0);
}

TEST(Psd, DiametersInvertTheCurve) {
  const Psd psd = four_particles();
  EXPECT_DOUBLE_EQ(psd.diameter_at(10.0), 1 * kMm);  // at or below P_0 = 30 %: the first size
  EXPECT_DOUBLE_EQ(psd.diameter_at(30.0), 1 * kMm);
  EXPECT_NEAR(psd.diameter_at(45.0), std::sqrt(2.0) * kMm, 1e-15);
  EXPECT_DOUBLE_EQ(psd.diameter_at(60.0), 2 * kMm);
  EXPECT_NEAR(psd.diameter_at(80.0), 2 * std::sqrt(2.0) * kMm, 1e-15);  // half of 60..100
  EXPECT_DOUBLE_EQ(psd.diameter_at(100.0), 4 * kMm);
  EXPECT_NEAR(psd.uniformity(), 2.0, 1e-12);  // D60 / D10 = 2 / 1
  // Inverse of percent_passing inside the curve.
  for (double p = 31; p < 100; p += 7.5)
    EXPECT_NEAR(psd.percent_passing(psd.diameter_at(p)), p, 1e-9);
}

TEST(Psd, TabulatedOneDecadeCurve) {
  // Straight from 0 % at 0.1 mm to 100 % at 1 mm on the log axis: D_p = 0.1 mm * 10^(p/100).
  const Psd psd = Psd::from_points({{0.1 * kMm, 0}, {1 * kMm, 100}});
  EXPECT_NEAR(psd.diameter_at(10) / kMm, 0.1 * std::pow(10.0, 0.1), 1e-12);
  EXPECT_NEAR(psd.diameter_at(15) / kMm, 0.1 * std::pow(10.0, 0.15), 1e-12);
  EXPECT_NEAR(psd.diameter_at(50) / kMm, std::pow(10.0, -0.5), 1e-12);
  EXPECT_NEAR(psd.uniformity(), std::pow(10.0, 0.5), 1e-12);  // 10^0.6 / 10^0.1
  EXPECT_NEAR(psd.percent_passing(0.5 * kMm), 100 * (1 + std::log10(0.5)), 1e-10);
}

TEST(Psd, SieveRetainedFractions) {
  // P = 0, 20, 60, 100 % at 0.25, 0.5, 1, 2 mm.  Sieves 0.25, 0.5, 1 mm retain 20, 40, 40 %.
  const Psd psd =
      Psd::from_points({{0.25 * kMm, 0}, {0.5 * kMm, 20}, {1 * kMm, 60}, {2 * kMm, 100}});
  const std::vector<double> sieves{0.25 * kMm, 0.5 * kMm, 1 * kMm};
  const SieveAnalysis a = psd.sieve(sieves);
  ASSERT_EQ(a.retained.size(), 3u);
  EXPECT_NEAR(a.pan, 0.0, 1e-12);
  EXPECT_NEAR(a.retained[0], 20.0, 1e-12);
  EXPECT_NEAR(a.retained[1], 40.0, 1e-12);
  EXPECT_NEAR(a.retained[2], 40.0, 1e-12);
  // A sieve half way (in log) between 0.5 and 1 mm passes 40 %: it splits 40 into 20 + 20.
  const std::vector<double> mid{0.5 * kMm, std::sqrt(0.5) * kMm, 1 * kMm};
  const SieveAnalysis b = psd.sieve(mid);
  EXPECT_NEAR(b.pan, 20.0, 1e-12);
  EXPECT_NEAR(b.retained[0], 20.0, 1e-12);
  EXPECT_NEAR(b.retained[1], 20.0, 1e-12);
  EXPECT_NEAR(b.retained[2], 40.0, 1e-12);
  EXPECT_NEAR(b.pan + b.retained[0] + b.retained[1] + b.retained[2], 100.0, 1e-12);
}

TEST(Psd, RejectsInvalidInput) {
  const std::vector<double> one{1 * kMm};
  const std::vector<double> two{1 * kMm, 2 * kMm};
  const std::vector<double> zero_size{0.0};
  const std::vector<double> negative{-1.0};
  const std::vector<double> zero_mass{0.0};
  const std::vector<double> none;
  EXPECT_THROW(Psd::from_particles(one, two), std::invalid_argument);
  EXPECT_THROW(Psd::from_particles(none, none), std::invalid_argument);
  EXPECT_THROW(Psd::from_particles(zero_size, one), std::invalid_argument);
  EXPECT_THROW(Psd::from_particles(one, negative), std::invalid_argument);
  EXPECT_THROW(Psd::from_particles(one, zero_mass), std::invalid_argument);
  EXPECT_THROW(Psd::from_points({}), std::invalid_argument);
  EXPECT_THROW(Psd::from_points({{2 * kMm, 0}, {1 * kMm, 100}}), std::invalid_argument);
  EXPECT_THROW(Psd::from_points({{1 * kMm, 60}, {2 * kMm, 40}, {3 * kMm, 100}}),
               std::invalid_argument);
  EXPECT_THROW(Psd::from_points({{1 * kMm, 0}, {2 * kMm, 90}}), std::invalid_argument);
  EXPECT_THROW(Psd::from_points({{1 * kMm, -1}, {2 * kMm, 100}}), std::invalid_argument);
  const Psd psd = four_particles();
  EXPECT_THROW((void)psd.diameter_at(101), std::invalid_argument);
  EXPECT_THROW((void)psd.sieve(none), std::invalid_argument);
  const std::vector<double> unsorted{2 * kMm, 1 * kMm};
  EXPECT_THROW((void)psd.sieve(unsorted), std::invalid_argument);
}

}  // namespace
}  // namespace fragdem::measure
