// Breakage mechanics material point (theory/breakage_mechanics.hpp, breakage_loading_path.hpp)
// against expectations derived by hand from the model's equations: the elastic-breakage
// (omega = 0) and elastic-plastic (omega = 90 deg) limits in closed form, the yield condition,
// the energy balance of seed eq. 5.1 and the dissipation split tan^2(omega).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "fragdem/theory/breakage_loading_path.hpp"
#include "fragdem/theory/breakage_mechanics.hpp"

namespace fragdem::theory {
namespace {

constexpr double kPi = std::numbers::pi;

Coupling constant(double degrees) { return {CouplingKind::kConstant, degrees * kPi / 180}; }
Coupling proportional() { return {CouplingKind::kProportional, 0}; }

LoadingRequest path(LoadingPath kind, double strain = 0.3, int increments = 1000) {
  LoadingRequest r;
  r.path = kind;
  r.final_strain = strain;
  r.increments = increments;
  return r;
}

// Hand-derived isotropic quantities at elastic volumetric strain e (header equations with
// eps_s = 0): a = 1 + K(1-m)e, xi = p_r a^(1/(1-m)), psi_r = p_r a^((2-m)/(1-m)) / (K(2-m)).
struct Isotropic {
  double xi, psi;
};
Isotropic isotropic(const BreakageParameters& c, double e) {
  const double m = c.stiffness_exponent, K = c.bulk_stiffness, pr = c.reference_pressure;
  const double a = 1 + K * (1 - m) * e;
  return {pr * std::pow(a, 1 / (1 - m)), pr * std::pow(a, (2 - m) / (1 - m)) / (K * (2 - m))};
}
// Elastic strain at which xi = p (inverse of the above).
double elastic_strain_at(const BreakageParameters& c, double p) {
  const double m = c.stiffness_exponent;
  return (std::pow(p / c.reference_pressure, 1 - m) - 1) / (c.bulk_stiffness * (1 - m));
}
// E_B = E_c at B = 0: theta psi_r(xi) = E_c with psi_r = p_r (xi/p_r)^(2-m) / (K(2-m)).
double onset_pressure(const BreakageParameters& c) {
  const double m = c.stiffness_exponent;
  return c.reference_pressure * std::pow(c.critical_breakage_energy * c.bulk_stiffness * (2 - m) /
                                             (c.grading_index * c.reference_pressure),
                                         1 / (2 - m));
}

TEST(BreakageMechanics, CriticalBreakagePressureIsEinavsForLinearStiffness) {
  BreakageParameters c;
  c.stiffness_exponent = 0;  // p = p_r (1 + K eps): bulk modulus K p_r
  c.initial_pressure = 1e3;
  const double bulk_modulus = c.bulk_stiffness * c.reference_pressure;
  EXPECT_NEAR(critical_breakage_pressure(c),
              std::sqrt(2 * bulk_modulus * c.critical_breakage_energy / c.grading_index),
              1e-9 * critical_breakage_pressure(c));
  const BreakageParameters d;
  EXPECT_NEAR(critical_breakage_pressure(d), onset_pressure(d), 1e-9 * onset_pressure(d));
}

TEST(BreakageMechanics, StressAndBreakageEnergyAreDerivativesOfFreeEnergy) {
  const BreakageParameters c;
  BreakageState s;
  s.elastic_volumetric = 0.05;
  s.elastic_shear = 0.01;
  s.breakage = 0.3;
  const double h = 1e-7;
  const auto psi = [&](double dv, double ds, double dB) {
    BreakageState t = s;
    t.elastic_volumetric += dv;
    t.elastic_shear += ds;
    t.breakage += dB;
    return free_energy(c, t);
  };
  const StressInvariants t = stress(c, s);
  EXPECT_NEAR(t.p, (psi(h, 0, 0) - psi(-h, 0, 0)) / (2 * h), 1e-6 * t.p);
  EXPECT_NEAR(t.q, (psi(0, h, 0) - psi(0, -h, 0)) / (2 * h), 1e-6 * t.q);
  const double E_B = breakage_energy(c, s);
  EXPECT_NEAR(E_B, -(psi(0, 0, h) - psi(0, 0, -h)) / (2 * h), 1e-6 * E_B);
}

// omega = 0: all strain is elastic, and B follows from E_B (1-B)^2 = E_c in closed form.
TEST(BreakageMechanics, OmegaZeroIsTheElasticBreakageLimit) {
  const BreakageParameters c;
  const auto rec = run_loading_path(c, constant(0), path(LoadingPath::kIsotropic));
  const double e0 = elastic_strain_at(c, c.initial_pressure);
  const double p_cB = onset_pressure(c);
  bool broke = false;
  for (const auto& r : rec) {
    EXPECT_EQ(r.state.plastic_volumetric, 0.0);
    EXPECT_EQ(r.plastic_dissipation, 0.0);
    EXPECT_EQ(r.q, 0.0);
    const Isotropic iso = isotropic(c, e0 + r.volumetric_strain);
    const double E_B = c.grading_index * iso.psi;
    const double B =
        E_B > c.critical_breakage_energy ? 1 - std::sqrt(c.critical_breakage_energy / E_B) : 0.0;
    EXPECT_NEAR(r.breakage, B, 1e-10) << "step " << r.step;
    EXPECT_NEAR(r.p, (1 - c.grading_index * B) * iso.xi, 1e-9 * r.p) << "step " << r.step;
    if (r.breakage > 0) {
      if (!broke) {
        EXPECT_GT(r.p, p_cB * (1 - 1e-9)) << "breakage began below p_cB";
      }
      broke = true;
    } else {
      EXPECT_LT(r.p, p_cB * (1 + 1e-9));
    }
  }
  EXPECT_TRUE(broke);
  EXPECT_GT(rec.back().breakage, 0.5);
}

// omega = 90 deg: B stays 0; perfectly plastic at p_cB, plastic strain = total - elastic.
TEST(BreakageMechanics, OmegaNinetyIsTheElasticPlasticLimit) {
  const BreakageParameters c;
  const auto rec = run_loading_path(c, constant(90), path(LoadingPath::kIsotropic));
  const double p_y = onset_pressure(c);
  const double e0 = elastic_strain_at(c, c.initial_pressure);
  const double e_y = elastic_strain_at(c, p_y) - e0;  // total strain at yield
  int yielding = 0;
  for (std::size_t k = 1; k < rec.size(); ++k) {
    const auto& r = rec[k];
    EXPECT_EQ(r.breakage, 0.0);
    EXPECT_EQ(r.breakage_dissipation, 0.0);
    EXPECT_LE(r.p, p_y * (1 + 1e-9));
    if (r.volumetric_strain > e_y) {
      ++yielding;
      EXPECT_TRUE(r.yielding);
      EXPECT_NEAR(r.p, p_y, 1e-9 * p_y) << "step " << r.step;
      EXPECT_NEAR(r.state.plastic_volumetric, r.volumetric_strain - e_y, 1e-10);
      if (rec[k - 1].yielding) {
        const double d_plastic = r.plastic_dissipation - rec[k - 1].plastic_dissipation;
        const double d_strain = r.volumetric_strain - rec[k - 1].volumetric_strain;
        EXPECT_NEAR(d_plastic, p_y * d_strain, 1e-8 * p_y * d_strain);
      }
    } else {
      EXPECT_EQ(r.state.plastic_volumetric, 0.0);
    }
  }
  EXPECT_GT(yielding, 500);
}

TEST(BreakageMechanics, YieldConditionHoldsOnTheSurface) {
  const BreakageParameters c;
  for (const Coupling& w : {constant(30), constant(60), proportional()}) {
    for (auto kind : {LoadingPath::kIsotropic, LoadingPath::kOedometric}) {
      const auto rec = run_loading_path(c, w, path(kind));
      int on = 0;
      for (const auto& r : rec) {
        if (r.yielding) {
          ++on;
          EXPECT_LE(std::abs(r.yield_residual), 1e-8) << "step " << r.step;
        } else {
          EXPECT_LT(r.yield_residual, 0.0) << "step " << r.step;
        }
      }
      EXPECT_GT(on, 500);
    }
  }
}

double energy_error(const BreakageRecord& r) {
  return r.work - r.stored_energy - r.breakage_dissipation - r.plastic_dissipation;
}

// Seed eq. 5.1: W = Delta Psi + Phi_B + Phi_P, up to the O(h^2) of the trapezoidal integrals.
TEST(BreakageMechanics, WorkEqualsStoredEnergyPlusDissipation) {
  const BreakageParameters c;
  for (const Coupling& w :
       {constant(0), constant(30), constant(60), constant(90), proportional()}) {
    for (auto kind : {LoadingPath::kIsotropic, LoadingPath::kOedometric}) {
      const auto rec = run_loading_path(c, w, path(kind));
      for (const auto& r : rec)
        ASSERT_LE(std::abs(energy_error(r)), 2e-6 * rec.back().work) << "step " << r.step;
    }
  }
  // Second order: halving the increments divides the error by about 4.
  const auto coarse = run_loading_path(c, constant(30), path(LoadingPath::kIsotropic, 0.3, 500));
  const auto fine = run_loading_path(c, constant(30), path(LoadingPath::kIsotropic, 0.3, 1000));
  EXPECT_LT(std::abs(energy_error(fine.back())), 0.4 * std::abs(energy_error(coarse.back())));
}

// With q = 0 the flow rule gives p d eps_v^p = tan^2(omega) E_B dB exactly at the end of each
// increment; the recorded ratio of trapezoidal increments differs from it by O(h).
TEST(BreakageMechanics, DissipationRatioIsTanSquaredOmegaInIsotropicCompression) {
  const BreakageParameters c;
  for (double deg : {15.0, 30.0, 45.0, 60.0, 75.0}) {
    const auto rec = run_loading_path(c, constant(deg), path(LoadingPath::kIsotropic));
    const double expected = std::pow(std::tan(deg * kPi / 180), 2);
    for (std::size_t k = 1; k < rec.size(); ++k) {
      if (!rec[k].yielding) {
        EXPECT_EQ(rec[k].dissipation_ratio, 0.0);
      } else if (rec[k - 1].yielding) {  // not the increment that crosses the onset
        EXPECT_NEAR(rec[k].dissipation_ratio, expected, 5e-3 * expected) << deg << " deg";
      }
    }
  }
}

// omega = (pi/2) B (seed eq. 5.9): breakage first (ratio ~ 0 at onset), plastic work later;
// less breakage than omega = 0 at every strain.
TEST(BreakageMechanics, ProportionalCouplingMovesFromBreakageToPlasticity) {
  const BreakageParameters c;
  const auto prop = run_loading_path(c, proportional(), path(LoadingPath::kIsotropic));
  const auto brittle = run_loading_path(c, constant(0), path(LoadingPath::kIsotropic));
  bool first = true;
  double last_ratio = 0;
  for (std::size_t k = 1; k < prop.size(); ++k) {
    EXPECT_LE(prop[k].breakage, brittle[k].breakage + 1e-12);
    if (!prop[k].yielding) continue;
    if (first) {
      EXPECT_LT(prop[k].dissipation_ratio, 1e-2);
    }
    EXPECT_GE(prop[k].dissipation_ratio, last_ratio * (1 - 1e-6));
    last_ratio = prop[k].dissipation_ratio;
    first = false;
  }
  EXPECT_GT(last_ratio, 1.0);
}

TEST(BreakageMechanics, PressureControlReachesTheTargetsOnTheClosedForm) {
  const BreakageParameters c;
  LoadingRequest r;
  r.control = LoadingControl::kPressure;
  r.final_pressure = 15e6;
  r.increments = 100;
  const auto rec = run_loading_path(c, constant(0), r);
  const double e0 = elastic_strain_at(c, c.initial_pressure);
  for (const auto& x : rec) {
    const double target =
        c.initial_pressure + (r.final_pressure - c.initial_pressure) * x.step / 100;
    EXPECT_NEAR(x.p, target, 1e-9 * target);
    const Isotropic iso = isotropic(c, e0 + x.volumetric_strain);
    const double E_B = c.grading_index * iso.psi;
    const double B =
        E_B > c.critical_breakage_energy ? 1 - std::sqrt(c.critical_breakage_energy / E_B) : 0.0;
    EXPECT_NEAR(x.breakage, B, 1e-9);
  }
  // omega = 90 deg cannot pass its plateau at p_cB.
  EXPECT_THROW((void)run_loading_path(c, constant(90), r), std::runtime_error);
}

void expect_invalid(const BreakageParameters& c, const Coupling& w, const LoadingRequest& r,
                    const std::string& needle) {
  try {
    (void)run_loading_path(c, w, r);
    ADD_FAILURE() << "no exception for " << needle;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(BreakageMechanics, BadParametersThrowInvalidArgument) {
  const BreakageParameters ok;
  const LoadingRequest iso = path(LoadingPath::kIsotropic);
  auto with = [&](auto set) {
    BreakageParameters c = ok;
    set(c);
    return c;
  };
  expect_invalid(with([](auto& c) { c.bulk_stiffness = 0; }), constant(0), iso, "bulk_stiffness");
  expect_invalid(with([](auto& c) { c.shear_stiffness = -1; }), constant(0), iso,
                 "shear_stiffness");
  expect_invalid(with([](auto& c) { c.stiffness_exponent = 1; }), constant(0), iso,
                 "stiffness_exponent");
  expect_invalid(with([](auto& c) { c.grading_index = 0; }), constant(0), iso, "grading_index");
  expect_invalid(with([](auto& c) { c.grading_index = 1.5; }), constant(0), iso, "grading_index");
  expect_invalid(with([](auto& c) { c.critical_breakage_energy = -2; }), constant(0), iso,
                 "critical_breakage_energy");
  expect_invalid(with([](auto& c) { c.critical_state_ratio = 0; }), constant(0), iso,
                 "critical_state_ratio");
  expect_invalid(with([](auto& c) { c.reference_pressure = std::nan(""); }), constant(0), iso,
                 "reference_pressure");
  expect_invalid(with([](auto& c) { c.initial_pressure = 10e6; }), constant(0), iso,
                 "critical breakage pressure");
  expect_invalid(ok, constant(91), iso, "coupling angle");
  expect_invalid(ok, constant(-1), iso, "coupling angle");
  expect_invalid(ok, constant(0), path(LoadingPath::kIsotropic, 0.3, 0), "increments");
  expect_invalid(ok, constant(0), path(LoadingPath::kOedometric, -0.1), "final strain");
  LoadingRequest oedometric_pressure = path(LoadingPath::kOedometric);
  oedometric_pressure.control = LoadingControl::kPressure;
  oedometric_pressure.final_pressure = 5e6;
  expect_invalid(ok, constant(0), oedometric_pressure, "isotropic path only");
}

}  // namespace
}  // namespace fragdem::theory
