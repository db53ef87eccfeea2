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

#include "fragdem/core/vec3.hpp"

namespace fragdem::bond {

struct ParallelBondSection {
  double area = 0, inertia = 0, polar = 0;  // A, I, J
  static ParallelBondSection of(double r) {
    const double r2 = r * r;
    return {std::numbers::pi * r2, 0.25 * std::numbers::pi * r2 * r2, 0.5 * std::numbers::pi * r2 * r2};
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
  Vec3 force_b = Vec3::Zero();    // on b; a gets the opposite
  Vec3 torque_a = Vec3::Zero();
  Vec3 torque_b = Vec3::Zero();
  Vec3 contact = Vec3::Zero();    // contact point
  double sigma = 0, tau = 0;      // maximum tensile and shear stress [Pa]
  double strain_energy = 0;       // stored after the update [J]
  bool broken = false;
  bool tensile = false;           // failure mode when broken
};

// Stored elastic energy of a bond with the given section and forces:
//   Fn^2 / (2 kn A) + |Fs|^2 / (2 ks A) + Mn^2 / (2 ks J) + |Ms|^2 / (2 kn I).
[[gnu::always_inline]] inline double parallel_bond_energy(double kn, double ks, const ParallelBondSection& s,
                                                          double fn, const Vec3& fs, double mn, const Vec3& ms) {
  double e = 0;
  if (kn > 0) e += fn * fn / (2 * kn * s.area) + ms.squaredNorm() / (2 * kn * s.inertia);
  if (ks > 0) e += fs.squaredNorm() / (2 * ks * s.area) + mn * mn / (2 * ks * s.polar);
  return e;
}

// Advances one bond by a step of length dt.  xa, xb are the new centres; va, vb, wa, wb the
// half-step velocities of velocity Verlet, whose product with dt is the exact displacement
// over the step.
[[gnu::always_inline]] inline ParallelBondResult parallel_bond_update(
    ParallelBondState st, double radius, double kn, double ks, double sigma_c, double tau_c,
    const Vec3& xa, const Vec3& xb, double ra, double rb, const Vec3& va, const Vec3& vb,
    const Vec3& wa, const Vec3& wb, double dt) {
  ParallelBondResult out;
  const double fn0 = st.fn, mn0 = st.mn;
  const Vec3 fs0 = st.fs, ms0 = st.ms;
  const Vec3 d = xb - xa;
  const double dist = d.norm();
  const Vec3 n = d / dist;
  const Vec3 n0 = st.normal;
  const Vec3 nm = (n0 + n).normalized();  // the normal at mid-step
  // Carry the shear force and bending moment into the new contact plane.
  const double c = n0.dot(n);
  if (c < 1.0) {
    const Vec3 axis = n0.cross(n);   // |axis| = sin(angle)
    const double k = 1.0 / (1.0 + c);
    st.fs = c * st.fs + axis.cross(st.fs) + (k * axis.dot(st.fs)) * axis;
    st.ms = c * st.ms + axis.cross(st.ms) + (k * axis.dot(st.ms)) * axis;
  }
  const double spin = 0.5 * (wa + wb).dot(n) * dt;  // mean rotation of the pair about n
  if (spin != 0.0) {
    const double h = 0.5 * spin, inv = 1.0 / (1.0 + h * h);
    st.fs = ((1.0 - h * h) * st.fs + 2.0 * h * n.cross(st.fs)) * inv;
    st.ms = ((1.0 - h * h) * st.ms + 2.0 * h * n.cross(st.ms)) * inv;
  }
  // Remove the round-off out-of-plane part so the decomposition stays exact.
  st.fs -= st.fs.dot(n) * n;
  st.ms -= st.ms.dot(n) * n;
  st.normal = n;

  // Contact point halfway across the gap (or overlap) between the surfaces.
  const double aa = 0.5 * (dist + ra - rb), ab = dist - aa;
  out.contact = xa + aa * n;
  const Vec3 du = (vb - va - (ab * wb + aa * wa).cross(nm)) * dt;
  Vec3 dus = du - du.dot(nm) * nm;
  dus -= dus.dot(n) * n;
  const Vec3 dth = (wb - wa) * dt;
  const double dthn = dth.dot(nm);
  Vec3 dths = dth - dthn * nm;
  dths -= dths.dot(n) * n;

  const auto sec = ParallelBondSection::of(radius);
  st.fn = kn * sec.area * (dist - st.rest_length);
  st.fs -= ks * sec.area * dus;
  st.mn -= ks * sec.polar * dthn;
  st.ms -= kn * sec.inertia * dths;

  out.sigma = st.fn / sec.area + st.ms.norm() * radius / sec.inertia;
  out.tau = st.fs.norm() / sec.area + std::abs(st.mn) * radius / sec.polar;
  out.strain_energy = parallel_bond_energy(kn, ks, sec, st.fn, st.fs, st.mn, st.ms);
  if (out.sigma >= sigma_c || out.tau >= tau_c) {
    out.broken = true;
    out.tensile = out.sigma / sigma_c >= out.tau / tau_c;
    // No force: the bond is gone before its force acts.  Velocity Verlet moved the balls this
    // step under the old force for half a kick only, so the energy the bond gives up is the
    // mean of its energies before and after the step (exact to second order in the step;
    // either end alone leaves a first-order error of F dU / 2 per break in the ledger).
    out.strain_energy = 0.5 * (out.strain_energy + parallel_bond_energy(kn, ks, sec, fn0, fs0, mn0, ms0));
    return out;
  }
  out.force_b = st.fs - st.fn * n;
  const Vec3 nxfs = n.cross(st.fs);
  const Vec3 moment_b = st.mn * n + st.ms;
  out.torque_b = -ab * nxfs + moment_b;
  out.torque_a = -aa * nxfs - moment_b;
  return out;
}

}  // namespace fragdem::bond
