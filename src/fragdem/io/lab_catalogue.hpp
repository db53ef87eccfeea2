// What is derived from the tests' declarations (io/lab_tests.hpp): the [lab] entries of the key
// table, and the run.json echo of a [lab] table.  The reader is read_lab (scenario_sections.hpp).
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fragdem/io/lab_tests.hpp"
#include "fragdem/io/scenario_keys.hpp"

namespace fragdem::io {

// The [lab] table, `lab.test` and every test's keys (a key several tests declare alike is one
// entry that applies to all of them).
std::vector<KeySpec> lab_key_specs();

// The names of the tests, in list order ("none" left out).
std::vector<std::string> lab_test_names();

// {"test": name, key: value, ...} of the given test; null without [lab].
nlohmann::json lab_json(const LabConfig& lab);

}  // namespace fragdem::io
