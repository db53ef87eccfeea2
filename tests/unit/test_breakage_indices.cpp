#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "fragdem/measure/breakage_indices.hpp"
#include "support/units.hpp"

namespace fragdem::measure {
namespace {

using test_support::kMm;

// One decade, straight on the log axis: 0 % at 0.1 mm to 100 % at 1 mm, so F(x) = x + 1 with
// x = log10(d / 1 mm), slope one per decade.
Psd one_decade(double factor = 1.0) {
  return Psd::from_points({{0.1 * kMm * factor, 0}, {1 * kMm * factor, 100}});
}

// The fractal ultimate PSD F_u = (d / d_M)^(3 - alpha), tabulated densely from d_m to d_M.
Psd tabulated_fractal(double d_min, double d_max, double alpha, int n) {
  std::vector<PsdPoint> p;
  for (int i = 0; i <= n; ++i) {
    const double d = d_min * std::pow(d_max / d_min, static_cast<double>(i) / n);
    p.push_back({i == n ? d_max : d, i == n ? 100.0 : 100 * std::pow(d / d_max, 3 - alpha)});
  }
  return Psd::from_points(p);
}

TEST(HardinBreakage, UniformLogShiftAboveTheCutoff) {
  // Halving every size shifts the curve by log10(2) along x: the band between the two parallel
  // lines has area log10(2) x 1.  With the cutoff at 0.01 mm (x_c = -2), below both curves,
  // B_p = (area of 1 - F0 from x = -2 to -1) + (triangle from -1 to 0) = 1 + 0.5.
  const HardinBreakage h = hardin_breakage(one_decade(), one_decade(0.5), 0.01 * kMm);
  EXPECT_NEAR(h.potential, 1.5, 1e-12);
  EXPECT_NEAR(h.total, std::log10(2.0), 1e-12);
  EXPECT_NEAR(h.relative, std::log10(2.0) / 1.5, 1e-12);
}

TEST(HardinBreakage, SizesBelowTheNo200SieveDoNotCount) {
  // Default cutoff 0.074 mm.  B_p = log10(0.1/0.074) + 0.5.  The shifted curve starts at 0.05 mm;
  // the triangle of it left of x_c, (x_c - log10 0.05)^2 / 2, is cut off the band log10(2).
  const HardinBreakage h = hardin_breakage(one_decade(), one_decade(0.5));
  const double potential = std::log10(0.1 / 0.074) + 0.5;
  const double total = std::log10(2.0) - 0.5 * std::pow(std::log10(0.074 / 0.05), 2);
  EXPECT_NEAR(h.potential, potential, 1e-12);
  EXPECT_NEAR(h.total, total, 1e-12);
  EXPECT_NEAR(h.relative, total / potential, 1e-12);
}

TEST(HardinBreakage, NoneAndComplete) {
  EXPECT_NEAR(hardin_breakage(one_decade(), one_decade()).relative, 0.0, 1e-14);
  // Everything crushed below 0.074 mm: the current curve is 1 above the cutoff, B_t = B_p.
  const Psd fines = Psd::from_points({{0.01 * kMm, 0}, {0.05 * kMm, 100}});
  EXPECT_NEAR(hardin_breakage(one_decade(), fines).relative, 1.0, 1e-12);
  EXPECT_THROW(hardin_breakage(fines, fines), std::invalid_argument);  // no B_p
  EXPECT_THROW(hardin_breakage(one_decade(), fines, 0.0), std::invalid_argument);
}

TEST(EinavBreakage, InitialGivesZeroUltimateGivesOne) {
  const double d_max = 1 * kMm, d_min = 0.01 * kMm, alpha = 2.5;
  const Psd initial = Psd::from_points({{0.5 * kMm, 0}, {d_max, 100}});
  // Linear interpolation of the fractal on 4000 log steps: relative error ~ (k h)^2 / 8 < 1e-7.
  const Psd ultimate = tabulated_fractal(d_min, d_max, alpha, 4000);
  for (const SizeAxis axis : {SizeAxis::kLog10, SizeAxis::kLinear}) {
    EXPECT_NEAR(einav_breakage(initial, initial, alpha, d_min, axis), 0.0, 1e-14);
    EXPECT_NEAR(einav_breakage(initial, ultimate, alpha, d_min, axis), 1.0, 1e-5);
  }
}

TEST(EinavBreakage, MixtureOfInitialAndUltimateReturnsItsWeight) {
  // Einav's grading F = (1 - B) F0 + B F_u: the area ratio gives B on either size axis.
  const double d_max = 1 * kMm, d_min = 0.01 * kMm, alpha = 2.5, b = 0.3;
  const Psd initial = Psd::from_points({{0.5 * kMm, 0}, {d_max, 100}});
  const Psd ultimate = tabulated_fractal(d_min, d_max, alpha, 4000);
  std::vector<PsdPoint> mix;
  for (const PsdPoint& u : ultimate.points())
    mix.push_back({u.size, (1 - b) * initial.percent_passing(u.size) + b * u.percent_passing});
  mix.back().percent_passing = 100;
  const Psd current = Psd::from_points(mix);
  EXPECT_NEAR(einav_breakage(initial, current, alpha, d_min, SizeAxis::kLog10), b, 1e-5);
  EXPECT_NEAR(einav_breakage(initial, current, alpha, d_min, SizeAxis::kLinear), b, 1e-5);
}

TEST(EinavBreakage, HandComputedAreas) {
  // Initial: one size, 1 mm.  Current: 50 % at 0.5 mm rising to 100 % at 1 mm (log-linear), 0
  // below 0.5 mm.  d_m = 0.01 mm, alpha = 2.5, q = d_m/d_M = 0.01.
  const Psd initial = Psd::from_points({{1 * kMm, 100}});
  const Psd current = Psd::from_points({{0.5 * kMm, 50}, {1 * kMm, 100}});
  // Log axis: int F dx = log10(2) (0.5 + 1)/2 (trapezoid);
  // ultimate int (d/d_M)^0.5 dx = (1 - q^0.5) / (0.5 ln 10).
  const double log_b = 0.75 * std::log10(2.0) / ((1 - 0.1) / (0.5 * std::numbers::ln10));
  EXPECT_NEAR(einav_breakage(initial, current, 2.5, 0.01 * kMm), log_b, 1e-12);
  // Linear axis (mm): F = 0.5 + 0.5 ln(d/0.5)/ln 2 on [0.5, 1]; int F dd = 0.25 + (0.5/ln 2)
  // (ln 2 - 0.5) = 0.75 - 0.25/ln 2;  ultimate int (d/d_M)^0.5 dd = (1 - q^1.5)/1.5.
  const double lin_b = (0.75 - 0.25 / std::numbers::ln2) / ((1 - 0.001) / 1.5);
  EXPECT_NEAR(einav_breakage(initial, current, 2.5, 0.01 * kMm, SizeAxis::kLinear), lin_b, 1e-12);
}

TEST(EinavBreakage, RejectsInvalidParameters) {
  const Psd initial = one_decade();
  EXPECT_THROW(einav_breakage(initial, initial, 3.0, 0.01 * kMm), std::invalid_argument);
  EXPECT_THROW(einav_breakage(initial, initial, 2.5, 0.0), std::invalid_argument);
  EXPECT_THROW(einav_breakage(initial, initial, 2.5, 2 * kMm), std::invalid_argument);
}

TEST(LadeB10, HalvedSizesGiveOneHalf) {
  EXPECT_NEAR(lade_b10(one_decade(), one_decade(0.5)), 0.5, 1e-12);  // D10 halves
  EXPECT_NEAR(lade_b10(one_decade(), one_decade()), 0.0, 1e-14);
}

TEST(MarsalBreakage, ThreeSieves) {
  // Retained on sieves 0.25, 0.5, 1 mm (and pan): initial 20, 40, 40 (0); current 30, 40, 20 (10).
  // Initial - current: -10, 0, +20, pan -10.  Sum of the positive differences: 20 %.
  const Psd initial =
      Psd::from_points({{0.25 * kMm, 0}, {0.5 * kMm, 20}, {1 * kMm, 60}, {2 * kMm, 100}});
  const Psd current =
      Psd::from_points({{0.25 * kMm, 10}, {0.5 * kMm, 40}, {1 * kMm, 80}, {2 * kMm, 100}});
  const std::vector<double> sieves{0.25 * kMm, 0.5 * kMm, 1 * kMm};
  EXPECT_NEAR(marsal_breakage(initial, current, sieves), 20.0, 1e-12);
  EXPECT_NEAR(marsal_breakage(initial, initial, sieves), 0.0, 1e-14);
}

TEST(MarsalBreakage, DefaultSqrt2Series) {
  const Psd initial = one_decade(), current = one_decade(0.5);
  const std::vector<double> s = sqrt2_sieve_series(initial, current);
  ASSERT_GE(s.size(), 2u);
  EXPECT_NEAR(s.back(), 1 * kMm / std::sqrt(2.0), 1e-15);
  EXPECT_LT(s.front(), 0.05 * kMm);  // below the smallest size
  EXPECT_GE(s[1], 0.05 * kMm);       // and only one sieve below it
  for (std::size_t k = 1; k < s.size(); ++k) EXPECT_NEAR(s[k] / s[k - 1], std::sqrt(2.0), 1e-12);
  // Each sqrt(2) interval of the one-decade curve holds 100 log10(sqrt 2) %; halving moves the
  // curve down two intervals, so the top two lose all theirs: B_g = 100 log10(2).
  EXPECT_NEAR(marsal_breakage(initial, current, s), 100 * std::log10(2.0), 1e-9);
}

TEST(BreakageIndices, AllIndicesOfAUniformShift) {
  BreakageParameters p;
  p.hardin_cutoff = 0.01 * kMm;
  p.einav_min_size = 0.01 * kMm;
  const BreakageIndices r = breakage_indices(one_decade(), one_decade(0.5), p);
  EXPECT_NEAR(r.hardin.relative, std::log10(2.0) / 1.5, 1e-12);
  EXPECT_NEAR(r.lade_b10, 0.5, 1e-12);
  EXPECT_NEAR(r.marsal, 100 * std::log10(2.0), 1e-9);
  EXPECT_NEAR(r.d15_initial / kMm, 0.1 * std::pow(10.0, 0.15), 1e-12);
  EXPECT_NEAR(r.d15_current / kMm, 0.05 * std::pow(10.0, 0.15), 1e-12);
  EXPECT_NEAR(r.d10_initial / kMm, 0.1 * std::pow(10.0, 0.1), 1e-12);
  EXPECT_NEAR(r.d50_current / kMm, 0.5 * std::pow(10.0, -0.5), 1e-12);
  // Einav, log axis, x = log10(d / 1 mm) on [-2, 0]: band area log10(2) (the shifted curve stays
  // above d_m); ultimate area (1 - 0.1)/(0.5 ln 10); initial area 0.5.
  const double potential = 0.9 / (0.5 * std::numbers::ln10) - 0.5;
  EXPECT_NEAR(r.einav, std::log10(2.0) / potential, 1e-12);
}

}  // namespace
}  // namespace fragdem::measure
