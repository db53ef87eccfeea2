// The energy estimation of confined comminution (seed sec. 5.3): the work put in by the loading
// platen is split into stored elastic energy, breakage energy and redistribution energy
// (friction and kinetic energy of the rearranged grains, seed eq. 5.14):
//   W = Psi_e + Phi_S + Phi_redist                                               (seed eq. 5.14)
//   W = sum_k (F_k + F_{k+1}) / 2 (u_{k+1} - u_k)  trapezoids of F du            (seed eq. 5.20)
//   Phi_S = Gamma (s_final - s_initial), s the surface per unit mass of the PSD  (seed eq. 5.18)
//   Phi_redist = W - Psi_e - Phi_S                                               (seed eq. 5.14)
// Gamma is the surface free energy: 0.5 N/m (= J/m^2) in the seed (sec. 5.3.4).
//
// Elastic energy of particles removed from the DEM sample (seed sec. 5.3.3, fig. 5.8, table 5.3):
// the DEM sample keeps only radii r >= r_t.  The seed found the energy stored in a particle to
// grow with the square of its size, i.e. in proportion to its surface S_p = 4 pi r^2, and
// extrapolates that relation to the removed fines.  Here the relation is E_p = c S_p, fitted on
// the particles of the DEM sample by the ratio estimator c = sum E_p / sum S_p = Psi_DEM / S_DEM
// (a particle's E_p being half the energy of each of its contacts): the fit then reproduces the
// DEM total exactly, and needs only the sample's total strain energy and its particle sizes.
// Per unit mass of the full sample (mass fraction phi_kept = 1 - F(r_t) kept in the DEM):
//   psi_e = phi_kept Psi_DEM / M_DEM + c s_removed,
// s_removed the surface per unit mass of the full PSD below r_t (eq. 5.18 over [r_m, r_t]).
//
// Units: SI everywhere (J, m^2, kg; energies per unit mass in J/kg).  The seed's tables use
// N mm/g, which equals J/kg, and mm^2/g, which is 1e-3 m^2/kg.
#pragma once
#include <functional>
#include <span>

namespace fragdem::theory {

inline constexpr double kSurfaceFreeEnergy = 0.5;  // Gamma [N/m], seed sec. 5.3.4
inline constexpr double kNmmPerGram = 1.0;         // 1 N mm/g in J/kg
inline constexpr double kSquareMmPerGram = 1e-3;   // 1 mm^2/g in m^2/kg

// Trapezoidal integral of F du over a load-displacement curve (seed eq. 5.20) [J for N, m].
// Throws std::invalid_argument when the spans differ in length or hold fewer than two points.
double work_input(std::span<const double> displacement, std::span<const double> force);

// Surface per unit mass [m^2/kg] of spheres with the by-mass passing function F(r), binned as
// in seed eq. 5.18 over [r_min, r_max] with `bins` bins (comminution_surface.hpp); density
// [kg/m^3].  The mass below r_min (F(r_min)) is not counted: give an r_min where F is 0.
double surface_per_mass(const std::function<double(double)>& passing, double r_min, double r_max,
                        int bins, double density);

// Breakage energy per unit mass [J/kg]: Gamma [N/m] times the surface increase [m^2/kg].
double breakage_energy(double surface_increase, double gamma = kSurfaceFreeEnergy);

// c [J/m^2] of E_p = c S_p by the ratio estimator sum E / sum S.  Throws std::invalid_argument
// when sum S <= 0.
double fit_energy_per_surface(double total_energy, double total_surface);

// psi_e [J/kg] of the full sample from a truncated DEM sample (see the header comment):
// psi_kept = Psi_DEM / M_DEM [J/kg], kept_fraction = phi_kept in (0, 1], c [J/m^2],
// removed_surface = s_removed [m^2/kg].
double elastic_with_removed(double psi_kept, double kept_fraction, double c,
                            double removed_surface);

struct EnergyBalance {
  double input = 0;           // W [J/kg]
  double elastic = 0;         // Psi_e [J/kg]
  double breakage = 0;        // Phi_S [J/kg]
  double redistribution = 0;  // Phi_redist = W - Psi_e - Phi_S [J/kg]
};

// Seed eq. 5.14 closed by the redistribution energy.
EnergyBalance energy_balance(double input, double elastic, double breakage);

// Arithmetic mean; throws std::invalid_argument on an empty span (seed table 5.4 averages).
double mean(std::span<const double> values);

}  // namespace fragdem::theory
