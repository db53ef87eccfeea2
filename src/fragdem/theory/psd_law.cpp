#include "fragdem/theory/psd_law.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fragdem::theory {

double PsdLaw::ultimate(double r) const {
  if (r <= 0) return 0.0;
  return r >= r_max ? 1.0 : std::pow(r / r_max, 3.0 - alpha);
}

double PsdLaw::uniform(double r) const {
  if (r <= r_b) return 0.0;
  return r >= r_max ? 1.0 : (r - r_b) / (r_max - r_b);
}

double PsdLaw::passing(double r) const { return (1.0 - a) * uniform(r) + a * ultimate(r); }

namespace {

// For fixed r_b: F_c - F = a (F_u - F_b) - (F - F_b), so a = sum(g h) / sum(g g) with
// g = F_u - F_b and h = F - F_b.
PsdLawFit best_a(std::span<const PsdPointRadius> pts, PsdLaw law) {
  double gh = 0, gg = 0;
  for (const auto& p : pts) {
    law.a = 0;
    const double fb = law.uniform(p.r), fu = law.ultimate(p.r);
    gh += (fu - fb) * (p.passing - fb);
    gg += (fu - fb) * (fu - fb);
  }
  law.a = gg > 0 ? std::clamp(gh / gg, 0.0, 1.0) : 0.0;
  double ss = 0;
  for (const auto& p : pts) ss += std::pow(law.passing(p.r) - p.passing, 2);
  return {law, std::sqrt(ss / static_cast<double>(pts.size()))};
}

}  // namespace

PsdLawFit fit_psd_law(std::span<const PsdPointRadius> points, double r_max, double alpha) {
  if (points.size() < 2) throw std::invalid_argument("fit_psd_law: at least two points are needed");
  if (!(r_max > 0)) throw std::invalid_argument("fit_psd_law: r_max must be > 0");
  if (!(alpha < 3)) throw std::invalid_argument("fit_psd_law: alpha must be < 3");
  for (const auto& p : points)
    if (!(p.r > 0 && p.r <= r_max && p.passing >= 0 && p.passing <= 1))
      throw std::invalid_argument(
          "fit_psd_law: points must have 0 < r <= r_max and 0 <= passing <= 1");
  PsdLaw law;
  law.r_max = r_max;
  law.alpha = alpha;
  auto at = [&](double rb) {
    law.r_b = rb;
    return best_a(points, law);
  };
  constexpr int kScan = 400;
  PsdLawFit best = at(r_max / (kScan + 1));
  int best_k = 1;
  for (int k = 2; k <= kScan; ++k) {
    const auto f = at(r_max * k / (kScan + 1));
    if (f.rms < best.rms) {
      best = f;
      best_k = k;
    }
  }
  // Golden-section refinement between the scan neighbours of the best value.
  double lo = r_max * (best_k - 1) / (kScan + 1), hi = r_max * (best_k + 1) / (kScan + 1);
  lo = std::max(lo, 1e-9 * r_max);
  const double g = (std::sqrt(5.0) - 1) / 2;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  auto f1 = at(x1), f2 = at(x2);
  for (int it = 0; it < 100; ++it) {
    if (f1.rms <= f2.rms) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = at(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = at(x2);
    }
  }
  const auto refined = f1.rms <= f2.rms ? f1 : f2;
  return refined.rms <= best.rms ? refined : best;
}

}  // namespace fragdem::theory
