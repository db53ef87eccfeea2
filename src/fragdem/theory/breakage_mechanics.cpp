#include "fragdem/theory/breakage_mechanics.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace fragdem::theory {
namespace {

void require(bool ok, const char* name, double value, const char* range) {
  if (!ok)
    throw std::invalid_argument(fmt::format(
        "breakage mechanics: {} = {} is out of range; expected {}", name, value, range));
}

// The elastic potential psi_r and its two derivatives (header, seed eq. 5.5).
struct Elastic {
  double psi = 0;      // psi_r [J/m^3]
  double dpsi_v = 0;   // d psi_r / d eps_v^e [Pa]
  double dpsi_s = 0;   // d psi_r / d eps_s^e [Pa]
  bool valid = false;  // a > 0: the grains are in compression
};

Elastic elastic(const BreakageParameters& c, double eps_v, double eps_s) {
  const double m = c.stiffness_exponent;
  const double K = c.bulk_stiffness;
  const double a = 1 + K * (1 - m) * eps_v;
  if (!(a > 0)) return {};
  const double X = a * a + 3 * K * c.shear_stiffness * (1 - m) * eps_s * eps_s;
  const double n = (2 - m) / (2 * (1 - m));
  const double Xn1 = std::pow(X, n - 1);
  return {c.reference_pressure / (K * (2 - m)) * Xn1 * X, c.reference_pressure * Xn1 * a,
          3 * c.shear_stiffness * c.reference_pressure * Xn1 * eps_s, true};
}

// The unknowns of the return mapping and the increment's fixed data.
using Vec4 = Eigen::Vector4d;  // eps_v^e, eps_s^e, B, mu
struct Increment {
  double trial_v = 0, trial_s = 0, breakage_start = 0;
};

// Residuals of the backward-Euler equations (header: flow rule and y = 0); nullopt-like
// `valid = false` where the point leaves the admissible set (B >= 1, p <= 0).
bool residual(const BreakageParameters& c, const Coupling& w, const Increment& inc, const Vec4& x,
              Vec4& r) {
  const double B = x[2], mu = x[3];
  if (!(B < 1)) return false;
  const Elastic e = elastic(c, x[0], x[1]);
  if (!e.valid) return false;
  const double soft = 1 - c.grading_index * B;
  const double p = soft * e.dpsi_v, q = soft * e.dpsi_s;
  const double E_B = c.grading_index * e.psi;
  const double omega = w.angle(B);
  // cos(pi/2) is 6e-17 in doubles: clamp so that omega = 90 deg leaves B exactly 0.
  const bool right = omega >= std::numbers::pi / 2;
  const double cos2 = right ? 0.0 : std::cos(omega) * std::cos(omega);
  const double sin2 = right ? 1.0 : std::sin(omega) * std::sin(omega);
  const double b2 = (1 - B) * (1 - B);
  const double Mp = c.critical_state_ratio * p;
  r[0] = x[0] - inc.trial_v + mu * b2 * sin2 * E_B / p;
  r[1] = x[1] - inc.trial_s + mu * c.critical_breakage_energy * q / (Mp * Mp);
  r[2] = B - inc.breakage_start - mu * b2 * cos2;
  r[3] = E_B * b2 / c.critical_breakage_energy + (q / Mp) * (q / Mp) - 1;
  return true;
}

// Newton with a central-difference Jacobian; the step is halved while it leaves the
// admissible set.  Converged when |y| <= 1e-12 and the strain and B equations hold to 1e-14.
bool solve(const BreakageParameters& c, const Coupling& w, const Increment& inc, Vec4& x) {
  Vec4 r;
  if (!residual(c, w, inc, x, r)) return false;
  for (int it = 0; it < 60; ++it) {
    if (std::abs(r[3]) <= 1e-12 && std::abs(r[0]) <= 1e-14 && std::abs(r[1]) <= 1e-14 &&
        std::abs(r[2]) <= 1e-14 && x[3] >= 0)
      return true;
    Eigen::Matrix4d J;
    for (int j = 0; j < 4; ++j) {
      const double h = 1e-7 * (std::abs(x[j]) + (j == 3 ? 1e-6 : 1e-4));
      Vec4 xp = x, xm = x, rp, rm;
      xp[j] += h;
      xm[j] -= h;
      if (!residual(c, w, inc, xp, rp) || !residual(c, w, inc, xm, rm)) return false;
      J.col(j) = (rp - rm) / (2 * h);
    }
    const Vec4 dx = J.fullPivLu().solve(-r);
    if (!dx.allFinite()) return false;
    double alpha = 1;
    Vec4 next = x + dx;
    while (!residual(c, w, inc, next, r)) {
      if ((alpha *= 0.5) < 1e-6) return false;
      next = x + alpha * dx;
    }
    x = next;
  }
  return false;
}

// One increment: elastic if the trial state stays inside the yield surface, else return.
bool try_update(const BreakageParameters& c, const Coupling& w, const BreakageState& s0, double dv,
                double ds, BreakageState& out) {
  BreakageState trial = s0;
  trial.elastic_volumetric += dv;
  trial.elastic_shear += ds;
  if (!elastic(c, trial.elastic_volumetric, trial.elastic_shear).valid) return false;
  if (yield_function(c, trial) <= 0) {
    out = trial;
    return true;
  }
  const Increment inc{trial.elastic_volumetric, trial.elastic_shear, s0.breakage};
  Vec4 x(trial.elastic_volumetric, trial.elastic_shear, s0.breakage, 0);
  if (!solve(c, w, inc, x) || x[3] < 0) return false;
  out = s0;
  out.elastic_volumetric = x[0];
  out.elastic_shear = x[1];
  out.breakage = x[2];
  // Total strain = elastic + plastic: the plastic parts take what the elastic ones did not.
  out.plastic_volumetric += trial.elastic_volumetric - x[0];
  out.plastic_shear += trial.elastic_shear - x[1];
  return true;
}

bool update_split(const BreakageParameters& c, const Coupling& w, const BreakageState& s0,
                  double dv, double ds, int depth, BreakageState& out) {
  if (try_update(c, w, s0, dv, ds, out)) return true;
  if (depth >= 12) return false;
  BreakageState half;
  return update_split(c, w, s0, dv / 2, ds / 2, depth + 1, half) &&
         update_split(c, w, half, dv / 2, ds / 2, depth + 1, out);
}

}  // namespace

void validate(const BreakageParameters& c) {
  require(c.reference_pressure > 0, "reference_pressure (p_r)", c.reference_pressure, "> 0 Pa");
  require(c.bulk_stiffness > 0, "bulk_stiffness (K)", c.bulk_stiffness, "> 0");
  require(c.shear_stiffness > 0, "shear_stiffness (G)", c.shear_stiffness, "> 0");
  require(c.stiffness_exponent >= 0 && c.stiffness_exponent < 1, "stiffness_exponent (m)",
          c.stiffness_exponent, "0 <= m < 1");
  require(c.grading_index > 0 && c.grading_index <= 1, "grading_index (theta)", c.grading_index,
          "0 < theta <= 1");
  require(c.critical_breakage_energy > 0, "critical_breakage_energy (E_c)",
          c.critical_breakage_energy, "> 0 J/m^3");
  require(c.critical_state_ratio > 0, "critical_state_ratio (M)", c.critical_state_ratio, "> 0");
  require(c.initial_pressure > 0, "initial_pressure (p_0)", c.initial_pressure, "> 0 Pa");
  const double p_cB = critical_breakage_pressure(c);
  if (!(c.initial_pressure < p_cB))
    throw std::invalid_argument(fmt::format(
        "breakage mechanics: initial_pressure (p_0) = {} Pa is out of range; expected below the "
        "critical breakage pressure p_cB = {} Pa of these parameters",
        c.initial_pressure, p_cB));
}

double critical_breakage_pressure(const BreakageParameters& c) {
  const double m = c.stiffness_exponent;
  const double ratio = c.bulk_stiffness * (2 - m) * c.critical_breakage_energy /
                       (c.grading_index * c.reference_pressure);
  return c.reference_pressure * std::pow(ratio, 1 / (2 - m));
}

double Coupling::angle(double breakage) const {
  return kind == CouplingKind::kConstant ? omega : std::numbers::pi / 2 * breakage;
}

BreakageState initial_state(const BreakageParameters& c) {
  const double m = c.stiffness_exponent;
  BreakageState s;
  // Inverse of xi (seed eq. 5.5): a = (p_0 / p_r)^(1 - m).
  s.elastic_volumetric = (std::pow(c.initial_pressure / c.reference_pressure, 1 - m) - 1) /
                         (c.bulk_stiffness * (1 - m));
  return s;
}

StressInvariants stress(const BreakageParameters& c, const BreakageState& s) {
  const Elastic e = elastic(c, s.elastic_volumetric, s.elastic_shear);
  const double soft = 1 - c.grading_index * s.breakage;
  return {soft * e.dpsi_v, soft * e.dpsi_s};
}

double free_energy(const BreakageParameters& c, const BreakageState& s) {
  return (1 - c.grading_index * s.breakage) * elastic(c, s.elastic_volumetric, s.elastic_shear).psi;
}

double breakage_energy(const BreakageParameters& c, const BreakageState& s) {
  return c.grading_index * elastic(c, s.elastic_volumetric, s.elastic_shear).psi;
}

double yield_function(const BreakageParameters& c, const BreakageState& s) {
  const StressInvariants t = stress(c, s);
  const double b = 1 - s.breakage;
  const double eta = t.q / (c.critical_state_ratio * t.p);
  return breakage_energy(c, s) * b * b / c.critical_breakage_energy + eta * eta - 1;
}

BreakageState update(const BreakageParameters& c, const Coupling& w, const BreakageState& start,
                     double d_volumetric, double d_shear) {
  BreakageState out;
  if (!update_split(c, w, start, d_volumetric, d_shear, 0, out))
    throw std::runtime_error(fmt::format(
        "breakage mechanics: the return mapping did not converge for the strain increment "
        "(d eps_v = {}, d eps_s = {}) from B = {}",
        d_volumetric, d_shear, start.breakage));
  return out;
}

}  // namespace fragdem::theory
