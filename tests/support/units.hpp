// Unit factors for test inputs written in convenient units.
#pragma once

namespace fragdem::test_support {

inline constexpr double kMm = 1e-3;  // [m]

}  // namespace fragdem::test_support
