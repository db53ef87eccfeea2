// The parallel bond of Potyondy & Cundall (2004), seed eqs. 3.5-3.7: a short elastic cylinder
// of radius R glued across the contact of two balls, carrying normal and shear force and
// twisting and bending moment, in parallel with the ordinary contact law of the two balls.
//
// Geometry (P&C 2004 eq. 6): A = pi R^2, I = pi R^4 / 4, J = pi R^4 / 2.
// Increments (seed eqs. 3.6-3.7), with dU and dtheta the relative displacement and rotation of
// b with respect to a over the step, at the contact point:
//   dFn = kn A dUn (tension > 0)   dFs = -ks A dUs   dMn = -ks J dtheta_n   dMs = -kn I dtheta_s
// The normal force is kept in its equivalent total form Fn = kn A (d - d0), d0 the centre
// distance when the bond formed: summing dUn over the steps of a rotating pair would drift
// (the chord of each step is not normal to the new axis), the total form cannot.  The
// increments of the other three are taken in the frame of the step's mid-point normal.
// Maximum stresses on the bond's periphery (P&C 2004 eq. 8, tension positive):
//   sigma = Fn / A + |Ms| R / I      tau = |Fs| / A + |Mn| R / J
// The bond fails when sigma >= sigma_c or tau >= tau_c.
//
// The shear force and bending moment are vectors in the contact plane, which turns with the
// pair: before each increment they are carried to the new plane by the rotation taking the old
// normal onto the new one (Rodrigues, exact) and turned about the normal by the pair's mean
// spin (a Cayley rotation, norm-preserving), so a rigid rotation of the bonded pair neither
// loads the bond nor changes its stored energy.
#pragma once
#include <cmath>
#include <numbers>

#include "fragdem/bond/bond_frame.hpp"
#include "fragdem/core/vec3.hpp"

namespace fragdem::bond {

struct ParallelBondSection {
  double area = 0, inertia = 0, polar = 0;  // A, I, J
  static ParallelBondSection of(double r) {
    const double r2 = r * r;
    return {std::numbers::pi * r2, 0.25 * std::numbers::pi * r2 * r2,
            0.5 * std::numbers::pi * r2 * r2};
  }
};

// The state one bond carries between steps (references into the BondStore arrays).
struct ParallelBondState {
  double rest_length;  // d0 [m]
  double& fn;
  Vec3& fs;
  double& mn;
  Vec3& ms;
  Vec3& normal;
};

struct ParallelBondResult {
  Vec3 force_b = Vec3::Zero();  // on b; a gets the opposite
  Vec3 torque_a = Vec3::Zero();
  Vec3 torque_b = Vec3::Zero();
  Vec3 contact = Vec3::Zero();  // contact point
  double sigma = 0, tau = 0;    // maximum tensile and shear stress [Pa]
  double strain_energy = 0;     // stored after the update [J]
  bool broken = false;
  bool tensile = false;  // failure mode when broken
};

// Stored elastic energy of a bond with the given section and forces:
//   Fn^2 / (2 kn A) + |Fs|^2 / (2 ks A) + Mn^2 / (2 ks J) + |Ms|^2 / (2 kn I).
[[gnu::always_inline]] inline double parallel_bond_energy(double kn, double ks,
                                                          const ParallelBondSection& s, double fn,
                                                          const Vec3& fs, double mn,
                                                          const Vec3& ms) {
  double e = 0;
  if (kn > 0) e += fn * fn / (2 * kn * s.area) + ms.squaredNorm() / (2 * kn * s.inertia);
  if (ks > 0) e += fs.squaredNorm() / (2 * ks * s.area) + mn * mn / (2 * ks * s.polar);
  return e;
}

// ---------------------------------------------------------------------------------------------
// The update of one bond in plain scalar components, so that the bond pass can run it over
// SIMD lanes (engine/bond_forces.cpp: gather, vector kernel, scatter).  Branch-free: the two
// rotations are applied as selects (bond/bond_frame.hpp), the failure test is a mask.

struct ParallelBondLaneIn {
  detail::V3 d;       // xb - xa [m]
  detail::V3 dv;      // vb - va [m/s]
  detail::V3 wa, wb;  // [rad/s]
  double ra, rb;      // ball radii [m]
  detail::V3 n0;      // unit normal of the previous step
  detail::V3 fs, ms;  // shear force [N], bending moment [N m] before the step
  double mn;          // twisting moment [N m] before the step
  double rest_length, radius, kn, ks, sigma_c, tau_c;
};

struct ParallelBondLaneOut {
  detail::V3 n, fs, ms;  // the new state (with fn and mn)
  double fn, mn;
  detail::V3 force_b, torque_a, torque_b;  // force on b (a gets the opposite), torques
  double aa;                               // centre of a to the contact point along n [m]
  bool broken;  // the bond fails this step: its forces must not be applied
};

// The hot path has two square roots and four divisions.  The failure test is the stress
// criterion multiplied through by A R > 0 and compared squared (no root, no division),
//   sigma >= sigma_c  <=>  4 |Ms| >= R (sigma_c A - Fn)
//   tau   >= tau_c    <=>  R |Fs| >= R tau_c A - 2 |Mn|       (A/I = 4/R^2, A/J = 2/R^2),
// so the stresses themselves are evaluated only for a bond that fails (parallel_bond_failure).
[[gnu::always_inline]] inline ParallelBondLaneOut parallel_bond_lane(const ParallelBondLaneIn& in,
                                                                     double dt) {
  using detail::V3;
  ParallelBondLaneOut out;
  const V3 d = in.d, n0 = in.n0;
  const double dist = std::sqrt(dot(d, d));
  const V3 n = (1.0 / dist) * d;
  const V3 nsum = n0 + n;
  const V3 nm = (1.0 / std::sqrt(dot(nsum, nsum))) * nsum;  // the normal at mid-step
  // Carry the shear force and bending moment into the new contact plane, turned with the pair.
  const auto carry = PlaneCarry::make(n0, n, 0.5 * dot(in.wa + in.wb, n) * dt);
  V3 fs = carry.apply(in.fs);
  V3 ms = carry.apply(in.ms);

  // Contact point halfway across the gap (or overlap) between the surfaces.
  const double aa = 0.5 * (dist + in.ra - in.rb), ab = dist - aa;
  const V3 du = dt * (in.dv - cross(ab * in.wb + aa * in.wa, nm));
  V3 dus = du - dot(du, nm) * nm;
  dus = dus - dot(dus, n) * n;
  const V3 dth = dt * (in.wb - in.wa);
  const double dthn = dot(dth, nm);
  V3 dths = dth - dthn * nm;
  dths = dths - dot(dths, n) * n;

  const double r = in.radius, r2 = r * r;
  const double area = std::numbers::pi * r2, inertia = 0.25 * std::numbers::pi * r2 * r2,
               polar = 0.5 * std::numbers::pi * r2 * r2;
  const double fn = in.kn * area * (dist - in.rest_length);
  fs = fs - (in.ks * area) * dus;
  const double mn = in.mn - in.ks * polar * dthn;
  ms = ms - (in.kn * inertia) * dths;

  // A bond without a section (r = 0) carries nothing and never fails.
  const double x = r * (in.sigma_c * area - fn);
  const double y = r * in.tau_c * area - 2.0 * std::abs(mn);
  // Bitwise, not short-circuit: no branch in the SIMD loop.
  out.broken = (r > 0.0) & ((x <= 0.0) | (16.0 * dot(ms, ms) >= x * x) | (y <= 0.0) |
                            (r2 * dot(fs, fs) >= y * y));

  const V3 nxfs = cross(n, fs);
  const V3 moment_b = mn * n + ms;
  out.n = n;
  out.fs = fs;
  out.ms = ms;
  out.fn = fn;
  out.mn = mn;
  out.aa = aa;
  out.force_b = fs - fn * n;
  out.torque_b = moment_b - ab * nxfs;
  out.torque_a = (-aa) * nxfs - moment_b;
  return out;
}

// What a failing bond held: the periphery stresses (P&C 2004 eq. 8) and the failure mode from
// the state of the step it failed in (fn .. ms), and the energy it gives up.  No force acts:
// the bond is gone before its force acts.  Velocity Verlet moved the balls this step under the
// old force for half a kick only, so the energy the bond gives up is the mean of its energies
// before (fn0 .. ms0) and after the step (exact to second order in the step; either end alone
// leaves a first-order error of F dU / 2 per break in the ledger).
struct ParallelBondFailure {
  double sigma = 0, tau = 0, energy = 0;
  bool tensile = false;
};
inline ParallelBondFailure parallel_bond_failure(double radius, double kn, double ks,
                                                 double sigma_c, double tau_c, double fn,
                                                 const Vec3& fs, double mn, const Vec3& ms,
                                                 double fn0, const Vec3& fs0, double mn0,
                                                 const Vec3& ms0) {
  const auto sec = ParallelBondSection::of(radius);
  ParallelBondFailure f;
  f.sigma = fn / sec.area + ms.norm() * radius / sec.inertia;
  f.tau = fs.norm() / sec.area + std::abs(mn) * radius / sec.polar;
  f.tensile = f.sigma / sigma_c >= f.tau / tau_c;
  f.energy = 0.5 * (parallel_bond_energy(kn, ks, sec, fn, fs, mn, ms) +
                    parallel_bond_energy(kn, ks, sec, fn0, fs0, mn0, ms0));
  return f;
}

// Advances one bond by a step of length dt (the single-bond form of parallel_bond_lane, on
// Vec3).  xa, xb are the new centres; va, vb, wa, wb the half-step velocities of velocity
// Verlet, whose product with dt is the exact displacement over the step.  `want_energy` =
// false skips the stored energy (needed only on reporting steps); for a bond that fails,
// strain_energy is what it gives up (parallel_bond_failure).
[[gnu::always_inline]] inline ParallelBondResult parallel_bond_update(
    ParallelBondState st, double radius, double kn, double ks, double sigma_c, double tau_c,
    const Vec3& xa, const Vec3& xb, double ra, double rb, const Vec3& va, const Vec3& vb,
    const Vec3& wa, const Vec3& wb, double dt, bool want_energy = true) {
  auto v3 = [](const Vec3& v) { return detail::V3{v.x(), v.y(), v.z()}; };
  auto vec = [](const detail::V3& v) { return Vec3(v.x, v.y, v.z); };
  const ParallelBondLaneIn in{
      v3(xb - xa), v3(vb - va), v3(wa),         v3(wb), ra, rb, v3(st.normal), v3(st.fs),
      v3(st.ms),   st.mn,       st.rest_length, radius, kn, ks, sigma_c,       tau_c};
  const auto o = parallel_bond_lane(in, dt);
  const double fn0 = st.fn, mn0 = st.mn;
  const Vec3 fs0 = st.fs, ms0 = st.ms;
  st.fn = o.fn;
  st.fs = vec(o.fs);
  st.mn = o.mn;
  st.ms = vec(o.ms);
  st.normal = vec(o.n);
  ParallelBondResult out;
  out.contact = xa + o.aa * st.normal;
  out.broken = o.broken;
  if (o.broken) {
    const auto f = parallel_bond_failure(radius, kn, ks, sigma_c, tau_c, st.fn, st.fs, st.mn, st.ms,
                                         fn0, fs0, mn0, ms0);
    out.sigma = f.sigma;
    out.tau = f.tau;
    out.tensile = f.tensile;
    out.strain_energy = f.energy;
    return out;  // no force
  }
  if (want_energy)
    out.strain_energy =
        parallel_bond_energy(kn, ks, ParallelBondSection::of(radius), st.fn, st.fs, st.mn, st.ms);
  out.force_b = vec(o.force_b);
  out.torque_a = vec(o.torque_a);
  out.torque_b = vec(o.torque_b);
  return out;
}

}  // namespace fragdem::bond
