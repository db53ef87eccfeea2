// A key of a laboratory test's [lab] table, declared once by the test (io/lab_tests/): its
// name, the field of the test's configuration it sets, its dimension and range, and its doc.
// The [lab] reader, the key table (docs/scenario-reference.md, `fragdem info --keys`) and the
// run.json echo are derived from these declarations (io/lab_catalogue.cpp).  Unlike a model
// Param (core/param_spec.hpp, numbers only), a test also takes material names, switches,
// counts and lists.
#pragma once
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "fragdem/core/interval.hpp"
#include "fragdem/core/units.hpp"

namespace fragdem::io {

class TableReader;
struct ReadContext;

template <class Test>
using LabField = std::variant<double Test::*, std::optional<double> Test::*, int Test::*,
                              bool Test::*, std::string Test::*, std::vector<double> Test::*>;

template <class Test>
struct LabKey {
  std::string_view key;  // within [lab]
  LabField<Test> field;
  std::string_view description;
  Dimension dimension = dimension::kDimensionless;  // quantities and lists of quantities
  Interval range = interval::kAny;                  // quantities and counts
  // The default as a user would write it, when it is not the field's value in Test{} (a
  // derived default such as "2 % of D").  Empty: Test{}'s value, or none if it has none.
  std::string_view default_text = {};
  bool required = false;
  bool names_material = false;                     // a string naming a [[material]]
  std::span<const std::string_view> choices = {};  // a string from this closed set
};

template <class Test>
using LabKeys = std::vector<LabKey<Test>>;

// Declaration helpers.  `Test` is given explicitly: a key may set a field of a base shared
// by several tests (lab_tests/platen_loading.hpp), whose member pointer converts to Test's.
template <class Test>
LabKey<Test> quantity_key(std::string_view key, double Test::*f, Dimension d, Interval r,
                          std::string_view description, std::string_view default_text = {}) {
  return {key, f, description, d, r, default_text};
}
template <class Test>
LabKey<Test> quantity_key(std::string_view key, std::optional<double> Test::*f, Dimension d,
                          Interval r, std::string_view description,
                          std::string_view default_text = {}) {
  return {key, f, description, d, r, default_text};
}
template <class Test>
LabKey<Test> required_quantity(std::string_view key, double Test::*f, Dimension d, Interval r,
                               std::string_view description) {
  return {key, f, description, d, r, {}, true};
}
template <class Test>
LabKey<Test> count_key(std::string_view key, int Test::*f, Interval r,
                       std::string_view description) {
  return {key, f, description, dimension::kDimensionless, r};
}
template <class Test>
LabKey<Test> switch_key(std::string_view key, bool Test::*f, std::string_view description) {
  return {key, f, description};
}
template <class Test>
LabKey<Test> material_key(std::string_view key, std::string Test::*f, std::string_view description,
                          std::string_view default_text) {
  return {key,          f,     description, dimension::kDimensionless, interval::kAny,
          default_text, false, true};
}
template <class Test>
LabKey<Test> text_key(std::string_view key, std::string Test::*f, std::string_view description,
                      bool required) {
  return {key, f, description, dimension::kDimensionless, interval::kAny, {}, required};
}
template <class Test>
LabKey<Test> choice_key(std::string_view key, std::string Test::*f,
                        std::span<const std::string_view> choices, std::string_view description) {
  return {key,   f,     description, dimension::kDimensionless, interval::kAny, {},
          false, false, choices};
}
template <class Test>
LabKey<Test> quantities_key(std::string_view key, std::vector<double> Test::*f, Dimension d,
                            std::string_view description) {
  return {key, f, description, d};
}

}  // namespace fragdem::io
