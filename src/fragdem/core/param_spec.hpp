// A model parameter declared once: its scenario key, the field it sets, its dimension, its
// allowed range, its default and a one-line description.  The scenario reader, the generated
// key reference (docs/scenario-reference.md), the run.json echo, a stage's `set`,
// `resume --set`, `fragdem info` and the checkpoint all derive from these declarations, so
// that a model's parameters are written down in one place: the model's own header.
#pragma once
#include <fmt/format.h>

#include <cmath>
#include <span>
#include <string>
#include <string_view>

#include "fragdem/core/interval.hpp"
#include "fragdem/core/units.hpp"

namespace fragdem {

template <class Owner>
struct Param {
  std::string_view key;  // as in the scenario file, within the owner's table
  double Owner::*field;  // where the value goes (SI)
  Dimension dimension;
  Interval range;
  std::string_view description;
  // The default when it is not the field's initial value in Owner{} (a derived default, such as
  // "young / (2 (1 + poisson))").  Empty: Owner{}'s value, or none when that is NaN.
  std::string_view derived_default = {};
  bool required = false;
  bool settable = false;  // a stage's `set` and `resume --set` may change it during a run
};

template <class Owner>
using ParamList = std::span<const Param<Owner>>;

// The default as a user would write it; empty when there is none.
template <class Owner>
std::string default_text(const Param<Owner>& p) {
  if (!p.derived_default.empty()) return std::string(p.derived_default);
  const double v = Owner{}.*p.field;
  return std::isnan(v) ? std::string() : fmt::format("{}", v);
}

// True when `v` is the "not given" value of a parameter without a default.
inline bool not_given(double v) { return std::isnan(v); }
inline constexpr double kNotGiven = std::numeric_limits<double>::quiet_NaN();

template <class Owner>
const Param<Owner>* find_param(ParamList<Owner> list, std::string_view key) {
  for (const auto& p : list)
    if (p.key == key) return &p;
  return nullptr;
}

}  // namespace fragdem
