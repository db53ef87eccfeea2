// The SI units of history.csv's columns and of run.json's results, listed in run.json (the CSV
// itself has no units row, by the output contract).
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace fragdem::run {

// The SI unit of a history column or a lab result by its name: "Pa", "N", "m", "s", "J", ...;
// "1" for a count, ratio or flag; "" for a name no rule knows.
std::string unit_of(const std::string& name);

nlohmann::json history_units(const std::vector<std::string>& columns);

// The unit of every key of run.json "results", listed beside them as "results_units".
nlohmann::json results_units(const nlohmann::json& results);

}  // namespace fragdem::run
