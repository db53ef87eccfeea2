// Physical quantities as scenario files write them: a number in SI, or a string
// "VALUE UNIT" ("1.36 mm", "2.2 GPa", "2180 kg/m^3", "0 0 -0.1 m/s").  Units are products of
// SI-prefixed base units with `*`, `/`, `^` and parentheses ("m/(s N)").  Pure functions that
// return a value or a message: parsing happens once, before the run, so no exceptions needed.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "fragdem/core/vec3.hpp"

namespace fragdem {

// Integer exponents of length, mass, time and plane angle.  SI counts the radian as 1; we keep
// it apart so that "30 deg" is refused where a friction coefficient is expected, while a
// plain 1/s is still accepted where rad/s is (see is_compatible).
struct Dimension {
  int length = 0;
  int mass = 0;
  int time = 0;
  int angle = 0;

  friend constexpr bool operator==(const Dimension&, const Dimension&) = default;
  [[nodiscard]] constexpr Dimension times(const Dimension& o) const {
    return {length + o.length, mass + o.mass, time + o.time, angle + o.angle};
  }
  [[nodiscard]] constexpr Dimension power(int n) const {
    return {length * n, mass * n, time * n, angle * n};
  }
};

namespace dimension {
inline constexpr Dimension kDimensionless{};
inline constexpr Dimension kAngle{0, 0, 0, 1};
inline constexpr Dimension kLength{1, 0, 0, 0};
inline constexpr Dimension kArea{2, 0, 0, 0};
inline constexpr Dimension kMass{0, 1, 0, 0};
inline constexpr Dimension kTime{0, 0, 1, 0};
inline constexpr Dimension kFrequency{0, 0, -1, 0};
inline constexpr Dimension kVelocity{1, 0, -1, 0};
inline constexpr Dimension kAcceleration{1, 0, -2, 0};
inline constexpr Dimension kAngularVelocity{0, 0, -1, 1};
inline constexpr Dimension kForce{1, 1, -2, 0};
inline constexpr Dimension kPressure{-1, 1, -2, 0};
inline constexpr Dimension kDensity{-3, 1, 0, 0};
inline constexpr Dimension kStiffness{0, 1, -2, 0};  // N/m
inline constexpr Dimension kEnergy{2, 1, -2, 0};     // also torque, N*m
inline constexpr Dimension kPower{2, 1, -3, 0};
inline constexpr Dimension kServoGain{0, -1, 1, 0};  // m/(s N): wall velocity per force error
}  // namespace dimension

// A value, or the message that says why there is none.
template <class T>
class Parsed {
 public:
  static Parsed success(T value) {
    Parsed p;
    p.value_ = std::move(value);
    return p;
  }
  static Parsed failure(std::string message) {
    Parsed p;
    p.error_ = std::move(message);
    return p;
  }
  [[nodiscard]] bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }
  [[nodiscard]] const T& value() const { return *value_; }
  [[nodiscard]] const std::string& error() const { return error_; }

 private:
  std::optional<T> value_;
  std::string error_;
};

// An SI value with its dimension.  For a unit alone, value is the factor to SI.
struct Quantity {
  double value = 0;
  Dimension dimension;
};

// "mm" -> {1e-3, length}; "kg/m^3" -> {1, density}; "" -> {1, dimensionless}.
Parsed<Quantity> parse_unit(std::string_view unit);

// "1.36 mm" -> {1.36e-3, length}.  A bare "0.3" is dimensionless.
Parsed<Quantity> parse_quantity(std::string_view text);

// Parses `text` and checks it has dimension `expected`; returns the SI value.  The message on
// failure names what was expected: `expected a length (e.g. "1.36 mm"), got a pressure "3 MPa"`.
Parsed<double> parse_scalar(std::string_view text, Dimension expected);

// "0 0 -0.1 m/s": three numbers and one unit, checked against `expected`.
Parsed<Vec3> parse_vector(std::string_view text, Dimension expected);

// True when a value of dimension `got` may stand where `expected` is asked for.  Exact match,
// except that a missing angle is accepted where an angle is expected (1/s for rad/s).
[[nodiscard]] bool is_compatible(Dimension expected, Dimension got);

// "a length", "a pressure", or "a quantity in kg m^-1 s^-3" for unnamed dimensions.
[[nodiscard]] std::string describe(Dimension d);
// The SI unit in which a bare number is read: "m", "Pa", "kg/m^3".
[[nodiscard]] std::string si_unit(Dimension d);
// A string a user could write: "1.36 mm".
[[nodiscard]] std::string example(Dimension d);
// `a length (e.g. "1.36 mm")`: the expectation part of messages.
[[nodiscard]] std::string expectation(Dimension d);

}  // namespace fragdem
