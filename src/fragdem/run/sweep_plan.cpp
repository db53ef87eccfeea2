#include "fragdem/run/sweep_plan.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "fragdem/core/digest.hpp"
#include "fragdem/core/units.hpp"
#include "fragdem/io/table_reader.hpp"
#include "fragdem/io/toml_precheck.hpp"
#include "fragdem/io/unknown_keys.hpp"

namespace fragdem::run {
namespace {

constexpr const char* kSeedKey = "run.seed";
constexpr double kMaxRuns = 100000;

std::string parameter_path(const std::string& key) {
  return fmt::format("sweep.parameters.\"{}\"", key);
}

std::string toml_string(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
          out += fmt::format("\\u{:04x}", static_cast<unsigned>(c));
        else
          out += c;
    }
  }
  return out + "\"";
}

// Shortest text that reads back as the same double; valid TOML ("inf", "nan", "1e-05").
std::string float_text(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{}", v);
}

// One element of a value list, or nullopt after reporting.
std::optional<SweepValue> list_value(const toml::node& n, io::IssueCollector& issues,
                                     const std::string& path) {
  if (const auto* i = n.as_integer())
    return SweepValue{std::to_string(i->get()), std::to_string(i->get())};
  if (const auto* f = n.as_floating_point()) {
    if (!std::isfinite(f->get())) {
      issues.add(issues.position(n), path,
                 fmt::format("expected a finite number, got {}", io::describe_node(n)));
      return std::nullopt;
    }
    const std::string t = float_text(f->get());
    return SweepValue{t, t};
  }
  if (const auto* b = n.as_boolean()) {
    const std::string t = b->get() ? "true" : "false";
    return SweepValue{t, t};
  }
  if (const auto* s = n.as_string()) return SweepValue{toml_string(s->get()), s->get()};
  if (const auto* a = n.as_array()) {
    std::string t = "[";
    for (std::size_t i = 0; i < a->size(); ++i) {
      const auto& e = (*a)[i];
      if (!e.is_number() || !std::isfinite(e.value<double>().value_or(0))) {
        issues.add(
            issues.position(e), fmt::format("{}[{}]", path, i),
            fmt::format("expected a finite number (a vector value is an array of numbers), got {}",
                        io::describe_node(e)));
        return std::nullopt;
      }
      t += (i ? ", " : "") + (e.is_integer() ? std::to_string(e.as_integer()->get())
                                             : float_text(e.as_floating_point()->get()));
    }
    t += "]";
    return SweepValue{t, t};
  }
  issues.add(issues.position(n), path,
             fmt::format("expected a number, a string such as \"0.2 mm\", a boolean or an array of "
                         "numbers, got {}",
                         io::describe_node(n)));
  return std::nullopt;
}

// "0.1 mm" -> {0.1, "mm"}; nullopt when the text does not start with a number.
std::optional<std::pair<double, std::string>> split_quantity(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc()) return std::nullopt;
  std::string unit(end, s.data() + s.size());
  const auto first = unit.find_first_not_of(' ');
  const auto last = unit.find_last_not_of(' ');
  unit = first == std::string::npos ? "" : unit.substr(first, last - first + 1);
  return std::make_pair(v, unit);
}

// A range table { from, to, count, scale } expanded into values.
std::vector<SweepValue> range_values(const toml::table& t, io::IssueCollector& issues,
                                     const std::string& path) {
  bool ok = true;
  for (auto&& [k, v] : t) {
    const std::string key(k.str());
    if (key != "from" && key != "to" && key != "count" && key != "scale") {
      issues.add(issues.position(k.source()), path + "." + key,
                 fmt::format("unknown key `{}` in a range; expected from, to, count and optionally "
                             "scale = \"linear\" | \"log\"",
                             key));
      ok = false;
    }
  }
  const auto required = [&](const char* key) -> const toml::node* {
    const toml::node* n = t.get(key);
    if (!n) {
      issues.add(
          issues.position(t), path + "." + key,
          fmt::format("missing; a range needs from, to and count, e.g. {{ from = \"0.1 mm\", "
                      "to = \"0.4 mm\", count = 4 }}"));
      ok = false;
    }
    return n;
  };
  const toml::node* from = required("from");
  const toml::node* to = required("to");
  const toml::node* count_node = required("count");
  bool log = false;
  if (const toml::node* s = t.get("scale")) {
    const auto v = s->value<std::string>();
    if (v == "log") {
      log = true;
    } else if (v != "linear") {
      issues.add(issues.position(*s), path + ".scale",
                 fmt::format("expected \"linear\" or \"log\", got {}", io::describe_node(*s)));
      ok = false;
    }
  }
  std::int64_t count = 0;
  if (count_node) {
    if (const auto* i = count_node->as_integer(); i && i->get() >= 1 && i->get() <= 100000) {
      count = i->get();
    } else {
      issues.add(issues.position(*count_node), path + ".count",
                 fmt::format("expected an integer from 1 to 100000, got {}",
                             io::describe_node(*count_node)));
      ok = false;
    }
  }
  // Each end: a number, or a quantity string whose number and unit are kept apart.
  struct End {
    double value = 0;  // in `unit` when a string, else as written
    std::string unit;
    bool is_string = false, is_integer = false;
    Quantity si;
  };
  const auto end = [&](const toml::node* n, const char* key) -> std::optional<End> {
    if (!n) return std::nullopt;
    End e;
    if (n->is_number()) {
      e.value = n->value<double>().value_or(0);
      e.is_integer = n->is_integer();
      if (std::isfinite(e.value)) return e;
    } else if (const auto* s = n->as_string()) {
      const auto q = parse_quantity(s->get());
      const auto parts = split_quantity(s->get());
      if (q && parts) {
        e.is_string = true;
        e.value = parts->first;
        e.unit = parts->second;
        e.si = q.value();
        return e;
      }
      issues.add(
          issues.position(*n), path + "." + key,
          fmt::format("expected a number or a quantity such as \"0.1 mm\"{}",
                      q ? fmt::format(", got {}", io::describe_node(*n)) : "; " + q.error()));
      ok = false;
      return std::nullopt;
    }
    issues.add(issues.position(*n), path + "." + key,
               fmt::format("expected a finite number or a quantity such as \"0.1 mm\", got {}",
                           io::describe_node(*n)));
    ok = false;
    return std::nullopt;
  };
  auto lo = end(from, "from");
  auto hi = end(to, "to");
  if (lo && hi && lo->is_string != hi->is_string) {
    issues.add(
        issues.position(*to), path + ".to",
        fmt::format("expected {} like `from`, got {}",
                    lo->is_string ? "a quantity string" : "a number", io::describe_node(*to)));
    ok = false;
  }
  if (lo && hi && lo->is_string && hi->is_string && ok) {
    if (!(lo->si.dimension == hi->si.dimension)) {
      issues.add(issues.position(*to), path + ".to",
                 fmt::format("expected {} like `from`, got {}", describe(lo->si.dimension),
                             io::describe_node(*to)));
      ok = false;
    } else if (hi->unit != lo->unit) {
      // Expressed in the unit of `from`.
      const auto factor = parse_unit(lo->unit);
      hi->value = hi->si.value / factor.value().value;
      hi->unit = lo->unit;
    }
  }
  if (ok && log && (lo->value <= 0 || hi->value <= 0)) {
    issues.add(issues.position(lo->value <= 0 ? *from : *to),
               path + (lo->value <= 0 ? ".from" : ".to"),
               "expected a value > 0 for scale = \"log\"");
    ok = false;
  }
  if (!ok || !lo || !hi) return {};
  std::vector<SweepValue> values;
  const bool integers = lo->is_integer && hi->is_integer;
  for (std::int64_t i = 0; i < count; ++i) {
    const double f = count == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(count - 1);
    double v = log ? lo->value * std::pow(hi->value / lo->value, f)
                   : lo->value + (hi->value - lo->value) * f;
    if (i == count - 1 && count > 1) v = hi->value;
    if (integers) {
      const std::string t = std::to_string(static_cast<std::int64_t>(std::llround(v)));
      values.push_back({t, t});
    } else {
      const std::string num = fmt::format("{:.12g}", v);
      if (lo->is_string) {
        const std::string t = lo->unit.empty() ? num : num + " " + lo->unit;
        values.push_back({toml_string(t), t});
      } else {
        values.push_back({num, num});
      }
    }
  }
  return values;
}

}  // namespace

SweepSpec read_sweep_spec(const std::string& path) {
  io::IssueCollector issues(path);
  const auto fail_now = [&] { throw ScenarioError(issues.take()); };
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    issues.add({path, 0, 0}, "", "cannot read the scenario file; expected a readable TOML file");
    fail_now();
  }
  std::ostringstream text_stream;
  text_stream << in.rdbuf();
  const std::string text = text_stream.str();
  if (const auto hazard = io::precheck_toml(text)) {
    issues.add({path, hazard->line, hazard->column}, "", "TOML syntax error: " + hazard->message);
    fail_now();
  }
  toml::table doc;
  try {
    doc = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    issues.add(issues.position(e.source()), "",
               fmt::format("TOML syntax error: {}; expected valid TOML (https://toml.io)",
                           e.description()));
    fail_now();
  }

  SweepSpec spec;
  spec.file = path;
  {
    toml::table rest = doc;
    rest.erase("sweep");
    std::ostringstream s;
    s << rest;
    spec.scenario_digest = digest_hex(s.str());
  }
  if (const auto* run = doc["run"].as_table())
    if (const auto* seed = run->get("seed");
        seed && seed->is_integer() && seed->as_integer()->get() >= 0)
      spec.base_seed = static_cast<std::uint64_t>(seed->as_integer()->get());

  const toml::node* sweep_node = doc.get("sweep");
  if (!sweep_node) {
    issues.add({path, 1, 1}, "sweep",
               "the scenario has no [sweep] table; expected [sweep] with parameters = { \"KEY\" = "
               "[VALUE, ...] }");
    fail_now();
  }
  const auto* sweep = sweep_node->as_table();
  if (!sweep) {
    issues.add(issues.position(*sweep_node), "sweep",
               fmt::format("expected a table [sweep], got {}", io::describe_node(*sweep_node)));
    fail_now();
  }
  for (auto&& [k, v] : *sweep) {
    const std::string key(k.str());
    if (key != "parameters" && key != "combine" && key != "replicas" && key != "jobs" &&
        key != "threads_per_run")
      issues.add(issues.position(k.source()), "sweep." + key,
                 io::unknown_key_message(key, "sweep"));
  }
  const auto integer = [&](const char* key, std::int64_t lo, std::int64_t hi, int fallback) {
    const toml::node* n = sweep->get(key);
    if (!n) return fallback;
    const auto* i = n->as_integer();
    if (!i || i->get() < lo || i->get() > hi) {
      issues.add(
          issues.position(*n), fmt::format("sweep.{}", key),
          fmt::format("expected an integer from {} to {}, got {}", lo, hi, io::describe_node(*n)));
      return fallback;
    }
    return static_cast<int>(i->get());
  };
  spec.replicas = integer("replicas", 1, 1000000, 1);
  spec.jobs = integer("jobs", 0, 4096, 0);
  spec.threads_per_run = integer("threads_per_run", 1, 4096, 1);
  if (const toml::node* c = sweep->get("combine")) {
    const auto v = c->value<std::string>();
    if (v == "zip")
      spec.combine = SweepCombine::kZip;
    else if (v != "grid")
      issues.add(issues.position(*c), "sweep.combine",
                 fmt::format("expected \"grid\" or \"zip\", got {}", io::describe_node(*c)));
  }

  if (const toml::node* p = sweep->get("parameters")) {
    const auto* params = p->as_table();
    if (!params) {
      issues.add(issues.position(*p), "sweep.parameters",
                 fmt::format("expected a table {{ \"KEY\" = [VALUE, ...], ... }}, got {}",
                             io::describe_node(*p)));
    } else {
      for (auto&& [k, v] : *params) {
        SweepParameter param;
        param.key = std::string(k.str());
        param.where = issues.position(k.source());
        const std::string ppath = parameter_path(param.key);
        bool ok = true;
        if (const auto* a = v.as_array()) {
          if (a->empty()) {
            issues.add(issues.position(v), ppath,
                       "expected at least one value, got an empty array");
            ok = false;
          }
          for (std::size_t i = 0; i < a->size(); ++i) {
            auto value = list_value((*a)[i], issues, fmt::format("{}[{}]", ppath, i));
            if (value)
              param.values.push_back(std::move(*value));
            else
              ok = false;
          }
        } else if (const auto* t = v.as_table()) {
          param.values = range_values(*t, issues, ppath);
          ok = !param.values.empty();
        } else {
          issues.add(issues.position(v), ppath,
                     fmt::format("expected an array of values or a range table {{ from, to, count, "
                                 "scale }}, got {}",
                                 io::describe_node(v)));
          ok = false;
        }
        if (ok && param.key == kSeedKey) {
          for (const auto& value : param.values) {
            std::int64_t s = -1;
            const auto [end, ec] =
                std::from_chars(value.toml.data(), value.toml.data() + value.toml.size(), s);
            if (ec != std::errc() || end != value.toml.data() + value.toml.size() || s < 0) {
              issues.add(issues.position(v), ppath,
                         fmt::format("expected non-negative integer seeds, got {}", value.text));
              ok = false;
              break;
            }
          }
        }
        if (ok) spec.parameters.push_back(std::move(param));
      }
      // toml++ keeps keys sorted; the user's order is the order in the file.
      std::stable_sort(
          spec.parameters.begin(), spec.parameters.end(), [](const auto& a, const auto& b) {
            return std::tie(a.where.line, a.where.column) < std::tie(b.where.line, b.where.column);
          });
      if (spec.combine == SweepCombine::kZip && spec.parameters.size() > 1) {
        const auto& first = spec.parameters.front();
        for (const auto& q : spec.parameters)
          if (q.values.size() != first.values.size())
            issues.add(
                q.where, parameter_path(q.key),
                fmt::format("combine = \"zip\" takes the i-th values together, so every list "
                            "needs as many values as the first (\"{}\": {}); got {}",
                            first.key, first.values.size(), q.values.size()));
      }
    }
  }
  if (issues.empty()) {
    double runs = spec.replicas;
    if (spec.combine == SweepCombine::kZip && !spec.parameters.empty())
      runs *= static_cast<double>(spec.parameters.front().values.size());
    else
      for (const auto& q : spec.parameters) runs *= static_cast<double>(q.values.size());
    if (runs > kMaxRuns)
      issues.add(issues.position(*sweep), "sweep.parameters",
                 fmt::format("the sweep makes {:.0f} runs; expected at most {:.0f} (fewer values, "
                             "combine = \"zip\" or fewer replicas)",
                             runs, kMaxRuns));
  }
  if (!issues.empty()) fail_now();
  return spec;
}

std::vector<SweepRun> plan_sweep_runs(const SweepSpec& spec) {
  // Value index of every parameter, per combination.
  std::vector<std::vector<std::size_t>> combos;
  const std::size_t n = spec.parameters.size();
  if (n == 0) {
    combos.emplace_back();
  } else if (spec.combine == SweepCombine::kZip) {
    for (std::size_t i = 0; i < spec.parameters.front().values.size(); ++i)
      combos.emplace_back(n, i);
  } else {
    std::vector<std::size_t> idx(n, 0);
    for (bool done = false; !done;) {
      combos.push_back(idx);
      done = true;
      for (std::size_t d = n; d-- > 0;) {
        if (++idx[d] < spec.parameters[d].values.size()) {
          done = false;
          break;
        }
        idx[d] = 0;
      }
    }
  }
  std::vector<SweepRun> runs;
  for (std::size_t c = 0; c < combos.size(); ++c) {
    std::uint64_t base = spec.base_seed;
    SweepRun proto;
    proto.combination = static_cast<int>(c);
    for (std::size_t p = 0; p < n; ++p) {
      const auto& param = spec.parameters[p];
      const auto& value = param.values[combos[c][p]];
      proto.values.push_back(value.text);
      if (param.key == kSeedKey) {
        base = std::stoull(value.toml);
        continue;
      }
      proto.overrides.push_back(param.key + "=" + value.toml);
      proto.override_parameter.push_back(static_cast<int>(p));
    }
    for (int r = 0; r < spec.replicas; ++r) {
      SweepRun run = proto;
      run.index = static_cast<int>(runs.size());
      run.replica = r;
      run.seed = base + static_cast<std::uint64_t>(r);
      run.overrides.push_back(fmt::format("{}={}", kSeedKey, run.seed));
      run.override_parameter.push_back(-1);
      runs.push_back(std::move(run));
    }
  }
  return runs;
}

std::string point_dir_name(const std::vector<std::string>& keys, const SweepRun& run,
                           const std::string& identity) {
  // Letters, digits and . = - survive; anything else (spaces, quotes, brackets, /) becomes _.
  const auto clean = [](const std::string& text) {
    std::string out;
    for (char c : text) {
      const bool keep =
          std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '=' || c == '-';
      if (c == ' ') continue;
      out += keep ? c : '_';
    }
    return out;
  };
  constexpr std::size_t kMaxSlug = 60;
  std::string slug;
  for (std::size_t p = 0; p < keys.size() && p < run.values.size(); ++p) {
    std::string key = keys[p];
    if (key == kSeedKey) continue;
    const auto dot = key.find_last_of('.');
    if (dot != std::string::npos) key = key.substr(dot + 1);
    slug += clean(key + "=" + run.values[p]) + "_";
  }
  slug += fmt::format("seed={}", run.seed);
  if (slug.size() > kMaxSlug) slug.resize(kMaxSlug);
  return slug + "_" + identity.substr(0, 8);
}

}  // namespace fragdem::run
