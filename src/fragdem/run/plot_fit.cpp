#include "fragdem/run/plot_fit.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace fragdem::run {
namespace {

double mean(std::span<const double> v) {
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

std::size_t distinct(std::span<const double> v) {
  std::vector<double> s(v.begin(), v.end());
  std::sort(s.begin(), s.end());
  return static_cast<std::size_t>(std::unique(s.begin(), s.end()) - s.begin());
}

// 1 - SS_res / SS_tot of predictions `f` against `y`.
double r_squared(std::span<const double> y, const std::vector<double>& f) {
  const double m = mean(y);
  double res = 0, tot = 0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    res += (y[i] - f[i]) * (y[i] - f[i]);
    tot += (y[i] - m) * (y[i] - m);
  }
  if (tot == 0) return res == 0 ? 1.0 : 0.0;
  return 1.0 - res / tot;
}

// Straight line through (x, y): {a, b} of y = a + b x, from centred sums.
std::array<double, 2> line(std::span<const double> x, std::span<const double> y) {
  const double mx = mean(x), my = mean(y);
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  const double b = sxy / sxx;
  return {my - b * mx, b};
}

// Solves the 3x3 system m z = r by Gaussian elimination with partial pivoting.
std::optional<std::array<double, 3>> solve3(std::array<std::array<double, 3>, 3> m,
                                            std::array<double, 3> r) {
  for (int c = 0; c < 3; ++c) {
    int p = c;
    for (int i = c + 1; i < 3; ++i)
      if (std::abs(m[i][c]) > std::abs(m[p][c])) p = i;
    if (m[p][c] == 0) return std::nullopt;
    std::swap(m[p], m[c]);
    std::swap(r[p], r[c]);
    for (int i = c + 1; i < 3; ++i) {
      const double f = m[i][c] / m[c][c];
      for (int j = c; j < 3; ++j) m[i][j] -= f * m[c][j];
      r[i] -= f * r[c];
    }
  }
  std::array<double, 3> z{};
  for (int i = 2; i >= 0; --i) {
    double s = r[i];
    for (int j = i + 1; j < 3; ++j) s -= m[i][j] * z[j];
    z[i] = s / m[i][i];
  }
  return z;
}

std::string number(double v) { return fmt::format("{:.6g}", v); }
std::string exact(double v) { return fmt::format("({:.17g})", v); }

}  // namespace

std::optional<FitModel> parse_fit_model(std::string_view name) {
  if (name == "none") return FitModel::kNone;
  if (name == "linear") return FitModel::kLinear;
  if (name == "power") return FitModel::kPower;
  if (name == "quadratic") return FitModel::kQuadratic;
  return std::nullopt;
}

std::string fit_model_name(FitModel model) {
  switch (model) {
    case FitModel::kNone:
      return "none";
    case FitModel::kLinear:
      return "linear";
    case FitModel::kPower:
      return "power";
    case FitModel::kQuadratic:
      return "quadratic";
  }
  return "none";
}

double FitResult::operator()(double x) const {
  const auto& c = coefficients;
  switch (model) {
    case FitModel::kLinear:
      return c[0] + c[1] * x;
    case FitModel::kPower:
      return c[0] * std::pow(x, c[1]);
    case FitModel::kQuadratic:
      return c[0] + c[1] * x + c[2] * x * x;
    case FitModel::kNone:
      break;
  }
  return std::nan("");
}

std::string FitResult::equation() const {
  const auto& c = coefficients;
  const auto term = [](double v, const char* suffix) {
    return fmt::format(" {} {}{}", v < 0 ? "-" : "+", number(std::abs(v)), suffix);
  };
  switch (model) {
    case FitModel::kLinear:
      return "y = " + number(c[0]) + term(c[1], " x");
    case FitModel::kPower:
      return "y = " + number(c[0]) + " x^" + number(c[1]);
    case FitModel::kQuadratic:
      return "y = " + number(c[0]) + term(c[1], " x") + term(c[2], " x^2");
    case FitModel::kNone:
      break;
  }
  return "";
}

std::string FitResult::gnuplot_expression() const {
  const auto& c = coefficients;
  switch (model) {
    case FitModel::kLinear:
      return exact(c[0]) + " + " + exact(c[1]) + "*x";
    case FitModel::kPower:
      return exact(c[0]) + " * x**" + exact(c[1]);
    case FitModel::kQuadratic:
      return exact(c[0]) + " + " + exact(c[1]) + "*x + " + exact(c[2]) + "*x**2";
    case FitModel::kNone:
      break;
  }
  return "NaN";
}

std::vector<std::string> FitResult::coefficient_names() const {
  if (model == FitModel::kQuadratic) return {"a", "b", "c"};
  if (model == FitModel::kNone) return {};
  return {"a", "b"};
}

Parsed<FitResult> fit_curve(FitModel model, std::span<const double> x, std::span<const double> y) {
  using P = Parsed<FitResult>;
  if (x.size() != y.size()) return P::failure("x and y differ in length");
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
      return P::failure(fmt::format("point {} is not finite", i));
  FitResult f;
  f.model = model;
  f.points = x.size();
  switch (model) {
    case FitModel::kNone:
      return P::failure("no fit requested");
    case FitModel::kLinear: {
      if (distinct(x) < 2) return P::failure("a linear fit needs at least 2 distinct x values");
      const auto [a, b] = line(x, y);
      f.coefficients = {a, b};
      break;
    }
    case FitModel::kPower: {
      std::vector<double> lx, ly;
      for (std::size_t i = 0; i < x.size(); ++i) {
        if (x[i] <= 0 || y[i] <= 0) return P::failure("a power fit needs x > 0 and y > 0");
        lx.push_back(std::log(x[i]));
        ly.push_back(std::log(y[i]));
      }
      if (distinct(lx) < 2) return P::failure("a power fit needs at least 2 distinct x values");
      const auto [la, b] = line(lx, ly);
      f.coefficients = {std::exp(la), b};
      std::vector<double> pred;
      for (double v : lx) pred.push_back(la + b * v);
      f.r_squared = r_squared(ly, pred);
      return P::success(f);
    }
    case FitModel::kQuadratic: {
      if (distinct(x) < 3) return P::failure("a quadratic fit needs at least 3 distinct x values");
      // Centre and scale: u = (x - m) / s, fit y = p + q u + r u^2, map back.
      const double m = mean(x);
      double s = 0;
      for (double v : x) s = std::max(s, std::abs(v - m));
      std::array<double, 5> su{};  // sums of u^0 .. u^4
      std::array<double, 3> sy{};  // sums of y u^0 .. y u^2
      for (std::size_t i = 0; i < x.size(); ++i) {
        const double u = (x[i] - m) / s;
        double p = 1;
        for (int k = 0; k < 5; ++k) {
          su[k] += p;
          if (k < 3) sy[k] += y[i] * p;
          p *= u;
        }
      }
      const auto z =
          solve3({{{su[0], su[1], su[2]}, {su[1], su[2], su[3]}, {su[2], su[3], su[4]}}}, sy);
      if (!z) return P::failure("the normal equations are singular");
      const auto [p, q, r] = *z;
      // y = p + q (x - m)/s + r (x - m)^2/s^2
      const double c = r / (s * s);
      const double b = q / s - 2 * r * m / (s * s);
      const double a = p - q * m / s + r * m * m / (s * s);
      f.coefficients = {a, b, c};
      // R^2 from the centred form (the better-conditioned one).
      std::vector<double> pred;
      for (double v : x) {
        const double u = (v - m) / s;
        pred.push_back(p + q * u + r * u * u);
      }
      f.r_squared = r_squared(y, pred);
      return P::success(f);
    }
  }
  std::vector<double> pred;
  for (double v : x) pred.push_back(f(v));
  f.r_squared = r_squared(y, pred);
  return P::success(f);
}

}  // namespace fragdem::run
