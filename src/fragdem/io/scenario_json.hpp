// The parsed scenario as JSON, every quantity in SI, for run.json ("scenario" entry).  Keys
// follow the TOML keys; absent optional values are null; source positions are left out.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "fragdem/io/scenario.hpp"

namespace fragdem::io {

nlohmann::json scenario_to_json(const Scenario& scenario);

// What a run computes, as 16 hex digits: a digest of the parsed scenario (every quantity in SI,
// so "0.2 mm" and 0.0002 agree) without what leaves the results alone (the file's name, the
// thread count, the guards and checkpoint cadence).  A sweep knows a point already run, by it
// or by hand, by this identity (run.json "scenario_identity").
std::string scenario_identity(const Scenario& scenario);

}  // namespace fragdem::io
