// [breakage]: replacement breakage of grains (seed ch. 4).  The allowed names are listed in
// scenario_keys.cpp (for the reference page) and must parse in breakage/ (a unit test checks
// both lists agree).
#include <fmt/format.h>

#include "fragdem/io/scenario_sections.hpp"

namespace fragdem::io {

void read_breakage(const TableReader& root, ReadContext& c) {
  auto t = root.subtable("breakage");
  if (!t) return;
  BreakageConfig& b = c.scenario.breakage;
  b.enabled = true;
  b.where = t->where();
  if (auto v = t->choice("criterion")) b.criterion = *v;
  if (auto v = t->choice("strength")) b.strength = *v;
  if (auto v = t->quantity("sigma0")) b.sigma0 = *v;
  if (auto v = t->quantity("weibull_modulus")) b.weibull_modulus = *v;
  b.reference_diameter = t->quantity("reference_diameter");
  if (auto v = t->integer("check_every"))
    b.check_every = static_cast<int>(std::min<std::int64_t>(*v, 1'000'000'000));
  if (auto v = t->quantity("min_diameter")) b.min_diameter = *v;
  if (auto v = t->integer("max_generations"))
    b.max_generations = static_cast<int>(std::min<std::int64_t>(*v, 1000));
  if (auto v = t->choice("plane")) b.plane = *v;
  if (auto v = t->choice("fragments")) b.fragments = *v;
  if (auto v = t->choice("mass")) b.mass = *v;
  if (auto v = t->quantity("surface_energy")) b.surface_energy = *v;
  if (auto v = t->string("fragment_bond")) {
    b.fragment_bond = *v;
    if (!c.bond_types.contains(*v)) t->report("fragment_bond", c.bond_types.unknown_message(*v));
  } else if (b.fragments == "hybrid17") {
    c.issues.add(
        t->where(), "breakage.fragment_bond",
        "fragments = \"hybrid17\" are bonded clusters; expected fragment_bond = the name of a "
        "[[bond_type]] (seed sec. 4.5.1: strengths 3.3 MPa, radius_multiplier 1.25, stiffness from "
        "young and shear_modulus)");
  }
  if (auto v = t->string_array("materials")) {
    for (const auto& m : *v)
      if (!c.materials.contains(m)) t->report("materials", c.materials.unknown_message(m));
    b.materials = *v;
  }
}

}  // namespace fragdem::io
