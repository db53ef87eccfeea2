// [[bond_type]] and [[bond]]: parallel-bond properties and explicit bonds.
#include <fmt/format.h>

#include "fragdem/io/scenario_sections.hpp"

namespace fragdem::io {

namespace {

void check_parallel_keys(const TableReader& r, const BondTypeConfig& b, ReadContext& c) {
  if (b.kn && b.young)
    r.report(
        "young",
        "both normal_stiffness and young given; expected one way of setting the bond stiffness");
  else if (!b.kn && !b.young)
    c.issues.add(r.where(), r.path(),
                 "no bond stiffness; expected normal_stiffness (e.g. \"1.6e13 N/m^3\") or young "
                 "(kn = E / (R_a + R_b))");
  if (b.ks && b.young)
    r.report("shear_stiffness",
             "shear_stiffness goes with normal_stiffness; with young give shear_modulus");
  if (b.shear_modulus && !b.young)
    r.report("shear_modulus",
             "shear_modulus goes with young; with normal_stiffness give shear_stiffness");
  for (const char* key : {"strength_ratio", "stiffness_ratio", "fracture_energy",
                          "ultimate_opening", "shear_softening", "contact_shear"})
    if (r.has(key)) r.report(key, "applies to model = \"softening\" only");
}

// Softening contact bond (seed sec. 6.3.1): k_nl from young, k_sl = k_nl / stiffness_ratio,
// tau from shear_strength or strength_ratio, and the softening branch from G_f or u_f.
void read_softening_keys(const TableReader& r, BondTypeConfig& b, ReadContext& c) {
  for (const char* key :
       {"normal_stiffness", "shear_stiffness", "shear_modulus", "radius_multiplier"})
    if (r.has(key))
      r.report(key,
               "does not apply to model = \"softening\" (k_nl = 2 E (R_a + R_b) from young, k_sl = "
               "k_nl / "
               "stiffness_ratio, A0 = pi (R_a + R_b)^2 / 4)");
  if (!b.young && !r.has("young"))
    c.issues.add(r.where(), r.key_path("young"),
                 "model = \"softening\" needs `young` (k_nl = 2 E (R_a + R_b), seed eq. 6.6), e.g. "
                 "young = \"36.8 GPa\"");
  if (auto v = r.quantity("stiffness_ratio")) b.stiffness_ratio = *v;
  b.strength_ratio = r.quantity("strength_ratio");
  if (b.strength_ratio && r.has("shear_strength"))
    r.report("strength_ratio", "give shear_strength or strength_ratio, not both");
  b.fracture_energy = r.quantity("fracture_energy");
  b.ultimate_opening = r.quantity("ultimate_opening");
  if (auto v = r.choice("shear_softening")) {
    if (*v == "energy") b.shear_softening = ShearSoftening::kEnergy;
    if (*v == "brittle") b.shear_softening = ShearSoftening::kBrittle;
  }
  if (auto v = r.choice("contact_shear")) b.contact_shear = *v == "parallel";
  if (r.has("fracture_energy") && r.has("ultimate_opening"))
    r.report("ultimate_opening", "give fracture_energy or ultimate_opening, not both");
  else if (!r.has("fracture_energy") && !r.has("ultimate_opening"))
    c.issues.add(r.where(), r.key_path("fracture_energy"),
                 "model = \"softening\" needs fracture_energy (G_f, e.g. \"80 N/m\") or "
                 "ultimate_opening (u_f)");
}

}  // namespace

void read_bond_types(const TableReader& root, ReadContext& c) {
  for (const auto& r : entries(root, "bond_type")) {
    BondTypeConfig b;
    b.where = r.where();
    if (auto v = r.string("name")) {
      c.bond_types.add(r, "name", *v);
      b.name = *v;
    }
    if (auto v = r.choice("model"); v && *v == "softening") b.model = world::BondModel::kSoftening;
    if (auto v = r.quantity("radius_multiplier")) b.radius_multiplier = *v;
    b.kn = r.quantity("normal_stiffness");
    b.ks = r.quantity("shear_stiffness");
    b.young = r.quantity("young");
    b.shear_modulus = r.quantity("shear_modulus");
    if (b.model == world::BondModel::kSoftening)
      read_softening_keys(r, b, c);
    else
      check_parallel_keys(r, b, c);
    if (auto v = r.quantity("tensile_strength")) b.tensile_strength = *v;
    b.shear_strength = r.quantity("shear_strength");
    if (auto v = r.choice("strength_distribution")) {
      if (*v == "normal") b.distribution = StrengthDistribution::kNormal;
      if (*v == "weibull") b.distribution = StrengthDistribution::kWeibull;
    }
    if (auto v = r.quantity("strength_cv")) b.strength_cv = *v;
    if (auto v = r.quantity("weibull_modulus")) b.weibull_modulus = *v;
    if (b.distribution == StrengthDistribution::kWeibull && b.weibull_modulus <= 0)
      c.issues.add(
          r.where(), r.path(),
          "strength_distribution = \"weibull\" needs weibull_modulus (the shape m, e.g. 5)");
    if (b.distribution == StrengthDistribution::kNormal && !r.has("strength_cv"))
      c.issues.add(r.where(), r.path(),
                   "strength_distribution = \"normal\" needs strength_cv (standard deviation / "
                   "mean, e.g. 0.1)");
    if (!c.scenario.bond_types.empty() && c.scenario.bond_types.front().model != b.model)
      r.report(
          "model",
          "every [[bond_type]] of a scenario must have the same model (the bond pass is chosen "
          "once); the first one is \"" +
              std::string(b.model == world::BondModel::kSoftening ? "parallel" : "softening") +
              "\"");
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
        c.issues.add(
            r.where(), r.key_path("particles"),
            "missing required key `particles`; expected two particle indices, e.g. [0, 1]");
      continue;
    }
    if (ids->size() != 2) {
      r.report("particles",
               fmt::format("{} indices given; expected exactly two, e.g. [0, 1]", ids->size()));
      continue;
    }
    if ((*ids)[0] == (*ids)[1]) {
      r.report("particles", "a bond needs two different particles");
      continue;
    }
    bool ok = true;
    for (auto id : *ids)
      if (id >= count) {
        r.report("particles",
                 fmt::format("particle {} does not exist; explicit bonds join [[particle]] "
                             "entries 0 to {}",
                             id, count - 1));
        ok = false;
      }
    if (!ok) continue;
    b.a = static_cast<int>((*ids)[0]);
    b.b = static_cast<int>((*ids)[1]);
    c.scenario.bonds.push_back(std::move(b));
  }
}

}  // namespace fragdem::io
