#include "fragdem/io/table_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fragdem/io/near_miss.hpp"

namespace fragdem::io {
namespace {

// Long values are cut in messages: they only need to be recognisable.
std::string shorten(std::string_view s) {
  constexpr std::size_t kMax = 48;
  // Appended, not `+`: GCC 12 reports a false -Warray-bounds on the concatenation.
  std::string out(s.substr(0, std::min(s.size(), kMax)));
  if (s.size() > kMax) out += "...";
  return out;
}

std::string quantity_expectation(Dimension d) {
  if (d == dimension::kDimensionless) return "a dimensionless number (e.g. 0.35 or \"15 %\")";
  return fmt::format("{} (a number in {}, or a string like \"{}\")", describe(d), si_unit(d),
                     example(d));
}

std::string vector_expectation(Dimension d) {
  if (d == dimension::kDimensionless) return "a direction: an array of 3 numbers, e.g. [0, 0, 1]";
  return fmt::format("a vector of {}: an array of 3 numbers in {}, or a string like \"0 0 {}\"",
                     describe(d).substr(describe(d).find(' ') + 1), si_unit(d), example(d));
}

std::string range_message(const KeySpec& spec, const std::string& got) {
  return fmt::format("out of range: expected a value {}, got {}", spec.range.describe(), got);
}

std::string number_text(double v) { return fmt::format("{}", v); }

}  // namespace

void IssueCollector::add(SourcePosition where, std::string key_path, std::string message) {
  issues_.push_back({std::move(where), std::move(key_path), std::move(message)});
}

SourcePosition IssueCollector::position(const toml::node& node) const {
  if (const auto it = placed_.find(&node); it != placed_.end()) return it->second;
  return position(node.source());
}

SourcePosition IssueCollector::position(const toml::source_region& region) const {
  SourcePosition p;
  p.file = region.path ? *region.path : file_;
  p.line = static_cast<int>(region.begin.line);
  p.column = static_cast<int>(region.begin.column);
  return p;
}

std::string describe_node(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string:
      return fmt::format("a string \"{}\"", shorten(node.as_string()->get()));
    case toml::node_type::integer:
      return fmt::format("an integer {}", node.as_integer()->get());
    case toml::node_type::floating_point:
      return fmt::format("a float {}", number_text(node.as_floating_point()->get()));
    case toml::node_type::boolean:
      return node.as_boolean()->get() ? "a boolean true" : "a boolean false";
    case toml::node_type::array:
      return fmt::format("an array of {} element{}", node.as_array()->size(),
                         node.as_array()->size() == 1 ? "" : "s");
    case toml::node_type::table:
      return "a table";
    default:
      return "a date/time";
  }
}

std::optional<double> read_quantity(const toml::node& node, const KeySpec& spec,
                                    IssueCollector& issues, const std::string& key_path) {
  const auto fail = [&](std::string msg) -> std::optional<double> {
    issues.add(issues.position(node), key_path, std::move(msg));
    return std::nullopt;
  };
  double value = 0;
  std::string got;
  if (node.is_number()) {
    value = node.value<double>().value_or(0.0);
    if (!std::isfinite(value))
      return fail(fmt::format("expected a finite number, got {}", number_text(value)));
    got = number_text(value);
  } else if (const auto* s = node.as_string()) {
    const auto parsed = parse_scalar(s->get(), spec.dimension);
    if (!parsed) return fail(parsed.error());
    value = parsed.value();
    got = fmt::format("\"{}\" (= {} {})", shorten(s->get()), number_text(value),
                      si_unit(spec.dimension));
  } else {
    return fail(fmt::format("expected {}, got {}", quantity_expectation(spec.dimension),
                            describe_node(node)));
  }
  if (!spec.range.contains(value)) return fail(range_message(spec, got));
  return value;
}

std::optional<Vec3> read_vector(const toml::node& node, const KeySpec& spec, IssueCollector& issues,
                                const std::string& key_path) {
  const auto fail = [&](std::string msg) -> std::optional<Vec3> {
    issues.add(issues.position(node), key_path, std::move(msg));
    return std::nullopt;
  };
  if (const auto* s = node.as_string()) {
    const auto parsed = parse_vector(s->get(), spec.dimension);
    if (!parsed) return fail(parsed.error());
    return parsed.value();
  }
  const auto* a = node.as_array();
  if (!a || a->size() != 3 ||
      !std::all_of(a->begin(), a->end(), [](const toml::node& e) { return e.is_number(); }))
    return fail(fmt::format("expected {}, got {}", vector_expectation(spec.dimension),
                            describe_node(node)));
  Vec3 v;
  for (int i = 0; i < 3; ++i)
    v[i] = (*a)[static_cast<std::size_t>(i)].value<double>().value_or(0.0);
  if (!v.allFinite()) return fail("expected finite numbers");
  return v;
}

std::string TableReader::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : fmt::format("{}.{}", path_, key);
}

SourcePosition TableReader::where(std::string_view key) const {
  const auto* n = find(key);
  return n ? issues_->position(*n) : where();
}

const toml::node* TableReader::find(std::string_view key) const { return table_->get(key); }

void TableReader::set_kind(std::string kind) {
  kind_ = std::move(kind);
  for (auto&& [k, v] : *table_) {
    // Unknown keys have been reported by report_unknown_keys already.  A path listed once per
    // group of kinds (generate[].count) applies when any of its entries does.
    const auto& listed = find_key_specs(fmt::format("{}.{}", pattern_, k.str()));
    if (listed.empty() ||
        std::any_of(listed.begin(), listed.end(), [&](const KeySpec* s) { return applies(*s); }))
      continue;
    std::string kinds;
    for (const KeySpec* s : listed)
      for (const auto& a : s->applies_to) kinds += (kinds.empty() ? "\"" : ", \"") + a + "\"";
    issues_->add(issues_->position(k.source()), key_path(k.str()),
                 fmt::format("does not apply to \"{}\"; it is used with {}", kind_, kinds));
  }
}

bool TableReader::applies(const KeySpec& s) const {
  return kind_.empty() || s.applies_to.empty() ||
         std::find(s.applies_to.begin(), s.applies_to.end(), kind_) != s.applies_to.end();
}

void TableReader::report(std::string_view key, std::string message) const {
  issues_->add(where(key), key_path(key), std::move(message));
}

const KeySpec& TableReader::spec(std::string_view key) const {
  const std::string pattern =
      pattern_.empty() ? std::string(key) : fmt::format("{}.{}", pattern_, key);
  const KeySpec* s = find_key_spec(pattern, kind_);
  if (!s) throw std::logic_error("scenario key not listed in scenario_keys(): " + pattern);
  return *s;
}

const toml::node* TableReader::value(std::string_view key) const {
  const auto& s = spec(key);
  const auto* n = find(key);
  if (!n && s.required && applies(s)) {
    std::string what = type_text(s);
    if (s.type == ValueType::kQuantity) what = expectation(s.dimension);
    issues_->add(where(), key_path(key),
                 fmt::format("missing required key `{}`; expected {}", key, what));
  }
  return n;
}

std::optional<double> TableReader::quantity(std::string_view key) const {
  const auto* n = value(key);
  return n ? read_quantity(*n, spec(key), *issues_, key_path(key)) : std::nullopt;
}

std::optional<Vec3> TableReader::vector(std::string_view key) const {
  const auto* n = value(key);
  return n ? read_vector(*n, spec(key), *issues_, key_path(key)) : std::nullopt;
}

std::optional<std::string> TableReader::string(std::string_view key) const {
  const auto* n = value(key);
  if (!n) return std::nullopt;
  if (const auto* s = n->as_string()) return s->get();
  report(key, fmt::format("expected a string, got {}", describe_node(*n)));
  return std::nullopt;
}

std::optional<std::string> TableReader::choice(std::string_view key) const {
  auto s = string(key);
  if (!s) return std::nullopt;
  const auto& choices = spec(key).choices;
  if (std::find(choices.begin(), choices.end(), *s) != choices.end()) return s;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "\"" : ", \"") + c + "\"";
  const auto match = closest_match(*s, choices);
  const std::string hint = match ? fmt::format("; did you mean \"{}\"?", *match) : "";
  report(key, fmt::format("unknown value \"{}\"; expected one of {}{}", shorten(*s), list, hint));
  return std::nullopt;
}

std::optional<std::int64_t> TableReader::to_integer(const toml::node& node, const KeySpec& s,
                                                    const std::string& path) const {
  std::int64_t v = 0;
  if (const auto* i = node.as_integer()) {
    v = i->get();
  } else if (const auto* f = node.as_floating_point(); f && std::isfinite(f->get()) &&
                                                       std::trunc(f->get()) == f->get() &&
                                                       std::abs(f->get()) < 9e15) {
    v = static_cast<std::int64_t>(f->get());  // 1e4 steps is an integer written as a float
  } else {
    issues_->add(issues_->position(node), path,
                 fmt::format("expected an integer, got {}", describe_node(node)));
    return std::nullopt;
  }
  if (!s.range.contains(static_cast<double>(v))) {
    issues_->add(issues_->position(node), path, range_message(s, std::to_string(v)));
    return std::nullopt;
  }
  return v;
}

std::optional<std::int64_t> TableReader::integer(std::string_view key) const {
  const auto* n = value(key);
  return n ? to_integer(*n, spec(key), key_path(key)) : std::nullopt;
}

std::optional<bool> TableReader::boolean(std::string_view key) const {
  const auto* n = value(key);
  if (!n) return std::nullopt;
  if (const auto* b = n->as_boolean()) return b->get();
  report(key, fmt::format("expected a boolean (true or false), got {}", describe_node(*n)));
  return std::nullopt;
}

std::optional<TableReader> TableReader::subtable(std::string_view key) const {
  const auto* n = value(key);
  if (!n) return std::nullopt;
  if (const auto* t = n->as_table())
    return TableReader(*issues_, *t, key_path(key), spec(key).path);
  report(key, fmt::format("expected a table, got {}", describe_node(*n)));
  return std::nullopt;
}

std::optional<std::array<std::string, 2>> TableReader::string_pair(std::string_view key) const {
  const auto* n = value(key);
  if (!n) return std::nullopt;
  const auto* a = n->as_array();
  if (a && a->size() == 2 && (*a)[0].is_string() && (*a)[1].is_string())
    return std::array<std::string, 2>{(*a)[0].as_string()->get(), (*a)[1].as_string()->get()};
  report(key, fmt::format("expected an array of 2 strings, like [\"glass\", \"steel\"], got {}",
                          describe_node(*n)));
  return std::nullopt;
}

std::optional<std::array<int, 3>> TableReader::integer_triple(std::string_view key) const {
  const auto* n = value(key);
  if (!n) return std::nullopt;
  const auto* a = n->as_array();
  if (!a || a->size() != 3) {
    report(key, fmt::format("expected an array of 3 integers, like [20, 20, 50], got {}",
                            describe_node(*n)));
    return std::nullopt;
  }
  std::array<int, 3> out{};
  bool ok = true;
  for (std::size_t i = 0; i < 3; ++i) {
    auto v = to_integer((*a)[i], spec(key), fmt::format("{}[{}]", key_path(key), i));
    if (v && *v > std::numeric_limits<int>::max()) {
      issues_->add(
          issues_->position((*a)[i]), fmt::format("{}[{}]", key_path(key), i),
          fmt::format("out of range: expected at most {}", std::numeric_limits<int>::max()));
      v.reset();
    }
    if (v)
      out[i] = static_cast<int>(*v);
    else
      ok = false;
  }
  return ok ? std::optional(out) : std::nullopt;
}

std::optional<std::vector<std::int64_t>> TableReader::integer_array(std::string_view key) const {
  const auto* n = value(key);
  if (!n) return std::nullopt;
  const auto* a = n->as_array();
  if (!a) {
    report(key,
           fmt::format("expected an array of integers, like [0, 1], got {}", describe_node(*n)));
    return std::nullopt;
  }
  std::vector<std::int64_t> out;
  bool ok = true;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const auto v = to_integer((*a)[i], spec(key), fmt::format("{}[{}]", key_path(key), i));
    if (v)
      out.push_back(*v);
    else
      ok = false;
  }
  return ok ? std::optional(out) : std::nullopt;
}

std::optional<std::vector<double>> TableReader::quantity_array(std::string_view key) const {
  const auto* n = value(key);
  if (!n) return std::nullopt;
  const auto* a = n->as_array();
  if (!a) {
    report(key, fmt::format("expected an array of {}, like [1, 2], got {}",
                            quantity_expectation(spec(key).dimension), describe_node(*n)));
    return std::nullopt;
  }
  std::vector<double> out;
  bool ok = true;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const auto v =
        read_quantity((*a)[i], spec(key), *issues_, fmt::format("{}[{}]", key_path(key), i));
    if (v)
      out.push_back(*v);
    else
      ok = false;
  }
  return ok ? std::optional(out) : std::nullopt;
}

std::optional<std::vector<std::string>> TableReader::string_array(std::string_view key) const {
  const auto* n = value(key);
  if (!n) return std::nullopt;
  const auto* a = n->as_array();
  if (!a) {
    report(key, fmt::format("expected an array of strings, like [\"a\", \"b\"], got {}",
                            describe_node(*n)));
    return std::nullopt;
  }
  std::vector<std::string> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const auto* s = (*a)[i].as_string();
    if (!s) {
      report(key, fmt::format("element {}: expected a string, got {}", i, describe_node((*a)[i])));
      return std::nullopt;
    }
    out.push_back(s->get());
  }
  return out;
}

}  // namespace fragdem::io
