// `--set key=value` overrides, applied to the parsed TOML document before validation so that
// an overridden value is checked exactly like one written in the file.
//   run.seed=3                    a key of a table
//   material.glass.young="70 GPa" an [[array]] entry chosen by its `name`
//   material[0].friction=0.3      ... or by its index
//   stage[1].set.wall.top.velocity="0 0 -1 m/s"   the rest of the path is one `set` key
// The value is read as TOML (`x = VALUE`); if that fails it is taken as a string, so quotes
// may be left out ("0 0 -1 m/s").  Problems are reported at "<command line>:N:COL", N being
// the override's position in the list.
#pragma once
#include <toml++/toml.h>

#include <string>
#include <vector>

#include "fragdem/io/table_reader.hpp"

namespace fragdem::io {

inline constexpr const char* kCommandLine = "<command line>";

void apply_overrides(toml::table& document, const std::vector<std::string>& overrides,
                     IssueCollector& issues);

}  // namespace fragdem::io
