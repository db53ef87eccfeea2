// The allowed values of a number: lo < x < hi, each bound open or closed.
#pragma once
#include <limits>
#include <string>

namespace fragdem {

struct Interval {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = true;
  bool hi_open = true;

  [[nodiscard]] bool contains(double x) const;
  [[nodiscard]] bool is_unbounded() const;
  // "> 0", ">= 0", "in (0, 1]"; empty when unbounded.
  [[nodiscard]] std::string describe() const;
};

namespace interval {
inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr Interval kAny{};
inline constexpr Interval kPositive{0, kInf, true, true};
inline constexpr Interval kNonNegative{0, kInf, false, true};
inline constexpr Interval kAtLeastOne{1, kInf, false, true};
inline constexpr Interval kUnitOpenClosed{0, 1, true, false};  // (0, 1]
inline constexpr Interval kUnitClosedOpen{0, 1, false, true};  // [0, 1)
inline constexpr Interval kUnitOpen{0, 1, true, true};         // (0, 1)
inline constexpr Interval kPoisson{-1, 0.5, true, true};       // (-1, 0.5)
}  // namespace interval

}  // namespace fragdem
