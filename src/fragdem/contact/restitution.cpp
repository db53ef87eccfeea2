#include "fragdem/contact/restitution.hpp"

#include <cmath>
#include <mutex>
#include <numbers>
#include <utility>
#include <vector>

namespace fragdem::contact {

double linear_damping_ratio(double e) {
  if (e >= 1.0) return 0.0;
  const double l = std::log(e);
  return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

double hertz_restitution(double zeta) {
  if (zeta <= 0.0) return 1.0;
  // RK4 on y = (xi, xi'); the contact lasts about 3.2 time units for zeta = 0.
  const double c = 2.0 * std::sqrt(1.5) * zeta;
  auto accel = [c](double xi, double v) {
    const double p = xi > 0 ? xi : 0.0;
    return -p * std::sqrt(p) - c * std::sqrt(std::sqrt(p)) * v;
  };
  double xi = 0.0, v = 1.0;
  const double h = 2e-4;
  for (int n = 0; n < 1000000; ++n) {
    const double k1x = v, k1v = accel(xi, v);
    const double k2x = v + 0.5 * h * k1v, k2v = accel(xi + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = accel(xi + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = accel(xi + h * k3x, v + h * k3v);
    const double xi_new = xi + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double v_new = v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (xi_new <= 0.0 && n > 0) {
      // Linear interpolation of the exit velocity to the instant xi = 0.
      const double s = xi / (xi - xi_new);
      return -(v + s * (v_new - v));
    }
    if (v_new >= 0.0 && xi_new < 1e-12 && n > 10) return 0.0;  // stuck: fully damped
    xi = xi_new;
    v = v_new;
  }
  return 0.0;
}

double hertz_damping_ratio(double e) {
  if (e >= 1.0) return 0.0;
  // Memo (verification-suite fix): one inversion costs ~1e6 RK4 steps (~0.1 s), and the
  // PairTable asks for every ordered material pair and again for every override and on every
  // Engine::initialise/refresh_materials, which made a 3-material world take ~0.3 s to set up.
  // The result depends on e only, so each distinct e is solved once per process.
  static std::mutex memo_mutex;
  static std::vector<std::pair<double, double>> memo;  // (e, zeta)
  {
    const std::lock_guard<std::mutex> lock(memo_mutex);
    for (const auto& [me, mz] : memo)
      if (me == e) return mz;
  }
  double lo = 0.0, hi = 1.0;
  while (hertz_restitution(hi) > e && hi < 1e3) hi *= 2.0;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (hertz_restitution(mid) > e ? lo : hi) = mid;
  }
  const double zeta = 0.5 * (lo + hi);
  const std::lock_guard<std::mutex> lock(memo_mutex);
  memo.emplace_back(e, zeta);
  return zeta;
}

}  // namespace fragdem::contact
