// Constants used by several translation units: one definition, so that a unity build (which
// compiles several .cpp files as one) does not see it twice.
#pragma once
#include <limits>

namespace fragdem {

// "No value": unmeasured results and unreadable CSV cells (printed as NaN, or null in JSON).
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace fragdem
