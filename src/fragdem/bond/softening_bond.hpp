// The displacement-softening contact bond of seed sec. 6.3.1 (fig. 6.6; after Ma & Huang
// 2018): a bond at the contact point of two balls that carries tension and shear force, no
// moment.  Compression is the contact law's (the two act in parallel; the bond's normal part
// is zero while the surfaces overlap).
//
// Normal, with u_n = |x_b - x_a| - (R_a + R_b) the opening of the gap:
//   F = k_nl u_n                     up to F_max = A0 sigma_t at u_p = F_max / k_nl      (6.3)
//   F = F_max - k_ns (u_n - u_p)     down to zero at u_f = u_p + F_max / k_ns
// with A0 = pi (R_a + R_b)^2 / 4 and k_ns from the fracture energy G_f: the area under the
// curve, F_max u_f / 2, equals G_f A0 (eq. 6.9).  Shear: the same shape with k_sl = k_nl /
// (k_nl / k_sl) and F_max^s = (tau / sigma_t) F_max, the softening stiffness k_ss = k_ns k_sl
// / k_nl (similar triangles: u_f / u_p is the same in both modes).  The seed does not say which
// shape the shear branch has; the bond type's `shear_softening` chooses it ("shape", the
// default, as above; "energy": G_f A0 under the shear curve too, brittle where the elastic
// triangle alone holds more; "brittle").  A brittle branch is an infinite k_ss: the envelope
// drops to zero past the peak.
//
// Unloading and reloading (the seed does not say; this is the rule of continuum damage
// mechanics): each spring has its damage, D_n for the normal and D_s for the shear one,
//   F_n = (1 - D_n) k_nl max(u_n, 0)        F_s = -(1 - D_s) k_sl u_s
// A damage never decreases; each step it rises to what its envelope demands at the current
// displacement, D_i = max(D_i,old, D_i(u)), where D_i(u) is the damage at which the secant
// (1 - D) k u meets the envelope.  So a bond unloads and reloads along the secant to the
// origin in either mode.
//
// Interaction of the modes: none before failure, as in the seed (sec. 6.3.1: the shear
// strength is much higher than the tensile one and "shear stress does not affect the bond
// breakage"; fig. 6.6 gives the two curves apart).  The bond is gone when either damage
// reaches 1, i.e. when either opening reaches its u_f, and then carries nothing in either
// mode; its failure mode is the one that reached 1.  A single damage for both springs (the
// first version) is what a continuum damage model would do, but with the seed's parameters
// u_f / u_p is ~400 (G_f = 80 N/m, sigma_t = 3.85 MPa, 1 mm balls): D_n is already 1/2 at
// twice the peak opening, so a bond that had barely entered its tensile softening lost half
// its shear stiffness and strength; the mortar's UCS came out at 1.4 MPa instead of 61 MPa.
//
// Energy: stored U = ((1 - D_n) k_nl u_n+^2 + (1 - D_s) k_sl |u_s|^2) / 2; damage dissipates
// dD_n k_nl u_n+^2 / 2 + dD_s k_sl |u_s|^2 / 2.  Over a step the trapezoid rule of velocity
// Verlet gives exactly dD_n k_nl u0 u1 / 2 + dD_s k_sl u_s0 . u_s1 / 2 (u0, u1 the openings
// before and after).  Under a monotonic pull to failure the dissipation sums to G_f A0.
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "fragdem/bond/bond_frame.hpp"

namespace fragdem::bond {

// One mode's bilinear envelope.
struct SofteningEnvelope {
  double k_load = 0;  // loading stiffness [N/m]
  double f_max = 0;   // peak force [N]
  double k_soft = 0;  // softening stiffness [N/m] (infinite: brittle)

  [[nodiscard]] double u_peak() const { return f_max / k_load; }
  [[nodiscard]] double u_final() const { return u_peak() + f_max / k_soft; }
  // The envelope force at opening u >= 0.
  [[nodiscard]] double force(double u) const {
    return std::max(0.0, std::min(k_load * u, f_max - k_soft * (u - u_peak())));
  }
  // D(u): (1 - D) k_load u = force(u); zero for u <= u_peak, one from u_final on.
  [[gnu::always_inline]] [[nodiscard]] double damage(double u) const {
    const double secant = k_load * u;
    // Below half the peak the envelope is the secant and D is exactly zero: the common case
    // of a bond pass, spared its two divisions (the full expression gives the same zero).
    if (secant < 0.5 * f_max) return 0.0;
    const double up = f_max / k_load;
    const double env = std::max(0.0, std::min(secant, f_max - k_soft * (u - up)));
    return env < secant ? 1.0 - env / secant : 0.0;  // env <= secant always; equal: D = 0
  }
};

// The A0 of seed eq. 6.3: a disc whose radius is the balls' mean radius, pi (R_a + R_b)^2 / 4.
[[nodiscard]] inline double softening_bond_area(double ra, double rb) {
  return 0.25 * std::numbers::pi * (ra + rb) * (ra + rb);
}

// Seed eq. 6.9: the softening stiffness that makes the area under the envelope equal to
// `fracture_work` = G_f A0.  Returns a negative value when no softening branch can hold that
// little energy (2 G_f A0 k_nl <= F_max^2: the elastic triangle alone holds more), which the
// caller reports; a zero fracture energy is not allowed either.
[[nodiscard]] inline double softening_stiffness(double f_max, double k_load, double fracture_work) {
  const double denominator = 2.0 * fracture_work * k_load - f_max * f_max;
  if (!(denominator > 0.0)) return -1.0;
  return f_max * f_max * k_load / denominator;
}

// ---------------------------------------------------------------------------------------------
// The update of one bond, in plain scalar components so that the bond pass can run it over
// SIMD lanes (engine/softening_bond_forces.cpp).
struct SofteningBondLaneIn {
  detail::V3 d;         // xb - xa [m]
  detail::V3 dv;        // vb - va [m/s] (half-step velocities)
  detail::V3 wa, wb;    // [rad/s]
  double ra, rb;        // ball radii [m]
  detail::V3 n0;        // unit normal of the previous step
  detail::V3 us;        // shear displacement before the step [m]
  double un0;           // normal opening before the step [m]
  double damage;        // D_n before the step
  double shear_damage;  // D_s before the step
  double kn, ks, fn_max, fs_max, kn_soft, ks_soft;
};

struct SofteningBondLaneOut {
  detail::V3 n, us;                        // new normal and shear displacement
  double un, damage, shear_damage;         // new opening and damages
  detail::V3 force_b, torque_a, torque_b;  // force on b (a gets the opposite), torques
  double aa;                               // centre of a to the contact point along n [m]
  double dissipated;                       // by damage this step [J]
  double stored;    // ((1 - D_n) kn un+^2 + (1 - D_s) ks |us|^2) / 2 after the step [J]
  double released;  // a failing bond: its stored energy, mean of before and after [J]
  bool broken;      // a damage reached 1: no force acts
  bool tensile;     // D_n reached 1 (else D_s did)
};

[[gnu::always_inline]] inline SofteningBondLaneOut softening_bond_lane(
    const SofteningBondLaneIn& in, double dt) {
  using detail::V3, detail::dot, detail::cross;
  SofteningBondLaneOut out;
  const double dist = std::sqrt(dot(in.d, in.d));
  const V3 n = (1.0 / dist) * in.d;
  const V3 nsum = in.n0 + n;
  const V3 nm = (1.0 / std::sqrt(dot(nsum, nsum))) * nsum;  // the normal at mid-step
  const auto carry = PlaneCarry::make(in.n0, n, 0.5 * dot(in.wa + in.wb, n) * dt);
  const V3 us0 = carry.apply(in.us);
  // Contact point halfway across the gap; its relative displacement over the step.
  const double aa = 0.5 * (dist + in.ra - in.rb), ab = dist - aa;
  const V3 du = dt * (in.dv - cross(ab * in.wb + aa * in.wa, nm));
  V3 dus = du - dot(du, nm) * nm;
  dus = dus - dot(dus, n) * n;
  const V3 us = us0 + dus;
  const double un = dist - (in.ra + in.rb);
  const double u1 = std::max(un, 0.0), u0 = std::max(in.un0, 0.0);
  const double us2 = dot(us, us);

  const SofteningEnvelope normal{in.kn, in.fn_max, in.kn_soft};
  const SofteningEnvelope shear{in.ks, in.fs_max, in.ks_soft};
  const double dn = std::max(in.damage, normal.damage(u1));
  // |u_s| (a square root) only where the shear force may be past half its peak: below it the
  // envelope's damage is zero (SofteningEnvelope::damage), the same as computing it.
  const bool shear_low = in.ks * in.ks * us2 < 0.25 * in.fs_max * in.fs_max;
  const double ds =
      shear_low ? in.shear_damage : std::max(in.shear_damage, shear.damage(std::sqrt(us2)));
  out.broken = dn >= 1.0 || ds >= 1.0;
  out.tensile = dn >= 1.0;
  // A failed bond carries nothing in either mode.
  const double keep_n = out.broken ? 0.0 : 1.0 - dn, keep_s = out.broken ? 0.0 : 1.0 - ds;
  const double wn1 = in.kn * u1 * u1, ws1 = in.ks * us2;
  out.stored = 0.5 * (keep_n * wn1 + keep_s * ws1);
  out.dissipated =
      0.5 * ((dn - in.damage) * in.kn * u0 * u1 + (ds - in.shear_damage) * in.ks * dot(us0, us));
  out.released = 0.25 * ((1.0 - in.damage) * (in.kn * u0 * u0 + wn1) +
                         (1.0 - in.shear_damage) * (in.ks * dot(us0, us0) + ws1));

  const double fn = keep_n * in.kn * u1;  // tension, pulls b towards a
  const V3 fs = (-keep_s * in.ks) * us;   // on b
  const V3 nxfs = cross(n, fs);
  out.n = n;
  out.us = us;
  out.un = un;
  out.damage = dn;
  out.shear_damage = ds;
  out.aa = aa;
  out.force_b = fs - fn * n;
  out.torque_b = (-ab) * nxfs;
  out.torque_a = (-aa) * nxfs;
  return out;
}

}  // namespace fragdem::bond
