#include "fragdem/core/interval.hpp"

#include <fmt/format.h>

#include <cmath>

namespace fragdem {

static std::string format_bound(double x) {
  return std::isinf(x) ? (x > 0 ? "inf" : "-inf") : fmt::format("{}", x);
}

bool Interval::contains(double x) const {
  if (std::isnan(x)) return false;
  const bool above = lo_open ? x > lo : x >= lo;
  const bool below = hi_open ? x < hi : x <= hi;
  return above && below;
}

bool Interval::is_unbounded() const { return std::isinf(lo) && std::isinf(hi); }

std::string Interval::describe() const {
  if (is_unbounded()) return "";
  if (std::isinf(hi)) return fmt::format("{} {}", lo_open ? ">" : ">=", format_bound(lo));
  if (std::isinf(lo)) return fmt::format("{} {}", hi_open ? "<" : "<=", format_bound(hi));
  return fmt::format("in {}{}, {}{}", lo_open ? "(" : "[", format_bound(lo), format_bound(hi),
                     hi_open ? ")" : "]");
}

}  // namespace fragdem
