// A grading curve of coarse aggregates, by mass (aggregate_grading.hpp has the rules and their
// use, seed eq. 6.11), and its validation: apart from the rest of the aggregate genesis so that
// the scenario reader (and its fuzzer) can check a curve without the hull code.
#pragma once
#include <vector>

namespace fragdem::genesis {

struct GradingCurve {
  std::vector<double> sieve;            // d_k [m], > 0, strictly increasing, at least 2
  std::vector<double> percent_passing;  // P_k [%], nondecreasing, first 0, last 100
};

// Throws std::invalid_argument naming the row (1-based) that breaks a rule above.
void validate_grading(const GradingCurve& g);

}  // namespace fragdem::genesis
