// [[bond_type]] and [[bond]]: parallel-bond properties and explicit bonds.
#include <fmt/format.h>

#include "fragdem/io/scenario_sections.hpp"

namespace fragdem::io {

void read_bond_types(const TableReader& root, ReadContext& c) {
  for (const auto& r : entries(root, "bond_type")) {
    BondTypeConfig b;
    b.where = r.where();
    if (auto v = r.string("name")) {
      c.bond_types.add(r, "name", *v);
      b.name = *v;
    }
    (void)r.choice("model");
    if (auto v = r.quantity("radius_multiplier")) b.radius_multiplier = *v;
    b.kn = r.quantity("normal_stiffness");
    b.ks = r.quantity("shear_stiffness");
    b.young = r.quantity("young");
    b.shear_modulus = r.quantity("shear_modulus");
    if (b.kn && b.young)
      r.report("young", "both normal_stiffness and young given; expected one way of setting the bond stiffness");
    else if (!b.kn && !b.young)
      c.issues.add(r.where(), r.path(),
                   "no bond stiffness; expected normal_stiffness (e.g. \"1.6e13 N/m^3\") or young "
                   "(kn = E / (R_a + R_b))");
    if (b.ks && b.young)
      r.report("shear_stiffness", "shear_stiffness goes with normal_stiffness; with young give shear_modulus");
    if (b.shear_modulus && !b.young)
      r.report("shear_modulus", "shear_modulus goes with young; with normal_stiffness give shear_stiffness");
    if (auto v = r.quantity("tensile_strength")) b.tensile_strength = *v;
    b.shear_strength = r.quantity("shear_strength");
    if (auto v = r.choice("strength_distribution")) {
      if (*v == "normal") b.distribution = StrengthDistribution::kNormal;
      if (*v == "weibull") b.distribution = StrengthDistribution::kWeibull;
    }
    if (auto v = r.quantity("strength_cv")) b.strength_cv = *v;
    if (auto v = r.quantity("weibull_modulus")) b.weibull_modulus = *v;
    if (b.distribution == StrengthDistribution::kWeibull && b.weibull_modulus <= 0)
      c.issues.add(r.where(), r.path(),
                   "strength_distribution = \"weibull\" needs weibull_modulus (the shape m, e.g. 5)");
    if (b.distribution == StrengthDistribution::kNormal && !r.has("strength_cv"))
      c.issues.add(r.where(), r.path(),
                   "strength_distribution = \"normal\" needs strength_cv (standard deviation / mean, e.g. 0.1)");
    c.scenario.bond_types.push_back(std::move(b));
  }
}

void read_explicit_bonds(const TableReader& root, ReadContext& c) {
  const auto count = static_cast<std::int64_t>(c.scenario.particles.size());
  for (const auto& r : entries(root, "bond")) {
    BondConfig b;
    b.where = r.where();
    if (auto v = r.string("type")) {
      c.bond_types.check(r, "type", *v);
      b.type = *v;
    }
    const auto ids = r.integer_array("particles");
    if (!ids) {
      if (!r.has("particles"))
        c.issues.add(r.where(), r.key_path("particles"),
                     "missing required key `particles`; expected two particle indices, e.g. [0, 1]");
      continue;
    }
    if (ids->size() != 2) {
      r.report("particles", fmt::format("{} indices given; expected exactly two, e.g. [0, 1]", ids->size()));
      continue;
    }
    if ((*ids)[0] == (*ids)[1]) {
      r.report("particles", "a bond needs two different particles");
      continue;
    }
    bool ok = true;
    for (auto id : *ids)
      if (id >= count) {
        r.report("particles", fmt::format("particle {} does not exist; explicit bonds join [[particle]] "
                                          "entries 0 to {}", id, count - 1));
        ok = false;
      }
    if (!ok) continue;
    b.a = static_cast<int>((*ids)[0]);
    b.b = static_cast<int>((*ids)[1]);
    c.scenario.bonds.push_back(std::move(b));
  }
}

}  // namespace fragdem::io
