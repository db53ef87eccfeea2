#include "fragdem/io/scenario_reader.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "fragdem/io/near_miss.hpp"
#include "fragdem/io/scenario_overrides.hpp"
#include "fragdem/io/scenario_sections.hpp"
#include "fragdem/io/toml_precheck.hpp"
#include "fragdem/io/unknown_keys.hpp"

namespace fragdem::io {
namespace {

std::string position_text(const SourcePosition& p) {
  return fmt::format("{}:{}:{}", p.file, p.line, p.column);
}

}  // namespace

void NameIndex::add(const TableReader& r, std::string_view key, const std::string& name) {
  if (name.empty()) {
    r.report(key, fmt::format("empty {} name; expected a non-empty string", what_));
    return;
  }
  const auto it = std::find(names_.begin(), names_.end(), name);
  if (it != names_.end()) {
    r.report(key, fmt::format(
                      "duplicate {} name \"{}\"; first defined at {}; expected unique names", what_,
                      name, position_text(where_[static_cast<std::size_t>(it - names_.begin())])));
    return;
  }
  names_.push_back(name);
  where_.push_back(r.where(key));
}

bool NameIndex::contains(const std::string& name) const {
  return std::find(names_.begin(), names_.end(), name) != names_.end();
}

std::string NameIndex::unknown_message(const std::string& name) const {
  std::string defined;
  for (std::size_t i = 0; i < names_.size() && i < 20; ++i)
    defined += (defined.empty() ? "" : ", ") + names_[i];
  if (names_.size() > 20) defined += ", ...";
  return fmt::format("no {} named \"{}\"; expected one of the defined {}s: {}{}", what_, name,
                     what_, defined.empty() ? "(none)" : defined, did_you_mean(name, names_));
}

bool NameIndex::check(const TableReader& r, std::string_view key, const std::string& name,
                      const std::string& note) const {
  if (contains(name)) return true;
  r.report(key, unknown_message(name) + note);
  return false;
}

std::vector<TableReader> entries(const TableReader& root, std::string_view key) {
  std::vector<TableReader> out;
  const auto* n = root.value(key);
  if (!n) return out;
  const auto* array = n->as_array();
  if (!array) {
    const std::string hint =
        n->is_table() ? fmt::format("; write [[{}]] instead of [{}]", key, key) : "";
    root.report(key, fmt::format("expected [[{}]] entries (an array of tables), got {}{}", key,
                                 describe_node(*n), hint));
    return out;
  }
  for (std::size_t i = 0; i < array->size(); ++i) {
    const std::string path = fmt::format("{}[{}]", key, i);
    if (const auto* t = (*array)[i].as_table())
      out.emplace_back(root.issues(), *t, path, std::string(key) + "[]");
    else
      root.issues().add(root.issues().position((*array)[i]), path,
                        fmt::format("expected a table, got {}", describe_node((*array)[i])));
  }
  return out;
}

void read_run(const TableReader& root, ReadContext& c) {
  const auto r = root.subtable("run");
  if (!r) return;
  RunConfig& run = c.scenario.run;
  if (auto v = r->string("name")) run.name = *v;
  if (auto v = r->integer("seed")) run.seed = static_cast<std::uint64_t>(*v);
  if (auto v = r->vector("gravity")) run.gravity = *v;
  if (const auto* dt = r->find("dt"); dt && dt->value<std::string>() == "auto") {
    run.dt.reset();
  } else {
    run.dt = r->quantity("dt");
  }
  if (auto v = r->quantity("dt_safety")) run.dt_safety = *v;
  if (auto v = r->integer("threads")) {
    if (*v > 4096)
      r->report("threads", fmt::format("out of range: expected at most 4096 threads, got {}", *v));
    else
      run.threads = static_cast<int>(*v);
  }
  if (auto v = r->boolean("density_scaling")) run.density_scaling = *v;
  if (auto v = r->boolean("exact_dissipation")) run.exact_dissipation = *v;
  if (auto v = r->quantity("max_overlap_ratio")) run.max_overlap_ratio = *v;
  if (auto v = r->quantity("overlap_tolerance")) run.overlap_tolerance = *v;
  if (auto v = r->quantity("max_wall_time")) run.max_wall_time = *v;
  if (auto v = r->integer("max_steps")) run.max_steps = *v;
}

void read_output(const TableReader& root, ReadContext& c) {
  const auto r = root.subtable("output");
  if (!r) return;
  OutputConfig& out = c.scenario.output;
  const auto as_int = [](std::int64_t v) {
    return static_cast<int>(std::min<std::int64_t>(v, std::numeric_limits<int>::max()));
  };
  if (auto v = r->integer("history_every")) out.history_every = as_int(*v);
  if (auto v = r->integer("checkpoint_every")) out.checkpoint_every_steps = as_int(*v);
  if (auto v = r->quantity("checkpoint_interval")) out.checkpoint_interval = *v;
  if (auto v = r->integer("fragments_every")) out.fragments_every_steps = as_int(*v);
  if (const auto* n = r->find("snapshot_every")) {
    const auto* f = n->as_floating_point();
    if (n->is_string()) {
      out.snapshot_every_time = r->quantity("snapshot_every");
    } else if (f && std::trunc(f->get()) != f->get()) {
      r->report("snapshot_every",
                fmt::format("expected an integer number of steps or a time string like "
                            "\"1e-5 s\", got {}",
                            describe_node(*n)));
    } else if (auto v = r->integer("snapshot_every")) {
      out.snapshot_every_steps = as_int(*v);
    }
  }
  const auto probes = r->integer_array("probes");
  if (!probes) return;
  // Generated particles are counted only when the world is built; explicit ones are known now.
  const bool all_explicit = c.scenario.generators.empty() && !root.has("generate");
  const auto count = static_cast<std::int64_t>(c.scenario.particles.size());
  for (std::size_t i = 0; i < probes->size(); ++i) {
    const auto p = (*probes)[i];
    if (all_explicit && p >= count) {
      const auto* node = r->find("probes")->as_array()->get(i);
      c.issues.add(
          c.issues.position(*node), fmt::format("{}[{}]", r->key_path("probes"), i),
          count == 0
              ? fmt::format("probe {} is out of range: the scenario defines no particles", p)
              : fmt::format("probe {} is out of range: expected a particle index from 0 to {}", p,
                            count - 1));
      continue;
    }
    out.probes.push_back(static_cast<int>(p));
  }
}

Scenario read_scenario_string(std::string_view toml_text, const std::string& file_name,
                              const std::vector<std::string>& overrides) {
  IssueCollector issues(file_name);
  Scenario scenario;
  scenario.file = file_name;
  scenario.source_text = std::string(toml_text);
  toml::table document = parse_toml_document(toml_text, file_name, issues);
  apply_overrides(document, overrides, issues);
  report_unknown_keys(document, issues);

  ReadContext c{issues, scenario, std::filesystem::path(file_name).parent_path()};
  const TableReader root(issues, document, "", "");
  // Order matters: later sections check names defined by earlier ones.
  read_run(root, c);
  read_materials(root, c);
  read_interactions(root, c);
  read_bond_types(root, c);
  read_particles(root, c);
  read_generators(root, c);
  read_explicit_bonds(root, c);
  read_walls(root, c);
  read_stages(root, c);
  read_lab(root, c);
  read_breakage(root, c);
  read_output(root, c);
  check_particle_geometry(c);
  if (!issues.empty()) throw ScenarioError(issues.take());
  return scenario;
}

Scenario read_scenario_file(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  if (!in || std::filesystem::is_directory(path, ec)) {
    ScenarioIssue issue;
    issue.where.file = path;
    issue.message = "cannot read the scenario file; expected a readable TOML file";
    throw ScenarioError({issue});
  }
  std::ostringstream text;
  text << in.rdbuf();
  return read_scenario_string(text.str(), path, overrides);
}

}  // namespace fragdem::io
