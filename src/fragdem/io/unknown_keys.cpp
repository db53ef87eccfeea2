#include "fragdem/io/unknown_keys.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "fragdem/io/near_miss.hpp"

namespace fragdem::io {
namespace {

std::string join(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

void walk(const toml::table& table, const std::string& path, const std::string& pattern,
          IssueCollector& issues) {
  for (auto&& [k, v] : table) {
    const std::string key(k.str());
    const std::string child_pattern = join(pattern, key);
    const std::string child_path = join(path, key);
    const KeySpec* spec = find_key_spec(child_pattern);
    if (!spec) {
      issues.add(issues.position(k.source()), child_path, unknown_key_message(key, pattern));
      continue;
    }
    // Wrong shapes (an array where a table belongs) are the typed reader's to report.
    if (spec->type == ValueType::kTable || spec->type == ValueType::kQuantityOrTable) {
      if (const auto* sub = v.as_table()) walk(*sub, child_path, child_pattern, issues);
    } else if (spec->type == ValueType::kTableArray) {
      if (const auto* array = v.as_array()) {
        for (std::size_t i = 0; i < array->size(); ++i)
          if (const auto* sub = (*array)[i].as_table())
            walk(*sub, fmt::format("{}[{}]", child_path, i), child_pattern + "[]", issues);
      }
    }
  }
}

}  // namespace

std::vector<std::string> child_keys(const std::string& pattern) {
  std::vector<std::string> out;
  const std::string prefix = pattern.empty() ? "" : pattern + ".";
  for (const auto& s : scenario_keys()) {
    if (!s.path.starts_with(prefix)) continue;
    const std::string rest = s.path.substr(prefix.size());
    // A path listed once per group of kinds (generate[].count) is one key.
    if (rest.find_first_of(".[\"") == std::string::npos &&
        std::find(out.begin(), out.end(), rest) == out.end())
      out.push_back(rest);
  }
  return out;
}

std::string unknown_key_message(const std::string& key, const std::string& pattern) {
  const auto siblings = child_keys(pattern);
  const std::string hint = did_you_mean(key, siblings);
  if (!hint.empty()) return fmt::format("unknown key `{}`{}", key, hint);
  std::string list;
  for (const auto& s : siblings) list += (list.empty() ? "" : ", ") + s;
  return fmt::format("unknown key `{}`; expected one of: {}", key, list);
}

void report_unknown_keys(const toml::table& root, IssueCollector& issues) {
  walk(root, "", "", issues);
}

}  // namespace fragdem::io
