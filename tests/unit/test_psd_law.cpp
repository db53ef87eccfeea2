// The PSD law of the seed's energy estimation (seed eqs. 5.15-5.17) and its least-squares fit.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fragdem/theory/psd_law.hpp"

namespace fragdem::theory {

TEST(PsdLaw, LimitsAndMixtureByHand) {
  PsdLaw law{0.25, 1e-3, 2e-3, 2.5};
  // F_u = (r / r_M)^0.5: at r_M / 4 it is 0.5.
  EXPECT_NEAR(law.ultimate(0.5e-3), 0.5, 1e-12);
  EXPECT_NEAR(law.uniform(1.5e-3), 0.5, 1e-12);
  EXPECT_EQ(law.uniform(0.9e-3), 0.0);
  // F_c = 0.75 F_b + 0.25 F_u at 1.5 mm: 0.75 * 0.5 + 0.25 * sqrt(0.75).
  EXPECT_NEAR(law.passing(1.5e-3), 0.375 + 0.25 * std::sqrt(0.75), 1e-12);
  EXPECT_EQ(law.passing(2e-3), 1.0);
  EXPECT_EQ(law.passing(3e-3), 1.0);
}

TEST(PsdLaw, FitRecoversTheParametersOfASynthesisedPsd) {
  // Seed table 5.1, test H1: a = 0.2738, r_b = 1.106 mm; r_M = 2 mm (a choice).
  const PsdLaw truth{0.2738, 1.106e-3, 2e-3, 2.5};
  std::vector<PsdPointRadius> pts;
  for (int k = 1; k <= 40; ++k) pts.push_back({0.05e-3 * k, truth.passing(0.05e-3 * k)});
  const auto fit = fit_psd_law(pts, 2e-3);
  EXPECT_NEAR(fit.law.a, truth.a, 1e-6);
  EXPECT_NEAR(fit.law.r_b, truth.r_b, 1e-9);
  EXPECT_LT(fit.rms, 1e-8);
}

TEST(PsdLaw, FitOfPureUniformAndPureFractalPsds) {
  const PsdLaw uniform{0.0, 1.5e-3, 2e-3, 2.5}, fractal{1.0, 1e-3, 2e-3, 2.5};
  std::vector<PsdPointRadius> u, f;
  for (int k = 1; k <= 20; ++k) {
    const double r = 0.1e-3 * k;
    u.push_back({r, uniform.passing(r)});
    f.push_back({r, fractal.passing(r)});
  }
  const auto fu = fit_psd_law(u, 2e-3), ff = fit_psd_law(f, 2e-3);
  EXPECT_NEAR(fu.law.a, 0.0, 1e-9);
  EXPECT_NEAR(fu.law.r_b, 1.5e-3, 1e-8);
  EXPECT_NEAR(ff.law.a, 1.0, 1e-9);  // r_b is then irrelevant
  EXPECT_LT(ff.rms, 1e-9);
}

TEST(PsdLaw, FitRejectsBadInput) {
  std::vector<PsdPointRadius> one{{1e-3, 0.5}};
  EXPECT_THROW(fit_psd_law(one, 2e-3), std::invalid_argument);
  std::vector<PsdPointRadius> outside{{1e-3, 0.5}, {3e-3, 1.0}};
  EXPECT_THROW(fit_psd_law(outside, 2e-3), std::invalid_argument);
  std::vector<PsdPointRadius> ok{{1e-3, 0.5}, {2e-3, 1.0}};
  EXPECT_THROW(fit_psd_law(ok, 2e-3, 3.0), std::invalid_argument);
}

}  // namespace fragdem::theory
