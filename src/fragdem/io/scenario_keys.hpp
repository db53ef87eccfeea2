// Every key a scenario file may contain, in one table.  The reader takes dimensions, allowed
// ranges and required flags from here and reports any key not listed, and
// docs/scenario-reference.md is rendered from it, so documentation and parser cannot disagree.
#pragma once
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "fragdem/core/interval.hpp"
#include "fragdem/core/units.hpp"

namespace fragdem::io {

enum class ValueType {
  kTable,       // a sub-table with the keys listed below it
  kTableArray,  // [[name]] entries
  kOpenTable,   // a table whose keys are listed as `path."key"` entries (stage set)
  kString,      // free text, or one of `choices`
  kInteger,
  kBoolean,
  kQuantity,       // number in SI or "VALUE UNIT"
  kVector,         // [x, y, z] in SI or "X Y Z UNIT"
  kStringPair,     // ["a", "b"]
  kIntegerTriple,  // [nx, ny, nz]
  kIntegerArray,
  kStringArray,      // ["a", "b", ...]
  kQuantityArray,    // [0.1, 0.2, ...] or ["4.75 mm", ...]: numbers in SI or "VALUE UNIT"
  kTimeOrAuto,       // "auto" or a time
  kStepsOrTime,      // integer steps or a time string
  kQuantityOrTable,  // a number, or a table with `value` and more (axial_strain)
  kFalse,            // only `false` is meaningful (stage set: disable a servo)
};

struct KeySpec {
  std::string path;  // pattern: "material[].young", "stage[].set.\"run.gravity\""
  ValueType type = ValueType::kString;
  Dimension dimension;                  // quantities and vectors
  Interval range;                       // quantities and integers
  bool required = false;                // where the key applies (see applies_to)
  std::string default_value;            // as a user would write it; empty = none
  std::vector<std::string> choices;     // allowed strings, when a closed set
  std::vector<std::string> applies_to;  // values of the table's kind/shape; empty = all
  std::string description;
};

// The full list, in documentation order.
const std::vector<KeySpec>& scenario_keys();

// The entry for a pattern, or nullptr.  A path may have several entries with disjoint
// applies_to (generate[].count is [nx, ny, nz] for "lattice" and N for "random_fill"); this
// gives the first of them.
const KeySpec* find_key_spec(std::string_view pattern);

// The entry for a pattern that applies to `kind` (the table's kind or shape; empty: any):
// among the entries of the path the one listing `kind`, else the first.  nullptr if none.
const KeySpec* find_key_spec(std::string_view pattern, std::string_view kind);

// Every entry of a pattern, in list order (empty if none).
const std::vector<const KeySpec*>& find_key_specs(std::string_view pattern);

// "quantity", "array of tables", ... as shown in the documentation.
std::string type_text(const KeySpec& spec);

// Markdown tables of every key, grouped by top-level section.
std::string scenario_reference_markdown();

}  // namespace fragdem::io
