// Breakage mechanics (Einav 2007a,b) at one material point: a continuum model of a crushable
// granular assembly whose breakage index B couples with plastic flow through the angle omega
// (seed sec. 5.2).  Invariants: p = tr(sigma)/3, q = sigma_a - sigma_r; strains
// eps_v = tr(eps), eps_s = (2/3)(eps_a - eps_r); compression positive.
//
// Free energy (seed sec. 5.2.1, Einav 2007b sec. 4): Psi = (1 - theta B) psi_r(eps_v^e, eps_s^e),
//   psi_r = p_r / (K (2 - m)) X^n,   X = a^2 + 3 K G (1 - m) (eps_s^e)^2,
//   a = 1 + K (1 - m) eps_v^e,       n = (2 - m) / (2 (1 - m)).
// With eps_s^e = 0 this gives p = (1 - theta B) xi(eps_v^e), xi = p_r a^(1/(1-m)) (seed eq.
// 5.5): tangent moduli K p_r^(1-m) p^m and G p_r^(1-m) p^m (pressure-dependent, exponent m).
// The shear term is our choice (the seed treats isotropic loading only); X^n is convex.
//   p = (1 - theta B) p_r X^(n-1) a,   q = (1 - theta B) 3 G p_r X^(n-1) eps_s^e,
//   E_B = -dPsi/dB = theta psi_r                                   (breakage energy)
//
// Yield (seed eqs. 5.2, 5.6; Einav 2007b):  y = E_B (1 - B)^2 / E_c + (q / (M p))^2 - 1 <= 0.
// Coupling (seed eq. 5.3): the volumetric dissipation is shared between breakage and plastic
// compaction, a fraction cos^2(omega) going to breakage:
//   delta Phi_B = E_B dB,   delta Phi_P = p d eps_v^p + q d eps_s^p,
//   p d eps_v^p = tan^2(omega) E_B dB,   so  delta Phi_P / delta Phi_B = tan^2(omega) when q = 0.
// Flow, from the dissipation sqrt((sqrt(E_B E_c) dB / ((1-B) cos^2 w))^2 + (M p d eps_s^p)^2)
// by normality, with multiplier mu >= 0:
//   dB = mu (1-B)^2 cos^2 w,  d eps_v^p = mu (1-B)^2 sin^2 w E_B / p,  d eps_s^p = mu E_c q/(M
//   p)^2.
// omega = 0 is elastic-breakage (seed eq. 5.6), omega = 90 deg elastic-perfectly plastic at
// the same onset (seed eq. 5.7, B stays 0); omega = (pi/2) B is the seed's eq. 5.9.
// The seed prints the ratio of eq. 5.10 as cot(omega), yet says it grows from 0 to +infinity
// as omega goes from 0 to 90 deg, which is what tan^2(omega) above does.
//
// Onset in isotropic compression (B = 0, q = 0, so E_B = E_c):
//   p_cB = p_r (K (2 - m) E_c / (theta p_r))^(1/(2-m));  m = 0: p_cB = sqrt(2 K p_r E_c / theta),
// Einav's critical breakage pressure with K p_r the bulk modulus.
//
// Parameters [unit] (allowed range) — source.  The seed gives no numbers for figs. 5.1-5.4;
// the defaults are illustrative (p_cB = 4.8 MPa, in the range of the ch. 5 tests, 0.4-92 MPa).
//   p_r    reference pressure [Pa] (> 0)                   seed eq. 5.5, Einav 2007b
//   K      bulk stiffness index [-] (> 0)                  seed eq. 5.5, Einav 2007b
//   G      shear stiffness index [-] (> 0)                 Einav 2007b (oedometric path only)
//   m      stiffness exponent [-] ([0, 1))                 seed eq. 5.5, Einav 2007b
//   theta  grading index (vartheta) [-] ((0, 1])           seed sec. 5.2.1, "from 0 to 1"
//   E_c    critical breakage energy [J/m^3] (> 0)          seed eq. 5.6 (G_B there), Einav 2007b
//   M      critical state stress ratio [-] (> 0)           seed sec. 2 (eq. 2.8), Einav 2007b
//   p_0    initial isotropic pressure [Pa] ((0, p_cB))     our choice; default p_r
//   omega  coupling angle [rad] ([0, pi/2]) or (pi/2) B    seed eqs. 5.3, 5.8, 5.9
// Sources: I. Einav, Breakage mechanics - Part I: theory; Part II: modelling granular materials,
// J. Mech. Phys. Solids 55 (2007) 1274-1297, 1298-1320, doi:10.1016/j.jmps.2006.11.003, .004.
#pragma once
#include <vector>

namespace fragdem::theory {

struct BreakageParameters {
  double reference_pressure = 100e3;        // p_r [Pa]
  double bulk_stiffness = 200;              // K [-]
  double shear_stiffness = 150;             // G [-]
  double stiffness_exponent = 0.5;          // m [-]
  double grading_index = 0.9;               // theta [-]
  double critical_breakage_energy = 100e3;  // E_c [J/m^3]
  double critical_state_ratio = 1.3;        // M [-]
  double initial_pressure = 100e3;          // p_0 [Pa]
};

// Throws std::invalid_argument naming the first parameter out of its range above.
void validate(const BreakageParameters& parameters);

// p_cB above: the pressure at which an isotropic path first reaches the yield surface.
[[nodiscard]] double critical_breakage_pressure(const BreakageParameters& parameters);

enum class CouplingKind { kConstant, kProportional };  // omega fixed, or omega = (pi/2) B

struct Coupling {
  CouplingKind kind = CouplingKind::kConstant;
  double omega = 0;                                   // [rad], kConstant only, in [0, pi/2]
  [[nodiscard]] double angle(double breakage) const;  // omega(B)
};

struct BreakageState {
  double elastic_volumetric = 0;  // eps_v^e [-]
  double elastic_shear = 0;       // eps_s^e [-]
  double plastic_volumetric = 0;  // eps_v^p [-]
  double plastic_shear = 0;       // eps_s^p [-]
  double breakage = 0;            // B [-], in [0, 1)
};

struct StressInvariants {
  double p = 0;  // mean stress [Pa]
  double q = 0;  // deviator stress [Pa]
};

[[nodiscard]] BreakageState initial_state(const BreakageParameters& parameters);  // p = p_0
[[nodiscard]] StressInvariants stress(const BreakageParameters& parameters, const BreakageState& s);
[[nodiscard]] double free_energy(const BreakageParameters& parameters, const BreakageState& s);
[[nodiscard]] double breakage_energy(const BreakageParameters& parameters, const BreakageState& s);
[[nodiscard]] double yield_function(const BreakageParameters& parameters, const BreakageState& s);

// Strain-driven backward-Euler return mapping over one increment of total strain: elastic trial,
// then Newton on (eps_v^e, eps_s^e, B, mu) with y = 0 and the flow rule at the end of the
// increment; the increment is halved (up to 2^12 parts) where Newton does not converge.
// Throws std::runtime_error when no substep converges.
[[nodiscard]] BreakageState update(const BreakageParameters& parameters, const Coupling& coupling,
                                   const BreakageState& start, double d_volumetric, double d_shear);

}  // namespace fragdem::theory
