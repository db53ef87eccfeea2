#include "fragdem/io/scenario_overrides.hpp"

#include <fmt/format.h>

#include <charconv>
#include <optional>

#include "fragdem/io/near_miss.hpp"
#include "fragdem/io/toml_precheck.hpp"
#include "fragdem/io/unknown_keys.hpp"

namespace fragdem::io {
namespace {

struct Segment {
  std::string name;
  std::optional<std::size_t> index;  // material[0]
  int column = 1;                    // 1-based, in the override text
};

struct Override {
  std::string text;
  int line = 1;
  IssueCollector* issues = nullptr;

  SourcePosition at(int column) const { return {kCommandLine, line, column}; }
  void fail(int column, const std::string& key, std::string message) const {
    issues->add(at(column), key, std::move(message));
  }
};

std::optional<std::vector<Segment>> split_path(const Override& o, std::string_view key) {
  std::vector<Segment> segments;
  std::size_t i = 0;
  while (i <= key.size()) {
    Segment s;
    s.column = static_cast<int>(i) + 1;
    while (i < key.size() && key[i] != '.' && key[i] != '[') s.name += key[i++];
    if (i < key.size() && key[i] == '[') {
      const auto close = key.find(']', i);
      std::size_t index = 0;
      const char* first = key.data() + i + 1;
      const char* last = key.data() + (close == std::string_view::npos ? i + 1 : close);
      const auto [end, ec] = std::from_chars(first, last, index);
      if (close == std::string_view::npos || ec != std::errc() || end != last) {
        o.fail(static_cast<int>(i) + 1, std::string(key),
               "expected `[INDEX]` with a non-negative integer");
        return std::nullopt;
      }
      s.index = index;
      i = close + 1;
    }
    if (s.name.empty()) {
      o.fail(s.column, std::string(key), "empty key segment; expected a path like `run.seed`");
      return std::nullopt;
    }
    segments.push_back(std::move(s));
    if (i == key.size()) break;
    if (key[i] != '.') {
      o.fail(static_cast<int>(i) + 1, std::string(key), "expected `.` between keys");
      return std::nullopt;
    }
    ++i;
  }
  return segments;
}

// The value as TOML, or as a plain string when it is not valid TOML ("0 0 -1 m/s").
toml::table parse_value(const Override& o, std::size_t equals) {
  const std::string value = o.text.substr(equals + 1);
  // Padding places the value at its own line and column in the error positions.
  const std::string snippet = std::string(static_cast<std::size_t>(o.line - 1), '\n') + "x" +
                              std::string(equals > 0 ? equals - 1 : 0, ' ') + "=" + value;
  if (!precheck_toml(snippet)) {
    try {
      auto t = toml::parse(snippet, std::string(kCommandLine));
      if (t.size() == 1 && t.contains("x")) return t;
    } catch (const toml::parse_error&) {
    }
  }
  toml::table t;
  t.insert("x", value);
  return t;
}

std::string entry_names(const toml::array& array) {
  std::string list;
  for (const auto& e : array)
    if (const auto* t = e.as_table())
      if (const auto name = (*t)["name"].value<std::string>())
        list += (list.empty() ? "" : ", ") + *name;
  return list;
}

toml::table* select_entry(const Override& o, const std::string& key, toml::node* node,
                          const Segment& array_seg, const Segment* name_seg) {
  auto* array = node ? node->as_array() : nullptr;
  if (!array) {
    o.fail(array_seg.column, key,
           fmt::format("the scenario has no [[{}]] entries", array_seg.name));
    return nullptr;
  }
  if (array_seg.index) {
    if (*array_seg.index >= array->size() || !(*array)[*array_seg.index].is_table()) {
      o.fail(array_seg.column, key,
             fmt::format("index {} is out of range: the scenario has {} [[{}]] entries",
                         *array_seg.index, array->size(), array_seg.name));
      return nullptr;
    }
    return (*array)[*array_seg.index].as_table();
  }
  if (!name_seg) {
    o.fail(array_seg.column, key,
           fmt::format("select an entry: `{0}.<name>.KEY` or `{0}[INDEX].KEY`", array_seg.name));
    return nullptr;
  }
  std::vector<std::string> names;
  for (auto& e : *array) {
    auto* t = e.as_table();
    if (!t) continue;
    const auto name = (*t)["name"].value<std::string>();
    if (name && *name == name_seg->name) return t;
    if (name) names.push_back(*name);
  }
  o.fail(name_seg->column, key,
         fmt::format("no {} named `{}`{} (defined: {})", array_seg.name, name_seg->name,
                     did_you_mean(name_seg->name, names), entry_names(*array)));
  return nullptr;
}

void insert_value(const Override& o, toml::table& target, const std::string& name,
                  toml::table value, int column) {
  auto [it, inserted] = target.insert_or_assign(name, std::move(*value.get("x")));
  (void)inserted;
  o.issues->place(&it->second, o.at(column));
}

void apply_one(toml::table& document, const Override& o) {
  const auto equals = o.text.find('=');
  if (equals == std::string::npos || equals == 0) {
    o.fail(1, o.text, "expected `key=value`, e.g. `run.seed=3`");
    return;
  }
  const std::string key = o.text.substr(0, equals);
  const auto segments = split_path(o, key);
  if (!segments) return;
  const int value_column = static_cast<int>(equals) + 2;

  toml::table* table = &document;
  std::string pattern;
  for (std::size_t i = 0; i < segments->size(); ++i) {
    const Segment& seg = (*segments)[i];
    const bool last = i + 1 == segments->size();
    const std::string child = pattern.empty() ? seg.name : pattern + "." + seg.name;
    const KeySpec* spec = find_key_spec(child);
    if (!spec) {
      o.fail(seg.column, key, unknown_key_message(seg.name, pattern));
      return;
    }
    toml::node* node = table->get(seg.name);
    if (spec->type == ValueType::kTableArray) {
      const Segment* name_seg = (!seg.index && !last) ? &(*segments)[++i] : nullptr;
      table = select_entry(o, key, node, seg, name_seg);
      if (!table) return;
      if (i + 1 == segments->size()) {
        o.fail(seg.column, key, fmt::format("expected a key after the entry, e.g. `{}.KEY`", key));
        return;
      }
      pattern = child + "[]";
      continue;
    }
    if (seg.index) {
      o.fail(seg.column, key,
             fmt::format("`{}` is not an array of tables; remove `[{}]`", seg.name, *seg.index));
      return;
    }
    if (last) {
      insert_value(o, *table, seg.name, parse_value(o, equals), value_column);
      return;
    }
    const bool nested = spec->type == ValueType::kTable ||
                        spec->type == ValueType::kQuantityOrTable ||
                        spec->type == ValueType::kOpenTable;
    if (!nested) {
      o.fail(
          seg.column, key,
          fmt::format("`{}` is not a table; it takes a value of type {}", child, type_text(*spec)));
      return;
    }
    if (!node) {
      auto [it, inserted] = table->insert(seg.name, toml::table{});
      (void)inserted;
      node = &it->second;
      o.issues->place(node, o.at(seg.column));
    }
    if (!node->is_table()) {
      o.fail(seg.column, key,
             fmt::format("`{}` is {} in the scenario, not a table", child, describe_node(*node)));
      return;
    }
    table = node->as_table();
    if (spec->type == ValueType::kOpenTable) {
      // stage[0].set.wall.top.velocity: the rest of the path is one quoted `set` key.
      std::string set_key;
      for (std::size_t j = i + 1; j < segments->size(); ++j)
        set_key += (set_key.empty() ? "" : ".") + (*segments)[j].name;
      insert_value(o, *table, set_key, parse_value(o, equals), value_column);
      return;
    }
    pattern = child;
  }
}

}  // namespace

void apply_overrides(toml::table& document, const std::vector<std::string>& overrides,
                     IssueCollector& issues) {
  for (std::size_t i = 0; i < overrides.size(); ++i)
    apply_one(document, Override{overrides[i], static_cast<int>(i) + 1, &issues});
}

}  // namespace fragdem::io
