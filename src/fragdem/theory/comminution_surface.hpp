// Surface area and particle count of a sample from its PSD (seed sec. 5.3.2), particles taken
// as spheres (the seed: Blaine specific surfaces are close to those of spheres).  The size
// range [r_m, r_M] is cut into N equal bins [r_1, r_2]; the mass of a bin, M_T (F(r_2) - F(r_1)),
// is given the surface-to-volume ratio and the volume of a sphere of the mid radius:
//   S = sum M_T (F(r_2) - F(r_1)) S(r*) / (rho V(r*)),  r* = (r_1 + r_2) / 2     (seed eq. 5.18)
//   N_T = sum 3 M_T (F(r_2) - F(r_1)) / (4 pi rho r*^3)                           (seed eq. 5.19)
// with S(r)/V(r) = 3 / r.  The breakage energy of seed eq. 5.14 is then Gamma (S - S_0).
#pragma once
#include <functional>

namespace fragdem::theory {

struct SampleSurface {
  double surface = 0;    // S [m^2]
  double particles = 0;  // N_T [-]
};

// passing: F(r), mass fraction passing [-]; r_min < r_max [m]; bins >= 1; mass M_T [kg] > 0;
// density rho [kg/m^3] > 0.  Throws std::invalid_argument otherwise.
SampleSurface sample_surface(const std::function<double(double)>& passing, double r_min,
                             double r_max, int bins, double mass, double density);

}  // namespace fragdem::theory
