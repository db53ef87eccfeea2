// The units run.json lists for its history columns and lab results: every name a run writes
// must have one (a new column or result without a rule in run/run_units.cpp fails here), and
// each must be a unit the parser reads, so that `fragdem plot --y-unit` can check it.  Whether
// each unit is the right one is tests/unit/test_run_units.cpp's business.
#pragma once
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "fragdem/core/units.hpp"

namespace fragdem::test_support {

inline void expect_unit_listed(const nlohmann::json& units, const char* list,
                               const std::string& name) {
  ASSERT_TRUE(units.contains(name)) << list << " lacks " << name;
  const std::string unit = units.at(name).get<std::string>();
  EXPECT_FALSE(unit.empty()) << list << ": no unit known for " << name;
  if (!unit.empty() && unit != "1") {
    EXPECT_TRUE(static_cast<bool>(parse_unit(unit))) << name << ": " << unit;
  }
}

// results_units covers run.json's results, and history_units every column of DIR/history.csv.
inline void expect_known_units(const nlohmann::json& run, const std::filesystem::path& dir) {
  if (run.contains("results")) {
    ASSERT_TRUE(run.contains("results_units"));
    for (auto it = run.at("results").begin(); it != run.at("results").end(); ++it)
      expect_unit_listed(run.at("results_units"), "results_units", it.key());
  }
  ASSERT_TRUE(run.contains("history_units"));
  std::ifstream in(dir / "history.csv");
  std::string header;
  ASSERT_TRUE(static_cast<bool>(std::getline(in, header))) << dir / "history.csv";
  std::stringstream columns(header);
  for (std::string c; std::getline(columns, c, ',');)
    expect_unit_listed(run.at("history_units"), "history_units", c);
}

}  // namespace fragdem::test_support
