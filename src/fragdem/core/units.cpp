#include "fragdem/core/units.hpp"

#include <fmt/format.h>

#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <numbers>

namespace fragdem {
namespace {

using namespace dimension;

struct BaseUnit {
  std::string_view symbol;
  double factor;  // to SI
  Dimension dimension;
  bool takes_prefix;
};

// Grams, not kilograms, are the base so that "kg", "mg" follow the prefix rule.
constexpr std::array kBaseUnits{
    BaseUnit{"m", 1.0, kLength, true},
    BaseUnit{"g", 1e-3, kMass, true},
    BaseUnit{"s", 1.0, kTime, true},
    BaseUnit{"N", 1.0, kForce, true},
    BaseUnit{"Pa", 1.0, kPressure, true},
    BaseUnit{"J", 1.0, kEnergy, true},
    BaseUnit{"W", 1.0, kPower, true},
    BaseUnit{"Hz", 1.0, kFrequency, true},
    BaseUnit{"rad", 1.0, kAngle, true},
    BaseUnit{"deg", std::numbers::pi / 180.0, kAngle, false},
    // Laboratory units: loading rates in mm/min, test durations in min and h, stresses in psi
    // (pound-force per square inch, 6894.757293168 Pa by the international pound and inch).
    BaseUnit{"min", 60.0, kTime, false},
    BaseUnit{"h", 3600.0, kTime, false},
    BaseUnit{"psi", 6894.757293168361, kPressure, false},
    BaseUnit{"%", 0.01, kDimensionless, false},
};

struct Prefix {
  std::string_view symbol;
  double factor;
};
constexpr std::array kPrefixes{
    Prefix{"n", 1e-9},
    Prefix{"u", 1e-6},
    Prefix{"\xC2\xB5", 1e-6} /* U+00B5 micro sign */,
    Prefix{"\xCE\xBC", 1e-6} /* U+03BC Greek mu */,
    Prefix{"m", 1e-3},
    Prefix{"c", 1e-2},
    Prefix{"k", 1e3},
    Prefix{"M", 1e6},
    Prefix{"G", 1e9},
};

// Exponents beyond this are typos or fuzz, and would overflow the factor.
constexpr int kMaxExponent = 12;
constexpr int kMaxParenDepth = 8;

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::optional<Quantity> lookup_atom(std::string_view atom) {
  for (const auto& b : kBaseUnits)
    if (atom == b.symbol) return Quantity{b.factor, b.dimension};
  for (const auto& p : kPrefixes) {
    if (!atom.starts_with(p.symbol)) continue;
    const auto rest = atom.substr(p.symbol.size());
    for (const auto& b : kBaseUnits)
      if (b.takes_prefix && rest == b.symbol) return Quantity{p.factor * b.factor, b.dimension};
  }
  return std::nullopt;
}

// Recursive descent over: expr := term ((`*` | `/` | `·` | space) term)*;
// term := factor (`^` int)?; factor := `(` expr `)` | `1` | atom.
class UnitParser {
 public:
  explicit UnitParser(std::string_view text) : text_(text) {}

  Parsed<Quantity> parse() {
    skip_spaces();
    if (at_end()) return Parsed<Quantity>::success({1.0, kDimensionless});
    auto q = expression(0);
    if (!q) return Parsed<Quantity>::failure(error_);
    if (!at_end()) {
      const bool digit = std::isdigit(static_cast<unsigned char>(peek()));
      return fail(fmt::format("unexpected `{}`{}", text_.substr(pos_),
                              digit ? "; write powers with `^`, e.g. m^3" : ""));
    }
    if (!std::isfinite(q->value) || q->value == 0) return fail("the unit factor overflows");
    return Parsed<Quantity>::success(*q);
  }

 private:
  Parsed<Quantity> fail(std::string why) {
    return Parsed<Quantity>::failure(fmt::format("bad unit \"{}\": {}", text_, why));
  }
  std::optional<Quantity> error(std::string why) {
    error_ = fmt::format("bad unit \"{}\": {}", text_, why);
    return std::nullopt;
  }
  bool at_end() const { return pos_ >= text_.size(); }
  char peek() const { return at_end() ? '\0' : text_[pos_]; }
  void skip_spaces() {
    while (!at_end() && std::isspace(static_cast<unsigned char>(peek()))) ++pos_;
  }
  bool starts_factor() const {
    const unsigned char c = static_cast<unsigned char>(peek());
    return std::isalpha(c) || c == '(' || c == '%' || c == '1' || c >= 0x80;
  }
  // The middle dot U+00B7 is written by some users for multiplication.
  bool eat_middle_dot() {
    if (text_.substr(pos_).starts_with("\xC2\xB7")) {
      pos_ += 2;
      return true;
    }
    return false;
  }

  std::optional<Quantity> expression(int depth) {
    auto lhs = term(depth);
    if (!lhs) return std::nullopt;
    for (;;) {
      const std::size_t before = pos_;
      skip_spaces();
      bool divide = false;
      if (peek() == '*') {
        ++pos_;
      } else if (peek() == '/') {
        divide = true;
        ++pos_;
      } else if (eat_middle_dot()) {
      } else if (pos_ > before && starts_factor()) {
        // "N m": juxtaposition after a space multiplies.
      } else {
        pos_ = before;
        return lhs;
      }
      skip_spaces();
      auto rhs = term(depth);
      if (!rhs) return std::nullopt;
      if (divide) {
        lhs->value /= rhs->value;
        lhs->dimension = lhs->dimension.times(rhs->dimension.power(-1));
      } else {
        lhs->value *= rhs->value;
        lhs->dimension = lhs->dimension.times(rhs->dimension);
      }
      if (!within_limits(lhs->dimension)) return error("exponent too large");
    }
  }

  std::optional<Quantity> term(int depth) {
    auto base = factor(depth);
    if (!base) return std::nullopt;
    if (peek() != '^') return base;
    ++pos_;
    const char* first = text_.data() + pos_;
    const char* last = text_.data() + text_.size();
    if (first != last && *first == '+') ++first;
    int n = 0;
    const auto [end, ec] = std::from_chars(first, last, n);
    if (ec != std::errc() || std::abs(n) > kMaxExponent)
      return error(
          fmt::format("expected an integer exponent (at most {}) after `^`", kMaxExponent));
    pos_ = static_cast<std::size_t>(end - text_.data());
    base->value = std::pow(base->value, n);
    base->dimension = base->dimension.power(n);
    if (!within_limits(base->dimension)) return error("exponent too large");
    return base;
  }

  std::optional<Quantity> factor(int depth) {
    if (peek() == '(') {
      if (depth >= kMaxParenDepth) return error("parentheses nested too deeply");
      ++pos_;
      skip_spaces();
      auto inner = expression(depth + 1);
      if (!inner) return std::nullopt;
      skip_spaces();
      if (peek() != ')') return error("missing `)`");
      ++pos_;
      return inner;
    }
    if (peek() == '1') {  // "1/s"
      ++pos_;
      return Quantity{1.0, kDimensionless};
    }
    const std::size_t start = pos_;
    while (!at_end()) {
      const unsigned char c = static_cast<unsigned char>(peek());
      if (!(std::isalpha(c) || c == '%' || c >= 0x80)) break;
      ++pos_;
    }
    const auto atom = text_.substr(start, pos_ - start);
    if (atom.empty()) {
      if (at_end()) return error("a unit is missing at the end");
      return error(fmt::format("unexpected `{}`", text_.substr(pos_, 1)));
    }
    auto q = lookup_atom(atom);
    if (!q)
      return error(fmt::format(
          "unknown unit `{}` (known: m, g, s, N, Pa, J, W, Hz, rad, deg, % with prefixes "
          "n, u, µ, m, c, k, M, G)",
          atom));
    return q;
  }

  static bool within_limits(const Dimension& d) {
    const int limit = 4 * kMaxExponent;
    return std::abs(d.length) <= limit && std::abs(d.mass) <= limit && std::abs(d.time) <= limit &&
           std::abs(d.angle) <= limit;
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  std::string error_;
};

// Reads one number at the front of `s` (leading `+` allowed) and advances past it.
std::optional<double> take_number(std::string_view& s) {
  s = trim(s);
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (first != last && *first == '+') ++first;
  double v = 0;
  const auto [end, ec] = std::from_chars(first, last, v, std::chars_format::general);
  if (ec != std::errc() || !std::isfinite(v)) return std::nullopt;
  s.remove_prefix(static_cast<std::size_t>(end - s.data()));
  return v;
}

std::string exponent_text(std::string_view symbol, int n) {
  if (n == 0) return {};
  if (n == 1) return std::string(symbol);
  return fmt::format("{}^{}", symbol, n);
}

struct NamedDimension {
  Dimension dimension;
  std::string_view noun;  // with article
  std::string_view si;
  std::string_view example;
};
constexpr std::array kNamed{
    NamedDimension{kDimensionless, "a dimensionless number", "1", "0.35"},
    NamedDimension{kAngle, "an angle", "rad", "30 deg"},
    NamedDimension{kLength, "a length", "m", "1.36 mm"},
    NamedDimension{kArea, "an area", "m^2", "1 mm^2"},
    NamedDimension{kMass, "a mass", "kg", "1 g"},
    NamedDimension{kTime, "a time", "s", "1e-8 s"},
    NamedDimension{kFrequency, "a rate", "1/s", "100 Hz"},
    NamedDimension{kVelocity, "a velocity", "m/s", "0.1 m/s"},
    NamedDimension{kAcceleration, "an acceleration", "m/s^2", "9.81 m/s^2"},
    NamedDimension{kAngularVelocity, "an angular velocity", "rad/s", "10 rad/s"},
    NamedDimension{kForce, "a force", "N", "10 N"},
    NamedDimension{kPressure, "a pressure", "Pa", "12 MPa"},
    NamedDimension{kDensity, "a density", "kg/m^3", "2180 kg/m^3"},
    NamedDimension{kStiffness, "a stiffness", "N/m", "1e5 N/m"},
    NamedDimension{kEnergy, "an energy or torque", "J", "0.5 N*m"},
    NamedDimension{kPower, "a power", "W", "1 W"},
    NamedDimension{kServoGain, "a servo gain", "m/(s N)", "1e-3 m/(s*N)"},
};

const NamedDimension* find_named(Dimension d) {
  for (const auto& n : kNamed)
    if (n.dimension == d) return &n;
  return nullptr;
}

std::string generic_si(Dimension d) {
  std::string s;
  for (const auto& part : {exponent_text("kg", d.mass), exponent_text("m", d.length),
                           exponent_text("s", d.time), exponent_text("rad", d.angle)}) {
    if (part.empty()) continue;
    if (!s.empty()) s += ' ';
    s += part;
  }
  return s.empty() ? "1" : s;
}

}  // namespace

Parsed<Quantity> parse_unit(std::string_view unit) { return UnitParser(trim(unit)).parse(); }

Parsed<Quantity> parse_quantity(std::string_view text) {
  std::string_view rest = text;
  const auto number = take_number(rest);
  if (!number)
    return Parsed<Quantity>::failure(fmt::format(
        "expected a finite number followed by a unit, like \"1.36 mm\", got \"{}\"", text));
  const auto unit = parse_unit(rest);
  if (!unit) return Parsed<Quantity>::failure(unit.error());
  const double si = *number * unit.value().value;
  if (!std::isfinite(si))
    return Parsed<Quantity>::failure(fmt::format("\"{}\" overflows in SI units", text));
  return Parsed<Quantity>::success({si, unit.value().dimension});
}

bool is_compatible(Dimension expected, Dimension got) {
  if (expected == got) return true;
  return expected.angle != 0 && got.angle == 0 &&
         Dimension{expected.length, expected.mass, expected.time, 0} == got;
}

std::string describe(Dimension d) {
  if (const auto* n = find_named(d)) return std::string(n->noun);
  return "a quantity in " + generic_si(d);
}

std::string si_unit(Dimension d) {
  if (const auto* n = find_named(d)) return std::string(n->si);
  return generic_si(d);
}

std::string example(Dimension d) {
  if (const auto* n = find_named(d)) return std::string(n->example);
  return "1 " + generic_si(d);
}

std::string expectation(Dimension d) {
  return fmt::format("{} (e.g. \"{}\")", describe(d), example(d));
}

Parsed<double> parse_scalar(std::string_view text, Dimension expected) {
  const auto q = parse_quantity(text);
  if (!q)
    return Parsed<double>::failure(
        fmt::format("{}; expected {}", q.error(), expectation(expected)));
  if (!is_compatible(expected, q.value().dimension)) {
    std::string msg = fmt::format("expected {}, got {} \"{}\"", expectation(expected),
                                  describe(q.value().dimension), trim(text));
    if (q.value().dimension == kDimensionless && expected != kAngle)
      msg += fmt::format(" (a bare number is read in SI, {}: write it without quotes)",
                         si_unit(expected));
    return Parsed<double>::failure(msg);
  }
  return Parsed<double>::success(q.value().value);
}

Parsed<Vec3> parse_vector(std::string_view text, Dimension expected) {
  const std::string wanted =
      fmt::format("expected a vector of {}: three numbers and one unit, like \"0 0 {}\"",
                  describe(expected).substr(describe(expected).find(' ') + 1), example(expected));
  std::string_view rest = text;
  Vec3 v;
  for (int i = 0; i < 3; ++i) {
    rest = trim(rest);
    if (i > 0 && !rest.empty() && rest.front() == ',') rest.remove_prefix(1);
    const auto x = take_number(rest);
    if (!x) return Parsed<Vec3>::failure(fmt::format("{}, got \"{}\"", wanted, trim(text)));
    v[i] = *x;
  }
  const auto unit = parse_unit(rest);
  if (!unit) return Parsed<Vec3>::failure(fmt::format("{}; {}", unit.error(), wanted));
  if (!is_compatible(expected, unit.value().dimension))
    return Parsed<Vec3>::failure(
        fmt::format("{}, got {} \"{}\"", wanted, describe(unit.value().dimension), trim(text)));
  v *= unit.value().value;
  if (!v.allFinite())
    return Parsed<Vec3>::failure(fmt::format("\"{}\" overflows in SI units", text));
  return Parsed<Vec3>::success(v);
}

}  // namespace fragdem
