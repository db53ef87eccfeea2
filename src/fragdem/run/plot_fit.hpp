// Least-squares curve fits for `fragdem plot` on sweep summaries.
//   linear     y = a + b x                 ordinary least squares
//   power      y = a x^b                   linear least squares of ln y = ln a + b ln x
//                                          (x > 0 and y > 0); R^2 is that of the log-log fit
//   quadratic  y = a + b x + c x^2         the 3x3 normal equations, solved with x centred
//                                          and scaled (conditioning), then mapped back
// R^2 = 1 - SS_res / SS_tot (1 when every y is equal and fitted exactly).
// Pure functions: a fit that cannot be made (too few points, one distinct x, non-positive
// data for power) returns the reason instead of a value.
#pragma once
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fragdem/core/units.hpp"

namespace fragdem::run {

enum class FitModel { kNone, kLinear, kPower, kQuadratic };

// "none" | "linear" | "power" | "quadratic"
std::optional<FitModel> parse_fit_model(std::string_view name);
std::string fit_model_name(FitModel model);

struct FitResult {
  FitModel model = FitModel::kNone;
  std::vector<double> coefficients;  // linear {a, b}; power {a, b}; quadratic {a, b, c}
  double r_squared = 0;
  std::size_t points = 0;

  // The value of the fitted curve at x.
  [[nodiscard]] double operator()(double x) const;
  // "y = 1.5 + 2 x", "y = 3 x^0.5", "y = 1 + 2 x + 3 x^2" (6 significant digits).
  [[nodiscard]] std::string equation() const;
  // The same curve as a gnuplot expression in `x`, full precision.
  [[nodiscard]] std::string gnuplot_expression() const;
  // Coefficient names in order: {"a", "b"} or {"a", "b", "c"}.
  [[nodiscard]] std::vector<std::string> coefficient_names() const;
};

// x and y of equal length; model other than kNone.
Parsed<FitResult> fit_curve(FitModel model, std::span<const double> x, std::span<const double> y);

}  // namespace fragdem::run
