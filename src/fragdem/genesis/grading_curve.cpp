#include "fragdem/genesis/grading_curve.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace fragdem::genesis {

void validate_grading(const GradingCurve& g) {
  const auto bad = [](std::size_t row, const std::string& what) {
    throw std::invalid_argument("grading row " + std::to_string(row + 1) + ": " + what);
  };
  if (g.sieve.size() != g.percent_passing.size())
    throw std::invalid_argument("grading: sieve and percent_passing differ in length");
  if (g.sieve.size() < 2)
    throw std::invalid_argument("grading: at least 2 rows (one size fraction)");
  for (std::size_t k = 0; k < g.sieve.size(); ++k) {
    if (!std::isfinite(g.sieve[k]) || !(g.sieve[k] > 0))
      bad(k, "sieve size must be finite and > 0");
    if (k > 0 && !(g.sieve[k] > g.sieve[k - 1])) bad(k, "sieve sizes must increase strictly");
    if (!std::isfinite(g.percent_passing[k])) bad(k, "percent passing must be finite");
    if (k > 0 && g.percent_passing[k] < g.percent_passing[k - 1])
      bad(k, "percent passing must not decrease");
  }
  if (g.percent_passing.front() != 0)
    bad(0, "percent passing must be 0 at the smallest coarse size");
  if (g.percent_passing.back() != 100)
    bad(g.sieve.size() - 1, "percent passing must be 100 at the largest size");
}

}  // namespace fragdem::genesis
