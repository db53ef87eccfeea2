// libFuzzer entry for the scenario reader: any input must either parse or throw
// ScenarioError; anything else (a crash, a sanitizer report, another exception) is a bug.
// Leading lines "#set KEY=VALUE" are passed as --set overrides, so they are fuzzed too.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fragdem/io/scenario_json.hpp"
#include "fragdem/io/scenario_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Real scenarios with explicit particles are larger, but 64 KiB covers every code path and
  // keeps each run fast enough for the search.
  if (size > 64 * 1024) return 0;
  std::string_view text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  while (text.starts_with("#set ")) {
    const auto end = text.find('\n');
    overrides.emplace_back(
        text.substr(5, end == std::string_view::npos ? std::string_view::npos : end - 5));
    text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
  }
  try {
    const auto scenario = fragdem::io::read_scenario_string(text, "fuzz.toml", overrides);
    // run.json must be writable for every accepted scenario.
    (void)fragdem::io::scenario_to_json(scenario).dump();
  } catch (const fragdem::ScenarioError&) {
  }
  return 0;
}
