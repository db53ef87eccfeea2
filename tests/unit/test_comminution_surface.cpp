// The surface sum of seed eq. 5.18 and the particle count of eq. 5.19 against the closed forms
// of a distribution uniform by mass between r_b and r_M (dF/dr = 1 / (r_M - r_b)):
//   S   = 3 M / (rho (r_M - r_b)) ln(r_M / r_b)
//   N_T = 3 M / (8 pi rho (r_M - r_b)) (1 / r_b^2 - 1 / r_M^2)
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fragdem/theory/comminution_surface.hpp"
#include "fragdem/theory/psd_law.hpp"

namespace fragdem::theory {

namespace {
constexpr double kRb = 0.5e-3, kRm = 2e-3, kMass = 0.01, kRho = 2650;
const double kSurface = 3 * kMass / (kRho * (kRm - kRb)) * std::log(kRm / kRb);
const double kCount =
    3 * kMass / (8 * std::numbers::pi * kRho * (kRm - kRb)) * (1 / (kRb * kRb) - 1 / (kRm * kRm));
}  // namespace

TEST(ComminutionSurface, ConvergesToTheAnalyticSurfaceAsBinsGrow) {
  const PsdLaw law{0.0, kRb, kRm, 2.5};
  auto F = [&](double r) { return law.passing(r); };
  double previous_error = 1e300;
  for (int bins : {2, 8, 32, 128, 512}) {
    const auto s = sample_surface(F, kRb, kRm, bins, kMass, kRho);
    const double error = std::abs(s.surface - kSurface) / kSurface;
    EXPECT_LT(error, previous_error) << bins;  // monotone convergence
    previous_error = error;
  }
  EXPECT_LT(previous_error, 1e-5);  // midpoint rule: error ~ 1/N^2
  const auto fine = sample_surface(F, kRb, kRm, 512, kMass, kRho);
  EXPECT_NEAR(fine.particles, kCount, 1e-4 * kCount);
}

TEST(ComminutionSurface, OneSizeIsExactAndBadInputThrows) {
  // All the mass in one bin around r: S = 3 M / (rho r) exactly.
  auto step = [](double r) { return r >= 1e-3 ? 1.0 : 0.0; };
  const auto s = sample_surface(step, 0.9e-3, 1.1e-3, 1, kMass, kRho);
  EXPECT_NEAR(s.surface, 3 * kMass / (kRho * 1e-3), 1e-12);
  EXPECT_NEAR(s.particles, kMass / (kRho * 4.0 / 3.0 * std::numbers::pi * 1e-9), 1e-6);
  EXPECT_THROW(sample_surface(step, 1e-3, 1e-3, 4, kMass, kRho), std::invalid_argument);
  EXPECT_THROW(sample_surface(step, 1e-3, 2e-3, 0, kMass, kRho), std::invalid_argument);
  EXPECT_THROW(sample_surface(step, 1e-3, 2e-3, 4, 0.0, kRho), std::invalid_argument);
}

}  // namespace fragdem::theory
