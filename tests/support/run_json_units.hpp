// The units run.json lists for its history columns and lab results: every name a run writes
// must have one (a new column or result without a rule in run/run_units.cpp fails here), and
// each must be a unit the parser reads, so that `fragdem plot --y-unit` can check it.
#pragma once
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "fragdem/core/units.hpp"

namespace fragdem::test_support {

inline void expect_unit_list_covers(const nlohmann::json& run, const char* values,
                                    const char* units) {
  ASSERT_TRUE(run.contains(units)) << units;
  const auto& u = run.at(units);
  const auto check = [&](const std::string& name) {
    ASSERT_TRUE(u.contains(name)) << units << " lacks " << name;
    const std::string unit = u.at(name).get<std::string>();
    EXPECT_FALSE(unit.empty()) << units << ": no unit known for " << name;
    if (!unit.empty() && unit != "1")
      EXPECT_TRUE(static_cast<bool>(parse_unit(unit))) << name << ": " << unit;
  };
  ASSERT_TRUE(run.at(values).is_object()) << values;
  for (auto it = run.at(values).begin(); it != run.at(values).end(); ++it) check(it.key());
}

// results_units covers results; history_units has a unit for each of its columns (it lists
// every column of history.csv).
inline void expect_known_units(const nlohmann::json& run) {
  if (run.contains("results")) expect_unit_list_covers(run, "results", "results_units");
  expect_unit_list_covers(run, "history_units", "history_units");
}

}  // namespace fragdem::test_support
