// [[stage]]: a stop rule (`until`) and the values it sets at its start (`set`).
#include <fmt/format.h>

#include <algorithm>

#include "fragdem/io/near_miss.hpp"
#include "fragdem/io/scenario_sections.hpp"

namespace fragdem::io {
namespace {

constexpr std::array<const char*, 7> kStopRules{"time",         "steps",       "wall_displacement",
                                                "axial_strain", "equilibrium", "bonds_broken",
                                                "fragmentation"};

std::string stop_rule_list() {
  std::string s;
  for (const char* r : kStopRules) s += (s.empty() ? "" : ", ") + std::string(r);
  return s;
}

void read_axial_strain(const TableReader& u, ReadContext& c, StopRule& rule) {
  rule.wall = "top";
  rule.base_wall = "bottom";
  const TableReader* walls_from = &u;
  std::optional<TableReader> t;
  if (const auto* n = u.find("axial_strain"); n && n->is_table()) {
    t = u.subtable("axial_strain");
    if (auto v = t->quantity("value")) rule.value = *v;
    if (auto v = t->string("wall")) rule.wall = *v;
    if (auto v = t->string("base_wall")) rule.base_wall = *v;
    walls_from = &*t;
  } else if (auto v = u.quantity("axial_strain")) {
    rule.value = *v;
  }
  const bool explicit_wall = t && t->has("wall");
  const bool explicit_base = t && t->has("base_wall");
  const auto& r = explicit_wall ? *t : u;
  c.walls.check(r, explicit_wall ? "wall" : "axial_strain", rule.wall,
                explicit_wall ? ""
                              : " (the default moving wall; set `wall` in a table "
                                "axial_strain = { value = ..., wall = \"...\" })");
  const auto& rb = explicit_base ? *t : u;
  c.walls.check(rb, explicit_base ? "base_wall" : "axial_strain", rule.base_wall,
                explicit_base ? ""
                              : " (the default base wall; set `base_wall` in a table "
                                "axial_strain = { value = ..., base_wall = \"...\" })");
  if (rule.wall == rule.base_wall)
    walls_from->report(
        explicit_base ? "base_wall" : "wall",
        fmt::format("wall and base_wall are both \"{}\"; expected two different walls", rule.wall));
}

std::optional<StopRule> read_until(const TableReader& stage, ReadContext& c) {
  const auto u = stage.subtable("until");
  if (!u) return std::nullopt;
  std::vector<std::string> given;
  for (const char* rule : kStopRules)
    if (u->has(rule)) given.emplace_back(rule);
  if (given.empty()) {
    // Unknown keys in `until` were reported already; only an empty table needs a message.
    if (u->table().empty())
      c.issues.add(u->where(), u->path(),
                   fmt::format("empty stop rule; expected one of {}, e.g. {{ time = \"2e-4 s\" }}",
                               stop_rule_list()));
    return std::nullopt;
  }
  if (given.size() > 1) {
    c.issues.add(u->where(), u->path(),
                 fmt::format("{} stop rules given ({}, {}); expected exactly one", given.size(),
                             given[0], given[1]));
    return std::nullopt;
  }
  StopRule rule;
  const std::string& kind = given[0];
  if (kind == "time") {
    rule.kind = StopKind::kTime;
    const auto v = u->quantity("time");
    if (!v) return std::nullopt;
    rule.value = *v;
  } else if (kind == "steps") {
    rule.kind = StopKind::kSteps;
    const auto v = u->integer("steps");
    if (!v) return std::nullopt;
    rule.value = static_cast<double>(*v);
  } else if (kind == "wall_displacement") {
    rule.kind = StopKind::kWallDisplacement;
    const auto t = u->subtable("wall_displacement");
    if (!t) return std::nullopt;
    if (auto w = t->string("wall")) {
      rule.wall = *w;
      c.walls.check(*t, "wall", *w);
    }
    if (auto v = t->quantity("value")) {
      rule.value = *v;
      if (*v == 0)
        t->report("value", "zero displacement; expected a non-zero distance, e.g. \"0.5 mm\"");
    }
  } else if (kind == "axial_strain") {
    rule.kind = StopKind::kAxialStrain;
    read_axial_strain(*u, c, rule);
  } else if (kind == "bonds_broken") {
    rule.kind = StopKind::kBondsBroken;
    const auto v = u->integer("bonds_broken");
    if (!v) return std::nullopt;
    rule.value = static_cast<double>(*v);
  } else if (kind == "fragmentation") {
    rule.kind = StopKind::kFragmentation;
    const auto t = u->subtable("fragmentation");
    if (!t) return std::nullopt;
    rule.wall = t->string("wall").value_or("top");
    rule.base_wall = t->string("base_wall").value_or("bottom");
    c.walls.check(*t, "wall", rule.wall);
    c.walls.check(*t, "base_wall", rule.base_wall);
    if (auto v = t->quantity("drop")) rule.drop = *v;
    if (auto v = t->quantity("split")) rule.split = *v;
    if (auto v = t->quantity("then")) rule.then = *v;
    if (auto v = t->quantity("max_displacement")) rule.max_displacement = *v;
  } else {
    rule.kind = StopKind::kEquilibrium;
    const auto v = u->quantity("equilibrium");
    if (!v) return std::nullopt;
    rule.value = *v;
  }
  return rule;
}

// One `set` key pattern: "wall.<name>.velocity" -> collection "wall", suffix ".velocity".
struct SetPattern {
  const KeySpec* spec;
  std::string text;        // as documented
  std::string collection;  // "wall" / "material"; empty for fixed keys
  std::string suffix;
};

const std::vector<SetPattern>& set_patterns() {
  static const auto patterns = [] {
    std::vector<SetPattern> out;
    const std::string prefix = "stage[].set.\"";
    for (const auto& s : scenario_keys()) {
      if (!s.path.starts_with(prefix)) continue;
      SetPattern p{&s, s.path.substr(prefix.size(), s.path.size() - prefix.size() - 1), "", ""};
      if (const auto at = p.text.find(".<name>"); at != std::string::npos) {
        p.collection = p.text.substr(0, at);
        p.suffix = p.text.substr(at + 7);
      }
      out.push_back(std::move(p));
    }
    return out;
  }();
  return patterns;
}

struct SetMatch {
  const SetPattern* pattern = nullptr;
  std::string name;  // the wall or material
};

// Prefers a match whose name exists, so that names containing dots still work.
std::optional<SetMatch> match_set_key(const std::string& key, const ReadContext& c) {
  std::optional<SetMatch> structural;
  for (const auto& p : set_patterns()) {
    if (p.collection.empty()) {
      if (key == p.text) return SetMatch{&p, ""};
      continue;
    }
    const std::string head = p.collection + ".";
    if (key.size() <= head.size() + p.suffix.size() || !key.starts_with(head) ||
        !key.ends_with(p.suffix))
      continue;
    SetMatch m{&p, key.substr(head.size(), key.size() - head.size() - p.suffix.size())};
    const auto& names = p.collection == "wall" ? c.walls : c.materials;
    if (names.contains(m.name)) return m;
    if (!structural) structural = m;
  }
  return structural;
}

std::vector<std::string> set_key_candidates(const ReadContext& c) {
  std::vector<std::string> out;
  for (const auto& p : set_patterns()) {
    if (p.collection.empty()) {
      out.push_back(p.text);
      continue;
    }
    const auto& names = (p.collection == "wall" ? c.walls : c.materials).names();
    for (std::size_t i = 0; i < names.size() && i < 64; ++i)
      out.push_back(fmt::format("{}.{}{}", p.collection, names[i], p.suffix));
  }
  return out;
}

// `set = { wall.top.velocity = ... }` without quotes makes nested tables: flatten them back.
void flatten(const toml::table& t, const std::string& prefix,
             std::vector<std::pair<std::string, const toml::node*>>& out) {
  for (auto&& [k, v] : t) {
    const std::string key =
        prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = v.as_table(); sub && !sub->empty())
      flatten(*sub, key, out);
    else
      out.emplace_back(key, &v);
  }
}

std::optional<SetValue> read_set_value(const SetMatch& m, const toml::node& node,
                                       const std::string& path, ReadContext& c) {
  const KeySpec& spec = *m.pattern->spec;
  if (m.pattern->collection == "wall" && m.pattern->suffix.starts_with(".servo.")) {
    const auto& walls = c.scenario.walls;
    const auto w = std::find_if(walls.begin(), walls.end(),
                                [&](const WallConfig& x) { return x.name == m.name; });
    if (w != walls.end() && !w->servo) {
      c.issues.add(c.issues.position(node), path,
                   fmt::format("wall `{}` has no servo; expected one defined in its [[wall]] "
                               "(servo = {{ target_force = ..., gain = ..., max_velocity = ... }})",
                               m.name));
      return std::nullopt;
    }
  }
  switch (spec.type) {
    case ValueType::kVector:
      if (auto v = read_vector(node, spec, c.issues, path)) return SetValue{*v};
      return std::nullopt;
    case ValueType::kQuantity:
      if (auto v = read_quantity(node, spec, c.issues, path)) return SetValue{*v};
      return std::nullopt;
    default:  // kFalse
      if (const auto* b = node.as_boolean(); b && !b->get()) return SetValue{false};
      c.issues.add(
          c.issues.position(node), path,
          fmt::format("expected false (disable the servo), got {}; to change the target set "
                      "`wall.{}.servo.target_force` or `.target_stress`",
                      describe_node(node), m.name));
      return std::nullopt;
  }
}

void read_set(const TableReader& stage, ReadContext& c, StageConfig& out) {
  const auto* n = stage.find("set");
  if (!n) return;
  const auto* t = n->as_table();
  if (!t) {
    stage.report(
        "set",
        fmt::format("expected a table, e.g. {{ \"run.gravity\" = \"0 0 -9.81 m/s^2\" }}, got {}",
                    describe_node(*n)));
    return;
  }
  std::vector<std::pair<std::string, const toml::node*>> items;
  flatten(*t, "", items);
  for (const auto& [key, node] : items) {
    const std::string path = fmt::format("{}.\"{}\"", stage.key_path("set"), key);
    const auto match = match_set_key(key, c);
    if (!match) {
      std::string msg = fmt::format("unknown `set` key \"{}\"", key);
      const std::string hint = did_you_mean(key, set_key_candidates(c));
      if (!hint.empty()) {
        msg += hint;
      } else {
        msg += "; expected one of:";
        for (const auto& p : set_patterns()) msg += " " + p.text;
      }
      c.issues.add(c.issues.position(*node), path, msg);
      continue;
    }
    const auto& names = match->pattern->collection == "wall" ? c.walls : c.materials;
    if (!match->pattern->collection.empty() && !names.contains(match->name)) {
      c.issues.add(c.issues.position(*node), path, names.unknown_message(match->name));
      continue;
    }
    if (auto v = read_set_value(*match, *node, path, c))
      out.set.push_back({key, *v, c.issues.position(*node)});
  }
}

}  // namespace

void read_stages(const TableReader& root, ReadContext& c) {
  const auto stages = entries(root, "stage");
  if (const auto* n = root.find("stage"); n && n->is_array() && n->as_array()->empty())
    root.report("stage", "no stages; expected at least one [[stage]] with an `until` rule");
  else if (!root.find("stage") && !root.find("lab"))
    c.issues.add(
        root.where(), "stage",
        "missing required key `stage`; expected at least one [[stage]] with an `until` rule "
        "(or a [lab] preset, which adds its own stages)");
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const auto& r = stages[i];
    StageConfig s;
    s.where = r.where();
    s.name = fmt::format("stage-{}", i + 1);
    if (auto v = r.string("name")) s.name = *v;
    c.stages.add(r, "name", s.name);
    if (auto rule = read_until(r, c)) s.until = *rule;
    read_set(r, c, s);
    c.scenario.stages.push_back(std::move(s));
  }
}

}  // namespace fragdem::io
