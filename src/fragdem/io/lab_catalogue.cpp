#include "fragdem/io/lab_catalogue.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "fragdem/io/scenario_sections.hpp"

namespace fragdem::io {
namespace {

// Calls f(type) for every test type of the list, in order.
template <class F, class... Tests>
void for_each_test_type(F&& f, std::variant<NoLabTest, Tests...>* /*list*/) {
  (f(static_cast<Tests*>(nullptr)), ...);
}
template <class F>
void for_each_test(F&& f) {
  for_each_test_type(f, static_cast<LabTestConfig*>(nullptr));
}

// The value a user would write for `v`; empty when there is none to show.
// A number outside the key's range (a count of 0 where >= 1 is needed) is "no default".
std::string shown(double v, const Interval& r) {
  return std::isnan(v) || !r.contains(v) ? std::string() : fmt::format("{}", v);
}
std::string shown(const std::optional<double>& /*v*/, const Interval& /*r*/) { return {}; }
std::string shown(int v, const Interval& r) { return shown(static_cast<double>(v), r); }
std::string shown(bool v, const Interval& /*r*/) { return v ? "true" : "false"; }
std::string shown(const std::string& v, const Interval& /*r*/) {
  return v.empty() ? v : fmt::format("\"{}\"", v);
}
std::string shown(const std::vector<double>& /*v*/, const Interval& /*r*/) { return {}; }

ValueType value_type(double) { return ValueType::kQuantity; }
ValueType value_type(const std::optional<double>&) { return ValueType::kQuantity; }
ValueType value_type(int) { return ValueType::kInteger; }
ValueType value_type(bool) { return ValueType::kBoolean; }
ValueType value_type(const std::string&) { return ValueType::kString; }
ValueType value_type(const std::vector<double>&) { return ValueType::kQuantityArray; }

template <class Test>
KeySpec key_spec(const LabKey<Test>& k) {
  static const Test defaults{};
  KeySpec s;
  s.path = fmt::format("lab.{}", k.key);
  std::visit(
      [&](auto field) {
        const auto& v = defaults.*field;
        s.type = value_type(v);
        if (!k.required)
          s.default_value = k.default_text.empty() ? shown(v, k.range) : k.default_text;
      },
      k.field);
  s.dimension = k.dimension;
  s.range = k.range;
  s.required = k.required;
  s.applies_to = {std::string(Test::kName)};
  for (auto c : k.choices) s.choices.emplace_back(c);
  s.description = std::string(k.description);
  return s;
}

bool same_key(const KeySpec& a, const KeySpec& b) {
  return a.path == b.path && a.type == b.type && a.dimension == b.dimension &&
         a.range.describe() == b.range.describe() && a.required == b.required &&
         a.default_value == b.default_value && a.description == b.description;
}

// Reads one declared key into `test`.
template <class Test>
void read_key(const TableReader& t, ReadContext& c, const LabKey<Test>& k, Test& test) {
  std::visit(
      [&](auto field) {
        auto& v = test.*field;
        using V = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<V, double>) {
          if (auto q = t.quantity(k.key)) v = *q;
        } else if constexpr (std::is_same_v<V, std::optional<double>>) {
          v = t.quantity(k.key);
        } else if constexpr (std::is_same_v<V, int>) {
          if (auto n = t.integer(k.key))
            v = static_cast<int>(std::min<std::int64_t>(*n, 1'000'000'000));
        } else if constexpr (std::is_same_v<V, bool>) {
          if (auto b = t.boolean(k.key)) v = *b;
        } else if constexpr (std::is_same_v<V, std::string>) {
          if (auto s = k.choices.empty() ? t.string(k.key) : t.choice(k.key)) {
            if (k.names_material) c.materials.check(t, k.key, *s);
            v = *s;
          }
        } else {
          if (auto list = t.quantity_array(k.key)) v = *list;
        }
      },
      k.field);
}

template <class Test>
void read_test(const TableReader& t, ReadContext& c, LabConfig& lab) {
  Test test;
  for (const auto& k : Test::keys()) read_key(t, c, k, test);
  Test::check(t, c, test);
  lab.test = std::move(test);
}

}  // namespace

std::vector<std::string> lab_test_names() {
  std::vector<std::string> names;
  for_each_test([&](auto* test) { names.emplace_back(std::decay_t<decltype(*test)>::kName); });
  return names;
}

std::vector<KeySpec> lab_key_specs() {
  std::string tests;
  for_each_test([&](auto* test) {
    using Test = std::decay_t<decltype(*test)>;
    tests += fmt::format("{}{}: {}", tests.empty() ? "" : "; ", Test::kName, Test::kSummary);
  });
  std::vector<KeySpec> k;
  k.push_back({"lab",
               ValueType::kTable,
               {},
               interval::kAny,
               false,
               "",
               {},
               {},
               "Laboratory test: adds walls, stages, history columns and results."});
  k.push_back({"lab.test",
               ValueType::kString,
               {},
               interval::kAny,
               true,
               "",
               lab_test_names(),
               {},
               fmt::format("The test. {}.", tests)});
  for_each_test([&](auto* test) {
    using Test = std::decay_t<decltype(*test)>;
    for (const auto& key : Test::keys()) {
      KeySpec s = key_spec(key);
      const auto same =
          std::find_if(k.begin(), k.end(), [&](const KeySpec& o) { return same_key(o, s); });
      if (same != k.end())
        same->applies_to.push_back(s.applies_to.front());
      else
        k.push_back(std::move(s));
    }
  });
  return k;
}

void read_lab(const TableReader& root, ReadContext& c) {
  auto t = root.subtable("lab");
  if (!t) return;
  c.scenario.lab.where = t->where();
  const auto name = t->choice("test");
  if (!name) return;
  t->set_kind(*name);
  for_each_test([&](auto* test) {
    using Test = std::decay_t<decltype(*test)>;
    if (*name == Test::kName) read_test<Test>(*t, c, c.scenario.lab);
  });
}

nlohmann::json lab_json(const LabConfig& lab) {
  if (!lab.active()) return nullptr;
  nlohmann::json j = {{"test", std::string(lab.name())}};
  std::visit(
      [&](const auto& test) {
        using Test = std::decay_t<decltype(test)>;
        if constexpr (!std::is_same_v<Test, NoLabTest>)
          for (const auto& k : Test::keys())
            std::visit(
                [&](auto field) {
                  const auto& v = test.*field;
                  if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::optional<double>>)
                    j[std::string(k.key)] = v ? nlohmann::json(*v) : nlohmann::json(nullptr);
                  else
                    j[std::string(k.key)] = v;
                },
                k.field);
      },
      lab.test);
  return j;
}

}  // namespace fragdem::io
