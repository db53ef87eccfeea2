// [lab]: the laboratory presets of seed ch. 3 (single-grain crushing, shielding).
#include <fmt/format.h>

#include <algorithm>
#include <charconv>

#include "fragdem/io/scenario_sections.hpp"

namespace fragdem::io {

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

// test = "oedometer" (seed sec. 4.5.1).
void read_oedometer(const TableReader& t, ReadContext& c) {
  LabConfig& lab = c.scenario.lab;
  lab.test = LabTest::kOedometer;
  if (auto v = t.string("platen_material")) {
    c.materials.check(t, "platen_material", *v);
    lab.platen_material = *v;
  }
  if (auto v = t.string("cell_material")) {
    c.materials.check(t, "cell_material", *v);
    lab.cell_material = *v;
  } else {
    lab.cell_material = lab.platen_material;
  }
  if (lab.cell_material.empty())
    c.issues.add(t.where(), "lab.cell_material",
                 "the oedometer needs a material for its cell and platens: "
                 "cell_material (or platen_material) = the name of a [[material]]");
  if (auto v = t.quantity("platen_velocity")) lab.platen_velocity = *v;
  if (auto v = t.quantity("cell_diameter")) lab.cell_diameter = *v;
  if (auto v = t.quantity("cell_height")) lab.cell_height = *v;
  if (auto v = t.quantity("axial_strain")) lab.axial_strain = *v;
  lab.sample_height = t.quantity("sample_height");
  if (lab.sample_height && lab.cell_height > 0 && *lab.sample_height >= lab.cell_height)
    t.report("sample_height", fmt::format("{} m is not below cell_height = {} m",
                                          *lab.sample_height, lab.cell_height));
  if (auto v = t.quantity("deposit_ratio")) lab.deposit_ratio = *v;
  lab.compress_dt = t.quantity("compress_dt");
  lab.deposit_friction = t.quantity("deposit_friction");
  lab.wall_friction = t.quantity("wall_friction");
  // Read as the key table declares them (quantities: "4.4 %" works as well as 0.044).
  if (const auto strains = t.quantity_array("psd_strains")) {
    bool ok = true;
    double last = -1;
    for (double v : *strains) {
      ok = ok && v >= 0 && v < 1 && v > last;
      last = v;
    }
    if (ok)
      lab.psd_strains = *strains;
    else
      t.report(
          "psd_strains",
          "expected increasing axial strains in [0, 1), like [0, 0.044, 0.0712, 0.1128, 0.1548]");
  }
}

// test = "brazilian" | "uniaxial" (seed sec. 6.2): a bonded_specimen between two platens.
void read_concrete_test(const TableReader& t, ReadContext& c, const std::string& test) {
  LabConfig& lab = c.scenario.lab;
  lab.test = test == "brazilian" ? LabTest::kBrazilian : LabTest::kUniaxial;
  const BondedSpecimenGenerator* specimen = nullptr;
  for (const auto& g : c.scenario.generators)
    if (const auto* b = std::get_if<BondedSpecimenGenerator>(&g)) {
      specimen = b;
      break;
    }
  if (!specimen)
    c.issues.add(
        t.where(), "lab.test",
        fmt::format(
            "lab test \"{}\" loads a bonded specimen; expected a [[generate]] entry with kind = "
            "\"bonded_specimen\"",
            test));
  else if ((lab.test == LabTest::kBrazilian) != (specimen->shape == SpecimenShape::kDisc))
    c.issues.add(specimen->where, "generate.shape",
                 fmt::format("lab test \"{}\" needs shape = \"{}\"", test,
                             lab.test == LabTest::kBrazilian ? "disc" : "cylinder"));
  if (auto v = t.string("platen_material")) {
    c.materials.check(t, "platen_material", *v);
    lab.platen_material = *v;
  }
  if (auto v = t.quantity("platen_velocity")) lab.platen_velocity = *v;
  if (auto v = t.boolean("bottom_fixed")) lab.bottom_fixed = *v;
  if (auto v = t.quantity("force_drop")) lab.force_drop = *v;
  lab.post_peak_displacement = t.quantity("post_peak_displacement");
  lab.max_displacement = t.quantity("max_displacement");
  lab.wall_friction = t.quantity("wall_friction");
  if (auto v = t.integer("settle_steps"))
    lab.settle_steps = static_cast<int>(std::min<std::int64_t>(*v, 1'000'000'000));
}

void read_lab(const TableReader& root, ReadContext& c) {
  auto t = root.subtable("lab");
  if (!t) return;
  LabConfig& lab = c.scenario.lab;
  lab.where = t->where();
  const auto test = t->choice("test");
  if (!test) return;
  t->set_kind(*test);
  if (*test == "oedometer") return read_oedometer(*t, c);
  if (*test == "brazilian" || *test == "uniaxial") return read_concrete_test(*t, c, *test);
  lab.test = *test == "shielding" ? LabTest::kShielding : LabTest::kSingleGrainCrush;
  const bool has_grain =
      std::any_of(c.scenario.generators.begin(), c.scenario.generators.end(),
                  [](const auto& g) { return std::holds_alternative<HcpClusterGenerator>(g); });
  if (!has_grain)
    c.issues.add(
        t->where(), "lab.test",
        fmt::format("lab test \"{}\" crushes a grain; expected a [[generate]] entry with kind = "
                    "\"hcp_cluster\"",
                    *test));
  if (auto v = t->string("platen_material")) {
    c.materials.check(*t, "platen_material", *v);
    lab.platen_material = *v;
  }
  if (auto v = t->quantity("platen_velocity")) lab.platen_velocity = *v;
  if (auto v = t->boolean("bottom_fixed")) lab.bottom_fixed = *v;
  if (auto v = t->quantity("force_drop")) lab.force_drop = *v;
  if (auto v = t->quantity("split_fraction")) lab.split_fraction = *v;
  lab.post_peak_displacement = t->quantity("post_peak_displacement");
  lab.max_displacement = t->quantity("max_displacement");
  if (auto v = t->quantity("kappa")) lab.kappa = *v;
  if (auto v = t->integer("settle_steps"))
    lab.settle_steps = static_cast<int>(std::min<std::int64_t>(*v, 1'000'000'000));
  if (lab.test != LabTest::kShielding) return;
  if (auto v = t->string("shield_layout")) {
    lab.shield_layout = *v;
    if (*v == "random") {
      if (auto n = t->integer("shield_count"))
        lab.shield_count = static_cast<int>(std::min<std::int64_t>(*n, 100000));
      else if (!t->has("shield_count"))
        c.issues.add(t->where(), "lab.shield_count",
                     "shield_layout = \"random\" needs shield_count (the number of walls)");
    } else if (const auto l = parse_layout(*v)) {
      lab.shield_count = l->first * l->second;
      lab.shield_n1 = l->first;
      lab.shield_n2 = l->second;
      if (l->second % 2 == 0 || l->second > 7)
        t->report("shield_layout",
                  fmt::format("\"{}\": N2 = {} circles of latitude; expected 1, 3, 5 or 7 "
                              "(seed table 3.2: 0, +-15, +-30, +-45 deg)",
                              *v, l->second));
    } else {
      t->report(
          "shield_layout",
          fmt::format("\"{}\"; expected \"N1xN2\" (e.g. \"10x3\", seed table 3.2) or \"random\"",
                      *v));
    }
    if (t->has("shield_count") && *v != "random")
      t->report("shield_count",
                "shield_count is for random layouts; a symmetric layout has N1 x N2 walls");
  }
  if (auto v = t->quantity("shield_radius")) lab.shield_radius = *v;
  if (auto v = t->string("shield_material")) {
    c.materials.check(*t, "shield_material", *v);
    lab.shield_material = *v;
  }
  lab.shield_velocity = t->quantity("shield_velocity");
  lab.shield_max_travel = t->quantity("shield_max_travel");
}

}  // namespace fragdem::io
