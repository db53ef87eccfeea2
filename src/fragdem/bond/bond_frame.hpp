// Carrying a bond's shear vectors along when the bonded pair turns: a vector in the old
// contact plane is turned onto the new plane by the rotation taking the old normal n0 onto
// the new normal n (Rodrigues, exact), then about n by the pair's mean spin over the step (a
// Cayley rotation, norm-preserving).  A rigid rotation of the pair thus leaves a bond's
// stored shear force or displacement unchanged in the pair's own frame: it neither loads the
// bond nor changes its energy.  Branch-free (selects), so bond passes can run it over SIMD
// lanes: when the normal has not turned, c = 1 and the axis is zero, an exact identity.
#pragma once
#include <cmath>

namespace fragdem::bond {

namespace detail {
struct V3 {
  double x, y, z;
};
[[gnu::always_inline]] inline V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
[[gnu::always_inline]] inline V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
[[gnu::always_inline]] inline V3 operator*(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
[[gnu::always_inline]] inline double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
[[gnu::always_inline]] inline V3 cross(V3 a, V3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
}  // namespace detail

struct PlaneCarry {
  detail::V3 n, axis;  // new unit normal; n0 x n (|axis| = sin of the turn)
  double c, k;         // cos of the turn; 1 / (1 + c)
  double ca, cb;       // Cayley rotation about n by the mean spin

  // n0, n: the old and new unit normals; spin: the pair's mean spin about n times dt [rad].
  [[gnu::always_inline]] static PlaneCarry make(detail::V3 n0, detail::V3 n, double spin) {
    using detail::cross, detail::dot;
    PlaneCarry p;
    p.n = n;
    const double c0 = dot(n0, n);
    const bool turn = c0 < 1.0;  // c >= 1 only when the normal has not turned
    p.c = turn ? c0 : 1.0;
    const detail::V3 ax = cross(n0, n);
    p.axis = {turn ? ax.x : 0.0, turn ? ax.y : 0.0, turn ? ax.z : 0.0};
    p.k = 1.0 / (1.0 + p.c);
    const double h = 0.5 * spin, inv = 1.0 / (1.0 + h * h);
    p.ca = (1.0 - h * h) * inv;
    p.cb = 2.0 * h * inv;
    return p;
  }
  // The vector carried into the new plane, with the round-off out-of-plane part removed so
  // that the normal/shear decomposition stays exact.
  [[gnu::always_inline]] detail::V3 apply(detail::V3 v) const {
    using detail::cross, detail::dot;
    detail::V3 r = c * v + cross(axis, v) + (k * dot(axis, v)) * axis;
    r = ca * r + cb * cross(n, r);
    return r - dot(r, n) * n;
  }
};

}  // namespace fragdem::bond
