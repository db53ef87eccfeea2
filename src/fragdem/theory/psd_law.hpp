// The PSD laws of the seed's energy estimation (seed sec. 5.3.2), all as mass fractions passing
// F(r) in [0, 1] against the particle radius r:
//   ultimate (fractal) PSD      F_u(r) = (r / r_M)^(3 - alpha)                   (seed eq. 5.15)
//   uniform PSD                 F_b(r) = (r - r_b) / (r_M - r_b) on [r_b, r_M]    (F_b of eq. 5.17)
//   current PSD                 F_c(r) = (1 - a) F_b(r) + a F_u(r)                (seed eq. 5.17)
// The seed's text gives alpha = 0.5 next to eq. 5.15; with F_u = (r/r_M)^(3-alpha) the
// fractal dimension of crushed granular matter is about 2.5 (Einav 2007; Hardin's and
// Coop's data), so 3 - alpha = 0.5 is the reading taken: alpha = 2.5 by default.
// fit_psd_law finds (a, r_b) by least squares on measured points (seed table 5.1).
#pragma once
#include <span>

namespace fragdem::theory {

struct PsdLaw {
  double a = 0;        // weight of the ultimate PSD [-], in [0, 1]
  double r_b = 0;      // lower end of the uniform part [m], 0 < r_b < r_M
  double r_max = 0;    // r_M [m]
  double alpha = 2.5;  // fractal dimension [-], < 3

  [[nodiscard]] double ultimate(double r) const;  // F_u(r), eq. 5.15
  [[nodiscard]] double uniform(double r) const;   // F_b(r)
  [[nodiscard]] double passing(double r) const;   // F_c(r), eq. 5.17
};

struct PsdPointRadius {
  double r = 0;        // radius [m]
  double passing = 0;  // mass fraction passing [-], 0..1
};

struct PsdLawFit {
  PsdLaw law;
  double rms = 0;  // root-mean-square residual of the passing fractions [-]
};

// Least squares over (a, r_b) for given r_M and alpha: for each r_b the model is linear in a,
// whose optimum (clamped to [0, 1]) is closed-form; r_b is then found by a scan of 400 values
// over (0, r_M) refined by golden-section search.  Throws std::invalid_argument with fewer than
// two points, r_max <= 0, alpha >= 3 or a point outside (0, r_M] x [0, 1].
PsdLawFit fit_psd_law(std::span<const PsdPointRadius> points, double r_max, double alpha = 2.5);

}  // namespace fragdem::theory
