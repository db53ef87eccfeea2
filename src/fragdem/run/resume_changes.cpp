#include "fragdem/run/resume_changes.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <regex>
#include <sstream>

#include "fragdem/contact/contact_model.hpp"
#include "fragdem/core/error.hpp"
#include "fragdem/io/scenario_overrides.hpp"

namespace fragdem::run {

namespace {

std::string trim(std::string s) {
  const auto first = s.find_first_not_of(" \t");
  const auto last = s.find_last_not_of(" \t");
  return first == std::string::npos ? "" : s.substr(first, last - first + 1);
}

std::pair<std::string, std::string> split_override(const std::string& o) {
  const auto eq = o.find('=');
  if (eq == std::string::npos) return {trim(o), ""};
  return {trim(o.substr(0, eq)), trim(o.substr(eq + 1))};
}

// "stage[2].until.steps" -> "stage[].until.steps"
std::string pattern_of(const std::string& key) {
  return std::regex_replace(key, std::regex(R"(\[[0-9]+\])"), "[]");
}

// The material parameter a key names ("material[2].friction", "material.sand.friction") when
// it may change during a run; nullptr otherwise.
const Param<world::Material>* settable_material_param(const std::string& key) {
  std::smatch m;
  if (!std::regex_match(key, m, std::regex(R"(material(\[[0-9]+\]|\.[^.\[\]]+)\.([a-z_]+))")))
    return nullptr;
  const auto* p = find_param(contact::material_params(), m[2].str());
  return p && p->settable ? p : nullptr;
}

bool resumable(const std::string& key) {
  if (settable_material_param(key)) return true;
  const std::string p = pattern_of(key);
  for (const auto& k : resumable_keys()) {
    if (k.ends_with(".*") ? p.starts_with(k.substr(0, k.size() - 1)) : p == k) return true;
  }
  return false;
}

// The value `key` has in the scenario text, as TOML writes it; "default" when it is absent.
std::string value_in_text(const std::string& text, const std::string& key) {
  try {
    const toml::table t = toml::parse(text);
    std::string path = key;
    // material.<name>.field: the array entry of that name, as --set finds it.
    std::smatch m;
    if (std::regex_match(key, m, std::regex(R"(material\.([^.\[\]]+)\.(.+))")))
      if (const auto* list = t["material"].as_array())
        for (std::size_t k = 0; k < list->size(); ++k)
          if (const auto* entry = list->get(k)->as_table();
              entry && (*entry)["name"].value<std::string>() == m[1].str())
            path = "material[" + std::to_string(k) + "]." + m[2].str();
    const auto node = t.at_path(path);
    if (!node) return "default";
    if (const auto* str = node.as_string()) return str->get();
    // As the user wrote it ("0.4", not the double's 17 digits): the node's source text.
    const auto& src = node.node()->source();
    if (src.begin.line == src.end.line && src.end.column > src.begin.column) {
      std::istringstream lines(text);
      std::string line;
      for (toml::source_index k = 0; k < src.begin.line && std::getline(lines, line); ++k) {
      }
      if (src.end.column - 1 <= line.size())
        return line.substr(src.begin.column - 1, src.end.column - src.begin.column);
    }
    std::ostringstream out;
    out << node;
    return out.str();
  } catch (const std::exception&) {
    return "default";
  }
}

// The scenario material a settable parameter's change names, by index or by name; -1 if none.
int material_index_of(const std::string& key, const io::Scenario& scenario) {
  if (!settable_material_param(key)) return -1;
  std::smatch m;
  if (std::regex_match(key, m, std::regex(R"(material\[([0-9]+)\]\..+)"))) return std::stoi(m[1]);
  if (std::regex_match(key, m, std::regex(R"(material\.([^.\[\]]+)\..+)")))
    for (std::size_t k = 0; k < scenario.materials.size(); ++k)
      if (scenario.materials[k].name == m[1].str()) return static_cast<int>(k);
  return -1;
}

}  // namespace

const std::vector<std::string>& resumable_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k = {"output.*", "run.max_wall_time", "run.max_steps", "run.name",
                                  "stage[].until.*"};
    for (const auto& p : contact::material_params())
      if (p.settable) k.push_back(fmt::format("material[].{}", p.key));
    for (const char* lab : {"lab.force_drop", "lab.split_fraction", "lab.post_peak_displacement",
                            "lab.max_displacement", "lab.axial_strain", "lab.psd_strains"})
      k.emplace_back(lab);
    return k;
  }();
  return keys;
}

ResumeChanges plan_resume_changes(const std::string& scenario_text,
                                  const std::vector<std::string>& earlier,
                                  const std::vector<std::string>& added) {
  ResumeChanges r;
  r.all_overrides = earlier;
  std::vector<ScenarioIssue> issues;
  std::string allowed;
  for (const auto& k : resumable_keys()) allowed += (allowed.empty() ? "" : ", ") + k;
  for (std::size_t i = 0; i < added.size(); ++i) {
    const auto [key, value] = split_override(added[i]);
    if (!resumable(key)) {
      ScenarioIssue issue;
      issue.where.file = io::kCommandLine;
      issue.where.line = static_cast<int>(i) + 1;
      issue.where.column = 1;
      issue.key_path = key;
      issue.message = fmt::format(
          "cannot change on resume: the checkpoint holds the state this key sets up, and would "
          "override it; keys that may change: {}",
          allowed);
      issues.push_back(std::move(issue));
      continue;
    }
    std::string old = value_in_text(scenario_text, key);
    for (const auto& e : r.all_overrides)
      if (const auto [k, v] = split_override(e); k == key) old = v;
    r.changes.push_back({key, old, value});
    r.all_overrides.push_back(added[i]);
  }
  if (!issues.empty()) throw ScenarioError(std::move(issues));
  return r;
}

void apply_resume_changes(const ResumeChanges& changes, const io::Scenario& scenario,
                          world::World& world, engine::Engine& engine, CheckpointMeta& meta) {
  bool materials = false;
  for (const auto& c : changes.changes) {
    const int k = material_index_of(c.key, scenario);
    if (k >= 0 && static_cast<std::size_t>(k) < scenario.materials.size()) {
      const auto& m = scenario.materials[static_cast<std::size_t>(k)];
      auto& target = world.materials[static_cast<std::size_t>(world.material_index(m.name))];
      // Only the changed field: others may have been set by a stage since the start.
      const auto* p = settable_material_param(c.key);
      target.*p->field = m.*p->field;
      materials = true;
    }
    meta.changes.push_back(
        {{"step", world.step}, {"key", c.key}, {"old", c.old_value}, {"new", c.new_value}});
  }
  if (materials) engine.refresh_materials();
  meta.overrides = changes.all_overrides;
}

}  // namespace fragdem::run
