#include "fragdem/theory/breakage_loading_path.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace fragdem::theory {
namespace {

void validate_request(const BreakageParameters& c, const Coupling& w, const LoadingRequest& r) {
  if (w.kind == CouplingKind::kConstant && !(w.omega >= 0 && w.omega <= std::numbers::pi / 2))
    throw std::invalid_argument(fmt::format(
        "breakage mechanics: coupling angle omega = {} rad is out of range; expected 0 to pi/2",
        w.omega));
  if (r.increments < 1)
    throw std::invalid_argument(fmt::format(
        "breakage mechanics: increments = {} is out of range; expected at least 1", r.increments));
  if (r.control == LoadingControl::kPressure) {
    if (r.path != LoadingPath::kIsotropic)
      throw std::invalid_argument(
          "breakage mechanics: pressure control is for the isotropic path only; expected "
          "strain control on the oedometric path");
    if (!(r.final_pressure > c.initial_pressure))
      throw std::invalid_argument(fmt::format(
          "breakage mechanics: final pressure {} Pa is out of range; expected above the initial "
          "pressure {} Pa",
          r.final_pressure, c.initial_pressure));
  } else if (!(r.final_strain > 0 && r.final_strain < 1)) {
    throw std::invalid_argument(
        fmt::format("breakage mechanics: final strain {} is out of range; expected 0 < strain < 1",
                    r.final_strain));
  }
}

// The volumetric strain increment that brings the isotropic pressure to `target`: a bracket
// grown from the elastic tangent estimate, then bisection to 1e-12 relative in p.
BreakageState pressure_step(const BreakageParameters& c, const Coupling& w, const BreakageState& s,
                            double target) {
  const auto p_after = [&](double d) { return stress(c, update(c, w, s, d, 0)).p; };
  const double p = stress(c, s).p;
  const double m = c.stiffness_exponent;
  const double tangent = (1 - c.grading_index * s.breakage) * c.bulk_stiffness *
                         std::pow(c.reference_pressure, 1 - m) * std::pow(p, m);
  double lo = 0, hi = (target - p) / tangent;
  while (p_after(hi) < target) {
    lo = hi;
    hi *= 2;
    if (hi > 1)
      throw std::runtime_error(fmt::format(
          "breakage mechanics: the pressure {} Pa cannot be reached; the response stays at "
          "p = {} Pa (a perfectly plastic plateau, e.g. omega = 90 deg); expected a final "
          "pressure below the plateau, or strain control",
          target, p_after(lo)));
  }
  for (int it = 0; it < 200 && hi - lo > 1e-16; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double pm = p_after(mid);
    if (std::abs(pm - target) <= 1e-12 * target) return update(c, w, s, mid, 0);
    (pm < target ? lo : hi) = mid;
  }
  return update(c, w, s, hi, 0);
}

BreakageRecord record(const BreakageParameters& c, const BreakageState& s, const BreakageState& s0,
                      double axial_per_volumetric) {
  BreakageRecord r;
  const StressInvariants t = stress(c, s);
  r.p = t.p;
  r.q = t.q;
  const double ev = s.elastic_volumetric + s.plastic_volumetric;
  r.volumetric_strain = ev - (s0.elastic_volumetric + s0.plastic_volumetric);
  r.axial_strain = axial_per_volumetric * r.volumetric_strain;
  r.breakage = s.breakage;
  r.yield_residual = yield_function(c, s);
  r.stored_energy = free_energy(c, s) - free_energy(c, s0);
  r.state = s;
  return r;
}

}  // namespace

std::vector<BreakageRecord> run_loading_path(const BreakageParameters& c, const Coupling& w,
                                             const LoadingRequest& req) {
  validate(c);
  validate_request(c, w, req);
  const bool oedometric = req.path == LoadingPath::kOedometric;
  const double axial_per_volumetric = oedometric ? 1.0 : 1.0 / 3.0;
  const BreakageState s0 = initial_state(c);
  std::vector<BreakageRecord> out;
  out.reserve(static_cast<std::size_t>(req.increments) + 1);
  out.push_back(record(c, s0, s0, axial_per_volumetric));
  BreakageState s = s0;
  const double d_strain = req.final_strain / req.increments;
  for (int k = 1; k <= req.increments; ++k) {
    BreakageState next;
    if (req.control == LoadingControl::kPressure) {
      const double target =
          c.initial_pressure + (req.final_pressure - c.initial_pressure) * k / req.increments;
      next = pressure_step(c, w, s, target);
    } else {
      next = update(c, w, s, d_strain, oedometric ? 2.0 / 3.0 * d_strain : 0.0);
    }
    const BreakageRecord& a = out.back();
    BreakageRecord b = record(c, next, s0, axial_per_volumetric);
    b.step = k;
    // Trapezoidal increments of work and dissipation (header).
    const double pm = 0.5 * (a.p + b.p), qm = 0.5 * (a.q + b.q);
    const double d_ev = (next.elastic_volumetric + next.plastic_volumetric) -
                        (s.elastic_volumetric + s.plastic_volumetric);
    const double d_es =
        (next.elastic_shear + next.plastic_shear) - (s.elastic_shear + s.plastic_shear);
    const double d_work = pm * d_ev + qm * d_es;
    const double d_phi_b =
        0.5 * (breakage_energy(c, s) + breakage_energy(c, next)) * (next.breakage - s.breakage);
    const double d_phi_p = pm * (next.plastic_volumetric - s.plastic_volumetric) +
                           qm * (next.plastic_shear - s.plastic_shear);
    b.work = a.work + d_work;
    b.breakage_dissipation = a.breakage_dissipation + d_phi_b;
    b.plastic_dissipation = a.plastic_dissipation + d_phi_p;
    b.yielding = next.breakage != s.breakage || next.plastic_volumetric != s.plastic_volumetric ||
                 next.plastic_shear != s.plastic_shear;
    // Zero before yield (seed fig. 5.3); +infinity where only plastic work is done (omega = 90).
    if (d_phi_b > 0)
      b.dissipation_ratio = d_phi_p / d_phi_b;
    else
      b.dissipation_ratio = d_phi_p > 0 ? std::numeric_limits<double>::infinity() : 0.0;
    out.push_back(b);
    s = next;
  }
  return out;
}

}  // namespace fragdem::theory
