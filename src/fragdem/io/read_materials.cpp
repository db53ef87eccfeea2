// [[material]] and [[interaction]].
#include <fmt/format.h>

#include <algorithm>

#include "fragdem/contact/contact_model.hpp"
#include "fragdem/io/scenario_sections.hpp"

namespace fragdem::io {

void read_materials(const TableReader& root, ReadContext& c) {
  for (const auto& r : entries(root, "material")) {
    MaterialConfig m;
    m.where = r.where();
    if (auto v = r.string("name")) {
      m.name = *v;
      c.materials.add(r, "name", *v);
    }
    const auto law = r.choice("law");
    if (law) m.law = *law == "linear" ? LawKind::kLinear : LawKind::kHertzMindlin;
    for (const auto& p : contact::material_params())
      if (auto v = r.quantity(std::string(p.key))) m.*p.field = *v;
    // Checked only when the law itself was valid, so one typo gives one message.
    const bool law_ok = law || !r.has("law");
    if (law_ok && m.law == LawKind::kHertzMindlin && !r.has("young") && !r.has("shear_modulus"))
      c.issues.add(r.where(), r.key_path("young"),
                   "law \"hertz-mindlin\" needs `young` or `shear_modulus`; expected a pressure "
                   "(e.g. young = \"48 GPa\")");
    // Linear from moduli (seed eqs. 6.6-6.7): k_n = 4 R E and k_s = 4 R G per ball.
    if (law_ok && m.law == LawKind::kLinear && !r.has("kn") && !r.has("young") &&
        !r.has("shear_modulus"))
      c.issues.add(
          r.where(), r.key_path("kn"),
          "law \"linear\" needs `kn` (e.g. kn = \"1e5 N/m\") or `young` (k_n = 4 R E per ball, "
          "e.g. young = \"36.8 GPa\")");
    if (law_ok && m.law == LawKind::kLinear && r.has("kn") &&
        (r.has("young") || r.has("shear_modulus")))
      r.report(r.has("young") ? "young" : "shear_modulus",
               "law \"linear\" takes its stiffness from `kn`/`ks` or from `young`/`shear_modulus`, "
               "not both");
    if (law_ok && m.law == LawKind::kLinear && r.has("ks") && !r.has("kn") &&
        (r.has("young") || r.has("shear_modulus")))
      r.report("ks", "`ks` goes with `kn`; with `young` give `shear_modulus` or `poisson`");
    c.scenario.materials.push_back(std::move(m));
  }
}

void read_interactions(const TableReader& root, ReadContext& c) {
  std::vector<std::pair<std::array<std::string, 2>, std::string>> seen;  // sorted pair, where
  for (const auto& r : entries(root, "interaction")) {
    InteractionConfig x;
    x.where = r.where();
    if (auto pair = r.string_pair("materials")) {
      x.material_a = (*pair)[0];
      x.material_b = (*pair)[1];
      bool known = c.materials.check(r, "materials", x.material_a);
      known = c.materials.check(r, "materials", x.material_b) && known;
      auto key = *pair;
      std::sort(key.begin(), key.end());
      const auto previous =
          std::find_if(seen.begin(), seen.end(), [&](const auto& s) { return s.first == key; });
      if (previous != seen.end())
        r.report("materials",
                 fmt::format("duplicate interaction for [\"{}\", \"{}\"]; first defined at {}",
                             key[0], key[1], previous->second));
      else if (known)
        seen.emplace_back(
            key, fmt::format("{}:{}:{}", r.where().file, r.where().line, r.where().column));
    }
    x.friction = r.quantity("friction");
    x.restitution = r.quantity("restitution");
    x.kn = r.quantity("kn");
    x.ks = r.quantity("ks");
    x.rolling_friction = r.quantity("rolling_friction");
    x.rolling_damping = r.quantity("rolling_damping");
    c.scenario.interactions.push_back(std::move(x));
  }
}

}  // namespace fragdem::io
