#include "fragdem/run/breakage_model_config.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "fragdem/core/error.hpp"
#include "fragdem/core/units.hpp"
#include "fragdem/io/near_miss.hpp"
#include "fragdem/io/scenario_overrides.hpp"
#include "fragdem/io/table_reader.hpp"
#include "fragdem/io/toml_precheck.hpp"

namespace fragdem::run {
namespace {

using io::IssueCollector;
namespace dim = dimension;
constexpr std::string_view kTable = "breakage_mechanics";

// The model parameters: key, dimension, field.  Their ranges live in theory::validate.
struct ParameterKey {
  const char* name;
  Dimension dimension;
  double theory::BreakageParameters::*field;
};
constexpr ParameterKey kParameters[] = {
    {"reference_pressure", dim::kPressure, &theory::BreakageParameters::reference_pressure},
    {"bulk_stiffness", dim::kDimensionless, &theory::BreakageParameters::bulk_stiffness},
    {"shear_stiffness", dim::kDimensionless, &theory::BreakageParameters::shear_stiffness},
    {"stiffness_exponent", dim::kDimensionless, &theory::BreakageParameters::stiffness_exponent},
    {"grading_index", dim::kDimensionless, &theory::BreakageParameters::grading_index},
    {"critical_breakage_energy", dim::kPressure,
     &theory::BreakageParameters::critical_breakage_energy},
    {"critical_state_ratio", dim::kDimensionless,
     &theory::BreakageParameters::critical_state_ratio},
    {"initial_pressure", dim::kPressure, &theory::BreakageParameters::initial_pressure},
};

const std::vector<std::string>& key_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& p : kParameters) n.emplace_back(p.name);
    for (const char* k : {"path", "coupling", "omega", "final_volumetric_strain", "final_pressure",
                          "final_axial_strain", "increments"})
      n.emplace_back(k);
    return n;
  }();
  return names;
}

std::string unknown_key(const std::string& key) {
  const std::string hint = io::did_you_mean(key, key_names());
  if (!hint.empty()) return fmt::format("unknown key `{}`{}", key, hint);
  std::string all;
  for (const auto& k : key_names()) all += (all.empty() ? "" : ", ") + k;
  return fmt::format("unknown key `{}`; expected one of: {}", key, all);
}

class Reader {
 public:
  Reader(IssueCollector& issues, const toml::table& table) : issues_(issues), table_(table) {}

  [[nodiscard]] const toml::node* find(std::string_view key) const { return table_.get(key); }
  [[nodiscard]] SourcePosition where(std::string_view key) const {
    const auto* n = find(key);
    return n ? issues_.position(*n) : issues_.position(table_);
  }
  void report(std::string_view key, std::string message) const {
    issues_.add(where(key), fmt::format("{}.{}", kTable, key), std::move(message));
  }
  void require(std::string_view key, std::string_view what) const {
    if (!find(key)) report(key, fmt::format("missing required key; expected {}", what));
  }

  // A number in SI, or a "VALUE UNIT" string of the expected dimension.
  [[nodiscard]] std::optional<double> quantity(std::string_view key, Dimension d) const {
    const auto* n = find(key);
    if (!n) return std::nullopt;
    if (const auto* i = n->as_integer()) return static_cast<double>(i->get());
    if (const auto* f = n->as_floating_point()) return f->get();
    if (const auto* s = n->as_string()) {
      const auto v = parse_scalar(s->get(), d);
      if (v) return v.value();
      report(key, v.error());
      return std::nullopt;
    }
    report(key, fmt::format("expected {}, got {}", expectation(d), io::describe_node(*n)));
    return std::nullopt;
  }

  [[nodiscard]] std::optional<std::string> choice(std::string_view key,
                                                  const std::vector<std::string>& allowed) const {
    const auto* n = find(key);
    if (!n) return std::nullopt;
    const auto* s = n->as_string();
    if (s && std::find(allowed.begin(), allowed.end(), s->get()) != allowed.end()) return s->get();
    report(key, fmt::format("expected \"{}\" or \"{}\", got {}{}", allowed[0], allowed[1],
                            io::describe_node(*n), s ? io::did_you_mean(s->get(), allowed) : ""));
    return std::nullopt;
  }

  [[nodiscard]] std::optional<std::int64_t> integer(std::string_view key) const {
    const auto* n = find(key);
    if (!n) return std::nullopt;
    if (const auto* i = n->as_integer()) return i->get();
    report(key, fmt::format("expected an integer, got {}", io::describe_node(*n)));
    return std::nullopt;
  }

  void not_for(std::string_view key, std::string_view why) const {
    if (find(key)) report(key, fmt::format("does not apply here; {}", why));
  }

 private:
  IssueCollector& issues_;
  const toml::table& table_;
};

// `--set breakage_mechanics.KEY=VALUE` or `--set KEY=VALUE`; VALUE as TOML, else a string.
void apply_breakage_overrides(toml::table& document, const std::vector<std::string>& overrides,
                              IssueCollector& issues) {
  for (std::size_t i = 0; i < overrides.size(); ++i) {
    const std::string& text = overrides[i];
    const SourcePosition at{io::kCommandLine, static_cast<int>(i) + 1, 1};
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0) {
      issues.add(at, text, "expected `key=value`, e.g. `breakage_mechanics.omega=\"60 deg\"`");
      continue;
    }
    std::string key = text.substr(0, eq);
    std::string prefix(kTable);  // appended: GCC 12 reports a false -Warray-bounds on `+`
    prefix += '.';
    if (key.starts_with(prefix)) key = key.substr(prefix.size());
    if (std::find(key_names().begin(), key_names().end(), key) == key_names().end()) {
      issues.add(at, text.substr(0, eq), unknown_key(key));
      continue;
    }
    const std::string value = text.substr(eq + 1);
    toml::table parsed;
    try {
      parsed = toml::parse("x = " + value);
    } catch (const toml::parse_error&) {
      parsed.insert_or_assign("x", value);
    }
    if (!document.contains(kTable)) document.insert(kTable, toml::table{});
    auto* table = document.get_as<toml::table>(kTable);
    if (!table) continue;  // reported as a wrong type below
    auto [it, inserted] = table->insert_or_assign(key, std::move(*parsed.get("x")));
    (void)inserted;
    issues.place(&it->second,
                 {io::kCommandLine, static_cast<int>(i) + 1, static_cast<int>(eq) + 2});
  }
}

// theory::validate names the parameter first: "breakage mechanics: NAME (SYMBOL) = ...".
std::string named_key(const std::string& message) {
  const std::string lead = "breakage mechanics: ";
  if (!message.starts_with(lead)) return "";
  const auto end = message.find(' ', lead.size());
  return message.substr(lead.size(), end - lead.size());
}

// The message without its "breakage mechanics: " lead: the issue already names the key.
std::string without_lead(const std::string& message) {
  const std::string lead = "breakage mechanics: ";
  return message.starts_with(lead) ? message.substr(lead.size()) : message;
}

void read_parameters(const Reader& r, theory::BreakageParameters& out, bool& ranges_ok) {
  for (const auto& k : kParameters) {
    const auto v = r.quantity(k.name, k.dimension);
    if (!v) continue;
    out.*k.field = *v;
    // Each value alone against the defaults (with a p_0 far below p_cB), so that every bad one
    // is reported; the combination (p_0 below p_cB) is checked once all are read.
    theory::BreakageParameters alone;
    alone.initial_pressure = alone.reference_pressure * 1e-6;
    alone.*k.field = *v;
    if (k.field == &theory::BreakageParameters::initial_pressure) {
      if (!(*v > 0)) {
        r.report(k.name, fmt::format("out of range: expected a pressure > 0, got {} Pa", *v));
        ranges_ok = false;
      }
      continue;
    }
    try {
      theory::validate(alone);
    } catch (const std::invalid_argument& e) {
      r.report(k.name, without_lead(e.what()));
      ranges_ok = false;
    }
  }
}

void read_loading(const Reader& r, BreakageModelConfig& c) {
  r.require("path", "\"isotropic\" or \"oedometric\"");
  r.require("coupling", "\"constant\" (with omega) or \"proportional\" (omega = (pi/2) B)");
  if (auto v = r.choice("path", {"isotropic", "oedometric"})) c.path_name = *v;
  if (auto v = r.choice("coupling", {"constant", "proportional"})) c.coupling_name = *v;
  const bool oedometric = c.path_name == "oedometric";
  c.loading.path = oedometric ? theory::LoadingPath::kOedometric : theory::LoadingPath::kIsotropic;

  if (c.coupling_name == "constant") {
    c.coupling.kind = theory::CouplingKind::kConstant;
    r.require("omega", "an angle from 0 to 90 deg, e.g. \"30 deg\"");
    if (auto w = r.quantity("omega", dim::kAngle)) {
      c.coupling.omega = *w;
      if (!(*w >= 0 && *w <= std::numbers::pi / 2 * (1 + 1e-12)))
        r.report("omega", fmt::format("out of range: expected 0 to 90 deg, got {} deg",
                                      *w * 180 / std::numbers::pi));
      c.coupling.omega = std::min(*w, std::numbers::pi / 2);
    }
  } else {
    c.coupling.kind = theory::CouplingKind::kProportional;
    r.not_for("omega", "coupling = \"proportional\" sets omega = (pi/2) B (seed eq. 5.9)");
  }

  const auto strain = [&](std::string_view key) {
    const auto v = r.quantity(key, dim::kDimensionless);
    if (v && !(*v > 0 && *v < 1))
      r.report(key, fmt::format("out of range: expected a strain 0 < value < 1, got {}", *v));
    return v;
  };
  if (oedometric) {
    r.not_for("final_volumetric_strain", "the oedometric path ends at final_axial_strain");
    r.not_for("final_pressure", "the oedometric path is strain controlled (final_axial_strain)");
    r.require("final_axial_strain", "the final axial strain, e.g. 0.3");
    if (auto v = strain("final_axial_strain")) c.loading.final_strain = *v;
  } else {
    r.not_for("final_axial_strain",
              "the isotropic path ends at final_volumetric_strain or "
              "final_pressure");
    const bool by_strain = r.find("final_volumetric_strain") != nullptr;
    const bool by_pressure = r.find("final_pressure") != nullptr;
    if (by_strain == by_pressure)
      r.report(by_pressure ? "final_pressure" : "final_volumetric_strain",
               "expected exactly one of final_volumetric_strain (strain control) and "
               "final_pressure (pressure control)");
    if (auto v = strain("final_volumetric_strain")) c.loading.final_strain = *v;
    if (auto v = r.quantity("final_pressure", dim::kPressure)) {
      c.loading.control = theory::LoadingControl::kPressure;
      c.loading.final_pressure = *v;
      if (!(*v > c.parameters.initial_pressure))
        r.report("final_pressure",
                 fmt::format("out of range: expected above initial_pressure = {} Pa, got {} Pa",
                             c.parameters.initial_pressure, *v));
    }
  }
  if (auto n = r.integer("increments")) {
    if (*n < 1 || *n > 10'000'000)
      r.report("increments", fmt::format("out of range: expected 1 to 10000000, got {}", *n));
    else
      c.loading.increments = static_cast<int>(*n);
  }
}

}  // namespace

BreakageModelConfig read_breakage_model_string(std::string_view toml_text,
                                               const std::string& file_name,
                                               const std::vector<std::string>& overrides) {
  IssueCollector issues(file_name);
  toml::table document = io::parse_toml_document(toml_text, file_name, issues);
  apply_breakage_overrides(document, overrides, issues);
  for (const auto& [key, node] : document) {
    if (key.str() != kTable)
      issues.add(
          issues.position(node), std::string(key.str()),
          fmt::format("unknown table or key `{}`; expected only a [{}] table", key.str(), kTable));
  }
  const auto* table = document.get_as<toml::table>(kTable);
  if (!table) {
    const auto* n = document.get(kTable);
    issues.add(n ? issues.position(*n) : SourcePosition{file_name, 1, 1}, std::string(kTable),
               n ? fmt::format("expected a table [{}], got {}", kTable, io::describe_node(*n))
                 : fmt::format("missing the [{}] table", kTable));
    throw ScenarioError(issues.take());
  }
  for (const auto& [key, node] : *table) {
    const std::string k(key.str());
    if (std::find(key_names().begin(), key_names().end(), k) == key_names().end())
      issues.add(issues.position(node), fmt::format("{}.{}", kTable, k), unknown_key(k));
  }

  BreakageModelConfig c;
  const Reader r(issues, *table);
  bool ranges_ok = true;
  read_parameters(r, c.parameters, ranges_ok);
  if (ranges_ok) {
    try {
      theory::validate(c.parameters);
    } catch (const std::invalid_argument& e) {
      const std::string key = named_key(e.what());
      r.report(key.empty() ? "initial_pressure" : key, without_lead(e.what()));
    }
  }
  read_loading(r, c);
  if (!issues.empty()) throw ScenarioError(issues.take());
  return c;
}

BreakageModelConfig read_breakage_model_file(const std::string& path,
                                             const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  if (!in || std::filesystem::is_directory(path, ec)) {
    ScenarioIssue issue;
    issue.where.file = path;
    issue.message = "cannot read the file; expected a readable TOML file";
    throw ScenarioError({issue});
  }
  std::ostringstream text;
  text << in.rdbuf();
  return read_breakage_model_string(text.str(), path, overrides);
}

}  // namespace fragdem::run
