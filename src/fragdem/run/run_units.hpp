// The SI unit of every history.csv column, listed in run.json (the CSV itself has no units row).
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace fragdem::run {

nlohmann::json history_units(const std::vector<std::string>& columns);

}  // namespace fragdem::run
