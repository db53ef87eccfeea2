// Text form of doubles for CSV and VTK outputs: the shortest string that reads back as the
// identical double (std::to_chars round-trip guarantee), so outputs lose no precision and
// stay as short as possible.  Integral values below 1e15 are written in fixed notation
// ("1000000", not "1e+06"), so step, particle and contact counts read as plain integers.
#pragma once
#include <string>

namespace fragdem::io {

// Appends the text of `value` to `out`; NaN and infinities as "nan", "inf", "-inf".
void append_number(std::string& out, double value);

}  // namespace fragdem::io
