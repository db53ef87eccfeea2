// Typed access to one TOML table of a scenario, driven by scenario_keys(): each getter takes
// the key's dimension, range and required flag from its KeySpec and reports every problem
// (with file position and key path) into an IssueCollector instead of stopping.
#pragma once
#include <toml++/toml.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "fragdem/core/error.hpp"
#include "fragdem/core/vec3.hpp"
#include "fragdem/io/scenario_keys.hpp"

namespace fragdem::io {

// All problems found in one scenario, and the map from TOML nodes to file positions.
class IssueCollector {
 public:
  explicit IssueCollector(std::string file) : file_(std::move(file)) {}

  void add(SourcePosition where, std::string key_path, std::string message);
  [[nodiscard]] bool empty() const { return issues_.empty(); }
  [[nodiscard]] std::vector<ScenarioIssue> take() { return std::move(issues_); }
  [[nodiscard]] const std::string& file() const { return file_; }

  [[nodiscard]] SourcePosition position(const toml::node& node) const;
  [[nodiscard]] SourcePosition position(const toml::source_region& region) const;
  // Nodes inserted by --set overrides have no source region; they are placed on the command line.
  void place(const toml::node* node, SourcePosition where) { placed_[node] = std::move(where); }

 private:
  std::string file_;
  std::vector<ScenarioIssue> issues_;
  std::unordered_map<const toml::node*, SourcePosition> placed_;
};

// "a string \"abc\"", "an integer 3", "a table": how a wrong value is named in messages.
std::string describe_node(const toml::node& node);

// Conversions of one value by its spec; nullopt after reporting when invalid.
std::optional<double> read_quantity(const toml::node& node, const KeySpec& spec,
                                    IssueCollector& issues, const std::string& key_path);
std::optional<Vec3> read_vector(const toml::node& node, const KeySpec& spec, IssueCollector& issues,
                                const std::string& key_path);

class TableReader {
 public:
  TableReader(IssueCollector& issues, const toml::table& table, std::string path,
              std::string pattern)
      : issues_(&issues), table_(&table), path_(std::move(path)), pattern_(std::move(pattern)) {}

  [[nodiscard]] const toml::table& table() const { return *table_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] std::string key_path(std::string_view key) const;
  [[nodiscard]] SourcePosition where() const { return issues_->position(*table_); }
  [[nodiscard]] SourcePosition where(std::string_view key) const;
  [[nodiscard]] const toml::node* find(std::string_view key) const;
  [[nodiscard]] bool has(std::string_view key) const { return find(key) != nullptr; }
  IssueCollector& issues() const { return *issues_; }

  // The table's kind or shape: keys whose applies_to excludes it are reported, and required
  // keys that do not apply to it are not required.
  void set_kind(std::string kind);
  void report(std::string_view key, std::string message) const;

  std::optional<double> quantity(std::string_view key) const;
  std::optional<Vec3> vector(std::string_view key) const;
  std::optional<std::string> string(std::string_view key) const;
  // A string that must be one of the spec's choices.
  std::optional<std::string> choice(std::string_view key) const;
  std::optional<std::int64_t> integer(std::string_view key) const;
  std::optional<bool> boolean(std::string_view key) const;
  std::optional<TableReader> subtable(std::string_view key) const;
  std::optional<std::array<std::string, 2>> string_pair(std::string_view key) const;
  std::optional<std::array<int, 3>> integer_triple(std::string_view key) const;
  std::optional<std::vector<std::int64_t>> integer_array(std::string_view key) const;
  std::optional<std::vector<std::string>> string_array(std::string_view key) const;
  // An array of quantities, each a number in SI or a "VALUE UNIT" string of the spec's
  // dimension and in its range: ["4.75 mm", "9.5 mm"].  Every bad element is reported.
  std::optional<std::vector<double>> quantity_array(std::string_view key) const;

  // The spec of a key of this table.  A key missing from scenario_keys() is a programming
  // error (the reader reads a key the documentation does not list): std::logic_error.
  [[nodiscard]] const KeySpec& spec(std::string_view key) const;

  // The value node, or nullptr after reporting a missing required key.
  const toml::node* value(std::string_view key) const;

 private:
  [[nodiscard]] bool applies(const KeySpec& spec) const;
  std::optional<std::int64_t> to_integer(const toml::node& node, const KeySpec& spec,
                                         const std::string& key_path) const;

  IssueCollector* issues_;
  const toml::table* table_;
  std::string path_;     // "wall[0].servo"
  std::string pattern_;  // "wall[].servo"
  std::string kind_;
};

}  // namespace fragdem::io
