#include "fragdem/genesis/size_distribution.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "fragdem/core/random.hpp"

namespace fragdem::genesis {

namespace {

// Standard normal by Marsaglia's polar method; the second variate of each pair is discarded
// so that the distribution object stays stateless.
double standard_normal(std::mt19937_64& rng) {
  for (;;) {
    const double u = 2 * uniform01(rng) - 1;
    const double v = 2 * uniform01(rng) - 1;
    const double s = u * u + v * v;
    if (s > 0 && s < 1) return u * std::sqrt(-2 * std::log(s) / s);
  }
}

double phi(double t) { return std::exp(-0.5 * t * t) / std::sqrt(2 * std::numbers::pi); }
double big_phi(double t) { return 0.5 * std::erfc(-t / std::numbers::sqrt2); }

// J_k = integral over [a, b] of t^k phi(t) dt, k = 0..3, from the antiderivatives
// Phi, -phi, Phi - t phi, -(t^2 + 2) phi (integration by parts of t^k phi, since phi' = -t phi).
struct PartialMoments {
  double j0, j1, j2, j3;
};
PartialMoments partial_moments(double a, double b) {
  const double pa = phi(a), pb = phi(b);
  const double j0 = big_phi(b) - big_phi(a);
  return {j0, pa - pb, j0 + a * pa - b * pb, (a * a + 2) * pa - (b * b + 2) * pb};
}

std::string str(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// ---- normal -------------------------------------------------------------------------------

double normal_lo(const NormalSizes& n) { return std::max(n.min.value_or(n.mean - 3 * n.sd), 0.0); }
double normal_hi(const NormalSizes& n) { return n.max.value_or(n.mean + 3 * n.sd); }

void validate_normal(const NormalSizes& n) {
  if (!(std::isfinite(n.mean) && n.mean > 0)) {
    throw std::invalid_argument("normal sizes: mean must be finite and > 0, got " + str(n.mean));
  }
  if (!(std::isfinite(n.sd) && n.sd >= 0)) {
    throw std::invalid_argument("normal sizes: sd must be finite and >= 0, got " + str(n.sd));
  }
  if (n.min && !(std::isfinite(*n.min) && *n.min >= 0)) {
    throw std::invalid_argument("normal sizes: min must be finite and >= 0, got " + str(*n.min));
  }
  if (n.max && !(std::isfinite(*n.max) && *n.max > 0)) {
    throw std::invalid_argument("normal sizes: max must be finite and > 0, got " + str(*n.max));
  }
  const double lo = normal_lo(n), hi = normal_hi(n);
  if (n.sd == 0) {
    if (!(lo <= n.mean && n.mean <= hi)) {
      throw std::invalid_argument("normal sizes: with sd = 0 the mean " + str(n.mean) +
                                  " must lie in [min, max] = [" + str(lo) + ", " + str(hi) + "]");
    }
    return;
  }
  if (!(lo < hi)) {
    throw std::invalid_argument("normal sizes: min " + str(lo) + " must be below max " + str(hi));
  }
  const double kept = partial_moments((lo - n.mean) / n.sd, (hi - n.mean) / n.sd).j0;
  if (!(kept >= 1e-3)) {
    throw std::invalid_argument("normal sizes: [" + str(lo) + ", " + str(hi) + "] keeps only " +
                                str(100 * kept) + " % of N(" + str(n.mean) + ", " + str(n.sd) +
                                "^2); at least 0.1 % is needed");
  }
}

double sample_normal(const NormalSizes& n, std::mt19937_64& rng) {
  if (n.sd == 0) return n.mean;
  const double lo = normal_lo(n), hi = normal_hi(n);
  for (;;) {
    const double d = n.mean + n.sd * standard_normal(rng);
    if (d >= lo && d <= hi && d > 0) return d;
  }
}

// E[d] and E[d^3] of the truncated normal, from E[(mu + s t)^k] over the kept t interval.
std::pair<double, double> normal_moments(const NormalSizes& n) {
  if (n.sd == 0) return {n.mean, n.mean * n.mean * n.mean};
  const double mu = n.mean, s = n.sd;
  const PartialMoments j = partial_moments((normal_lo(n) - mu) / s, (normal_hi(n) - mu) / s);
  const double m1 = mu + s * j.j1 / j.j0;
  const double m3 =
      (mu * mu * mu * j.j0 + 3 * mu * mu * s * j.j1 + 3 * mu * s * s * j.j2 + s * s * s * j.j3) /
      j.j0;
  return {m1, m3};
}

// ---- uniform ------------------------------------------------------------------------------

void validate_uniform(const UniformSizes& u) {
  if (!(std::isfinite(u.min) && u.min > 0)) {
    throw std::invalid_argument("uniform sizes: min must be finite and > 0, got " + str(u.min));
  }
  if (!(std::isfinite(u.max) && u.max >= u.min)) {
    throw std::invalid_argument("uniform sizes: max must be finite and >= min " + str(u.min) +
                                ", got " + str(u.max));
  }
}

// ---- tabulated ----------------------------------------------------------------------------

constexpr double kPercentTolerance = 1e-6;  // spreadsheet rounding of the 0 and 100 end points

using RowLabel = std::function<std::string(std::size_t)>;

void validate_table(const std::vector<double>& d, const std::vector<double>& p,
                    const RowLabel& label) {
  for (std::size_t k = 0; k < d.size(); ++k) {
    if (!(std::isfinite(d[k]) && d[k] > 0)) {
      throw std::invalid_argument(label(k) + ": diameter must be finite and > 0, got " + str(d[k]));
    }
    if (k > 0 && !(d[k] > d[k - 1])) {
      throw std::invalid_argument(label(k) + ": diameters must increase strictly, got " +
                                  str(d[k]) + " after " + str(d[k - 1]));
    }
    if (!(std::isfinite(p[k]) && p[k] >= -kPercentTolerance && p[k] <= 100 + kPercentTolerance)) {
      throw std::invalid_argument(label(k) + ": percent passing must lie in [0, 100], got " +
                                  str(p[k]));
    }
    if (k > 0 && p[k] < p[k - 1]) {
      throw std::invalid_argument(label(k) + ": percent passing must not decrease, got " +
                                  str(p[k]) + " after " + str(p[k - 1]));
    }
  }
  if (std::abs(p.front()) > kPercentTolerance) {
    throw std::invalid_argument(label(0) + ": the first percent passing must be 0, got " +
                                str(p.front()));
  }
  if (std::abs(p.back() - 100) > kPercentTolerance) {
    throw std::invalid_argument(label(p.size() - 1) +
                                ": the last percent passing must be 100, got " + str(p.back()));
  }
}

void validate_tabulated(const TabulatedSizes& t) {
  if (t.diameter.size() != t.percent_passing.size()) {
    throw std::invalid_argument("tabulated sizes: " + std::to_string(t.diameter.size()) +
                                " diameters but " + std::to_string(t.percent_passing.size()) +
                                " percent passing values");
  }
  if (t.diameter.size() < 2) {
    throw std::invalid_argument("tabulated sizes: need at least 2 rows, got " +
                                std::to_string(t.diameter.size()));
  }
  validate_table(t.diameter, t.percent_passing,
                 [](std::size_t k) { return "tabulated sizes: row " + std::to_string(k + 1); });
}

// Per interval k (between rows k and k+1): mass fraction w, number weight n (see header).
struct Interval {
  double a, b;  // [m] end diameters
  double w;     // mass fraction
  double n;     // number weight c (a^-3 - b^-3) / 3, c = w / ln(b / a)
  double c;
};
std::vector<Interval> intervals(const TabulatedSizes& t) {
  std::vector<Interval> out;
  const double total = t.percent_passing.back() - t.percent_passing.front();
  for (std::size_t k = 1; k < t.diameter.size(); ++k) {
    const double a = t.diameter[k - 1], b = t.diameter[k];
    const double w = (t.percent_passing[k] - t.percent_passing[k - 1]) / total;
    const double c = w / std::log(b / a);
    out.push_back({a, b, w, c * (std::pow(a, -3) - std::pow(b, -3)) / 3, c});
  }
  return out;
}

double sample_tabulated(const TabulatedSizes& t, std::mt19937_64& rng) {
  const std::vector<Interval> iv = intervals(t);
  double total = 0;
  for (const Interval& i : iv) total += i.n;
  const double x = uniform01(rng) * total;
  double cum = 0;
  std::size_t k = 0;
  for (; k + 1 < iv.size(); ++k) {  // first interval whose cumulative weight exceeds x
    cum += iv[k].n;
    if (cum > x) break;
  }
  while (iv[k].n == 0) --k;  // rounding ran past the end into massless intervals
  const double a3 = std::pow(iv[k].a, -3), b3 = std::pow(iv[k].b, -3);
  const double d = std::pow(a3 - uniform01(rng) * (a3 - b3), -1.0 / 3.0);
  return std::clamp(d, iv[k].a, iv[k].b);
}

std::pair<double, double> tabulated_moments(const TabulatedSizes& t) {
  double n = 0, m1 = 0, m3 = 0;
  for (const Interval& i : intervals(t)) {
    n += i.n;
    m1 += i.c * (1 / (i.a * i.a) - 1 / (i.b * i.b)) / 2;  // c * integral of d * d^-4 dd
    m3 += i.w;                                            // c * integral of d^3 * d^-4 dd
  }
  return {m1 / n, m3 / n};
}

std::pair<double, double> support(const TabulatedSizes& t) {
  double lo = t.diameter.back(), hi = t.diameter.front();
  for (const Interval& i : intervals(t)) {
    if (i.w > 0) {
      lo = std::min(lo, i.a);
      hi = std::max(hi, i.b);
    }
  }
  return {lo, hi};
}

// ---- visiting -----------------------------------------------------------------------------

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

std::pair<double, double> moments(const SizeDistribution::Kind& kind) {  // E[d], E[d^3]
  return std::visit(
      Overloaded{[](const NormalSizes& n) { return normal_moments(n); },
                 [](const UniformSizes& u) {
                   if (u.max == u.min) return std::pair{u.min, u.min * u.min * u.min};
                   const double a = u.min, b = u.max;
                   return std::pair{(a + b) / 2, (b * b * b * b - a * a * a * a) / (4 * (b - a))};
                 },
                 [](const TabulatedSizes& t) { return tabulated_moments(t); }},
      kind);
}

}  // namespace

void SizeDistribution::validate() const {
  std::visit(Overloaded{[](const NormalSizes& n) { validate_normal(n); },
                        [](const UniformSizes& u) { validate_uniform(u); },
                        [](const TabulatedSizes& t) { validate_tabulated(t); }},
             kind);
}

double SizeDistribution::sample(std::mt19937_64& rng) const {
  return std::visit(
      Overloaded{[&](const NormalSizes& n) { return sample_normal(n, rng); },
                 [&](const UniformSizes& u) { return u.min + (u.max - u.min) * uniform01(rng); },
                 [&](const TabulatedSizes& t) { return sample_tabulated(t, rng); }},
      kind);
}

double SizeDistribution::mean() const { return moments(kind).first; }

double SizeDistribution::mean_volume() const { return std::numbers::pi / 6 * moments(kind).second; }

double SizeDistribution::min_diameter() const {
  return std::visit(
      Overloaded{[](const NormalSizes& n) { return n.sd == 0 ? n.mean : normal_lo(n); },
                 [](const UniformSizes& u) { return u.min; },
                 [](const TabulatedSizes& t) { return support(t).first; }},
      kind);
}

double SizeDistribution::max_diameter() const {
  return std::visit(
      Overloaded{[](const NormalSizes& n) { return n.sd == 0 ? n.mean : normal_hi(n); },
                 [](const UniformSizes& u) { return u.max; },
                 [](const TabulatedSizes& t) { return support(t).second; }},
      kind);
}

SizeDistribution tabulated_sizes(std::vector<double> diameter,
                                 std::vector<double> percent_passing) {
  SizeDistribution s{TabulatedSizes{std::move(diameter), std::move(percent_passing)}};
  s.validate();
  return s;
}

SizeDistribution parse_psd_csv(std::string_view text) {
  auto trim = [](std::string_view s) {
    const auto first = s.find_first_not_of(" \t\r");
    if (first == std::string_view::npos) return std::string_view{};
    return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
  };
  auto at = [](std::size_t line) { return "line " + std::to_string(line) + ": "; };
  auto number = [&](std::string_view field, std::size_t line, const char* what) {
    double v = 0;
    const auto r = std::from_chars(field.data(), field.data() + field.size(), v);
    if (field.empty() || r.ec != std::errc() || r.ptr != field.data() + field.size() ||
        !std::isfinite(v)) {
      throw std::invalid_argument(at(line) + what + " '" + std::string(field) +
                                  "' is not a finite number");
    }
    return v;
  };

  std::vector<double> d, p;
  std::vector<std::size_t> line_of;  // text line of each table row
  bool header_seen = false;
  std::size_t line = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string_view raw = text.substr(pos, end - pos);
    pos = end + 1;
    ++line;
    const std::string_view s = trim(raw);
    if (s.empty()) continue;
    const std::size_t comma = s.find(',');
    if (comma == std::string_view::npos || s.find(',', comma + 1) != std::string_view::npos) {
      throw std::invalid_argument(at(line) + "expected two comma-separated columns, got '" +
                                  std::string(s) + "'");
    }
    const std::string_view left = trim(s.substr(0, comma)), right = trim(s.substr(comma + 1));
    if (!header_seen) {
      if (left != "diameter" || right != "percent_passing") {
        throw std::invalid_argument(at(line) +
                                    "expected the header 'diameter,percent_passing', got '" +
                                    std::string(s) + "'");
      }
      header_seen = true;
      continue;
    }
    d.push_back(number(left, line, "diameter"));
    p.push_back(number(right, line, "percent passing"));
    line_of.push_back(line);
  }
  if (!header_seen) {
    throw std::invalid_argument(at(line) + "no header 'diameter,percent_passing' in the text");
  }
  if (d.size() < 2) {
    throw std::invalid_argument(at(line) + "need at least 2 data rows, got " +
                                std::to_string(d.size()));
  }
  validate_table(d, p, [&](std::size_t k) { return "line " + std::to_string(line_of[k]); });
  return SizeDistribution{TabulatedSizes{std::move(d), std::move(p)}};
}

NormalParameters normal_sd_for_uniformity(double d50_by_mass, double cu) {
  if (!(std::isfinite(d50_by_mass) && d50_by_mass > 0)) {
    throw std::invalid_argument("normal_sd_for_uniformity: D50 must be finite and > 0, got " +
                                str(d50_by_mass));
  }
  if (!(std::isfinite(cu) && cu >= 1)) {
    throw std::invalid_argument("normal_sd_for_uniformity: Cu must be finite and >= 1, got " +
                                str(cu));
  }
  if (cu == 1) return {d50_by_mass, 0};

  // In t = (d - mu) / s with v = s / mu, d = mu (1 + v t) on [alpha, 3], alpha = max(-3, -1/v)
  // (the default truncation, never below d = 0). Mass below t:
  //   G(t) ∝ integral of (1 + v t')^3 phi(t') dt' = J0 + 3 v J1 + 3 v^2 J2 + v^3 J3 over [alpha,
  //   t].
  // D_p / mu = 1 + v t_p with G(t_p) = p G(3); everything depends on v only.
  auto mass_quantile = [](double v, double p) {  // D_p / mu
    const double alpha = std::max(-3.0, -1.0 / v);
    auto mass_below = [&](double t) {
      const PartialMoments j = partial_moments(alpha, t);
      return j.j0 + 3 * v * j.j1 + 3 * v * v * j.j2 + v * v * v * j.j3;
    };
    const double target = p * mass_below(3.0);
    double lo = alpha, hi = 3.0;
    for (int it = 0; it < 100; ++it) {
      const double mid = 0.5 * (lo + hi);
      (mass_below(mid) < target ? lo : hi) = mid;
    }
    return 1 + v * 0.5 * (lo + hi);
  };
  auto uniformity = [&](double v) { return mass_quantile(v, 0.60) / mass_quantile(v, 0.10); };

  constexpr double kMaxVariation = 1.0;  // s / mu; beyond it "narrow normal" has lost its meaning
  if (!(uniformity(kMaxVariation) >= cu)) {
    throw std::invalid_argument("normal_sd_for_uniformity: Cu " + str(cu) +
                                " exceeds what a normal distribution with sd <= mean reaches (" +
                                str(uniformity(kMaxVariation)) + ")");
  }
  double lo = 0, hi = kMaxVariation;  // Cu rises with v from 1 at v = 0
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    (uniformity(mid) < cu ? lo : hi) = mid;
  }
  const double v = 0.5 * (lo + hi);
  const double mu = d50_by_mass / mass_quantile(v, 0.50);
  return {mu, v * mu};
}

}  // namespace fragdem::genesis
