// The parsed scenario as JSON, every quantity in SI, for run.json ("scenario" entry).  Keys
// follow the TOML keys; absent optional values are null; source positions are left out.
#pragma once
#include <nlohmann/json.hpp>

#include "fragdem/io/scenario.hpp"

namespace fragdem::io {

nlohmann::json scenario_to_json(const Scenario& scenario);

}  // namespace fragdem::io
