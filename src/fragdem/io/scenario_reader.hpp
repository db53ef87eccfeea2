// Reads and validates a scenario file (the contract is docs/scenario-reference.md, generated
// from io/scenario_keys).  Every problem found is collected and thrown together as one
// ScenarioError, each issue with FILE:LINE:COL, its key path and what was expected.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "fragdem/io/scenario.hpp"

namespace fragdem::io {

// `overrides` are `--set key=value` strings applied before validation (see scenario_overrides.hpp).
Scenario read_scenario_file(const std::string& path,
                            const std::vector<std::string>& overrides = {});

// As above, from text; `file_name` is used in messages and to resolve relative paths.
Scenario read_scenario_string(std::string_view toml_text, const std::string& file_name,
                              const std::vector<std::string>& overrides = {});

}  // namespace fragdem::io
