// Reports every key of the document that scenario_keys() does not list, with the closest
// listed sibling as a suggestion ("unknown key `youngs`; did you mean `young`?").
#pragma once
#include <toml++/toml.h>

#include <string>
#include <vector>

#include "fragdem/io/table_reader.hpp"

namespace fragdem::io {

void report_unknown_keys(const toml::table& root, IssueCollector& issues);

// The keys listed directly under a pattern ("" = top level, "material[]", "wall[].servo").
std::vector<std::string> child_keys(const std::string& pattern);

// "unknown key `x`; did you mean `y`?" or "unknown key `x`; expected one of: a, b".
std::string unknown_key_message(const std::string& key, const std::string& pattern);

}  // namespace fragdem::io
