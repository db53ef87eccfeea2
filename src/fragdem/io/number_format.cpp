#include "fragdem/io/number_format.hpp"

#include <charconv>
#include <cmath>

namespace fragdem::io {

void append_number(std::string& out, double value) {
  char buf[64];
  // Below 1e15 every integer is exact and its fixed form has at most 16 digits, so the
  // fixed text is both exact and short; above, the shortest form may be much shorter.
  const bool integral =
      std::isfinite(value) && std::abs(value) < 1e15 && std::trunc(value) == value;
  const auto result = integral
                          ? std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed)
                          : std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, result.ptr);
}

}  // namespace fragdem::io
