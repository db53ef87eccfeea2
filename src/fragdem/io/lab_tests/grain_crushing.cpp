#include "fragdem/io/lab_tests/grain_crushing.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>

#include "fragdem/io/scenario_sections.hpp"

namespace fragdem::io {

using namespace dimension;
namespace {

template <class Test>
void add_crush_keys(LabKeys<Test>& k) {
  add_platen_loading_keys(k, "the grain's material");
  add_fragmentation_keys(k, "2 % of D", "25 % of D");
  k.push_back(quantity_key<Test>(
      "split_fraction", &Test::split_fraction, kDimensionless, interval::kUnitClosedOpen,
      "... or when the largest bonded piece has lost this fraction of the mass (0: off)."));
  k.push_back(quantity_key<Test>("kappa", &Test::kappa, kDimensionless, interval::kPositive,
                                 "Strength sigma = kappa F / d^2 (seed eq. 3.1)."));
}

// "N1xN2" -> (N1, N2); nullopt if malformed.
std::optional<std::pair<int, int>> parse_layout(const std::string& s) {
  const auto x = s.find('x');
  if (x == std::string::npos) return std::nullopt;
  int a = 0, b = 0;
  const auto r1 = std::from_chars(s.data(), s.data() + x, a);
  const auto r2 = std::from_chars(s.data() + x + 1, s.data() + s.size(), b);
  if (r1.ec != std::errc() || r1.ptr != s.data() + x || r2.ec != std::errc() ||
      r2.ptr != s.data() + s.size() || a < 1 || b < 1)
    return std::nullopt;
  return std::pair{a, b};
}

// The grain the test crushes.
void require_grain(const TableReader& t, ReadContext& c, std::string_view test) {
  const auto& g = c.scenario.generators;
  if (std::none_of(g.begin(), g.end(),
                   [](const auto& x) { return std::holds_alternative<HcpClusterGenerator>(x); }))
    c.issues.add(t.where(), "lab.test",
                 fmt::format("lab test \"{}\" crushes a grain; expected a [[generate]] entry with "
                             "kind = \"hcp_cluster\"",
                             test));
}

}  // namespace

const LabKeys<SingleGrainCrushTest>& SingleGrainCrushTest::keys() {
  static const auto k = [] {
    LabKeys<SingleGrainCrushTest> k;
    add_crush_keys(k);
    return k;
  }();
  return k;
}

void SingleGrainCrushTest::check(const TableReader& t, ReadContext& c,
                                 SingleGrainCrushTest& /*test*/) {
  require_grain(t, c, kName);
}

const LabKeys<ShieldingTest>& ShieldingTest::keys() {
  static const auto k = [] {
    LabKeys<ShieldingTest> k;
    add_crush_keys(k);
    k.push_back(text_key<ShieldingTest>(
        "shield_layout", &ShieldingTest::shield_layout,
        "\"N1xN2\" of seed table 3.2 (e.g. \"10x3\") or \"random\".", true));
    k.push_back(count_key<ShieldingTest>("shield_count", &ShieldingTest::shield_count,
                                         interval::kAtLeastOne, "Walls of a random layout."));
    k.push_back(quantity_key<ShieldingTest>("shield_radius", &ShieldingTest::shield_radius, kLength,
                                            interval::kPositive, "Radius of the shielding disks.",
                                            "0.05 mm"));
    k.push_back(material_key<ShieldingTest>("shield_material", &ShieldingTest::shield_material,
                                            "Material of the shielding walls.", "platen_material"));
    k.push_back(quantity_key<ShieldingTest>(
        "shield_velocity", &ShieldingTest::shield_velocity, kVelocity, interval::kPositive,
        "Approach speed of the shielding walls until the first bond breaks.", "platen_velocity"));
    k.push_back(quantity_key<ShieldingTest>(
        "shield_max_travel", &ShieldingTest::shield_max_travel, kLength, interval::kPositive,
        "The shielding walls also stop after moving this far (no bond broke).",
        "0.5 x ball radius"));
    return k;
  }();
  return k;
}

void ShieldingTest::check(const TableReader& t, ReadContext& c, ShieldingTest& test) {
  require_grain(t, c, kName);
  const std::string& v = test.shield_layout;
  if (v.empty()) return;  // required: reported by the reader
  if (v == "random") {
    if (!t.has("shield_count"))
      c.issues.add(t.where(), "lab.shield_count",
                   "shield_layout = \"random\" needs shield_count (the number of walls)");
    test.shield_count = std::min(test.shield_count, 100000);
    return;
  }
  if (const auto l = parse_layout(v)) {
    test.shield_count = l->first * l->second;
    test.shield_n1 = l->first;
    test.shield_n2 = l->second;
    if (l->second % 2 == 0 || l->second > 7)
      t.report("shield_layout",
               fmt::format("\"{}\": N2 = {} circles of latitude; expected 1, 3, 5 or 7 "
                           "(seed table 3.2: 0, +-15, +-30, +-45 deg)",
                           v, l->second));
  } else {
    t.report(
        "shield_layout",
        fmt::format("\"{}\"; expected \"N1xN2\" (e.g. \"10x3\", seed table 3.2) or \"random\"", v));
  }
  if (t.has("shield_count"))
    t.report("shield_count",
             "shield_count is for random layouts; a symmetric layout has N1 x N2 walls");
}

}  // namespace fragdem::io
