#include "fragdem/run/energy_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "fragdem/core/constants.hpp"
#include "fragdem/core/units.hpp"
#include "fragdem/io/atomic_file.hpp"
#include "fragdem/measure/psd.hpp"
#include "fragdem/run/run_driver.hpp"
#include "fragdem/theory/energy_estimate.hpp"
#include "fragdem/theory/psd_law.hpp"

namespace fs = std::filesystem;

namespace fragdem::run {
namespace {

constexpr Dimension kEnergyPerMass{2, 0, -2, 0};  // J/kg = N mm/g

// Bad input (exit 2) and a failed or short DEM run (exit 1).
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
struct DemError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// ---- CSV ---------------------------------------------------------------------------------------

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t\r\"");
  const auto e = s.find_last_not_of(" \t\r\"");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

struct Csv {
  std::string file;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> line_of;  // 1-based line of each row

  [[nodiscard]] std::string columns() const {
    std::string s;
    for (const auto& h : header) s += (s.empty() ? "" : ", ") + h;
    return s;
  }
  // A column by its full header cell or by the name before " [unit]"; -1 if none.
  [[nodiscard]] int find(const std::string& name) const {
    for (std::size_t k = 0; k < header.size(); ++k) {
      const auto& h = header[k];
      if (h == name || trim(h.substr(0, h.find('['))) == name) return static_cast<int>(k);
    }
    return -1;
  }
  [[nodiscard]] int require(const std::string& name, const std::string& what) const {
    const int c = find(name);
    if (c < 0)
      throw InputError(fmt::format("{}: no column `{}`; expected {} (columns found: {})", file,
                                   name, what, columns()));
    return c;
  }
  // The unit written in the header cell as "name [unit]"; empty if none.
  [[nodiscard]] std::string unit_of(int col) const {
    const auto& h = header[static_cast<std::size_t>(col)];
    const auto a = h.find('['), b = h.rfind(']');
    return a != std::string::npos && b != std::string::npos && b > a
               ? trim(h.substr(a + 1, b - a - 1))
               : "";
  }
  [[nodiscard]] double number(std::size_t row, int col) const {
    const auto& r = rows[row];
    const auto c = static_cast<std::size_t>(col);
    if (c >= r.size() || r[c].empty()) return kNaN;
    char* end = nullptr;
    const double v = std::strtod(r[c].c_str(), &end);
    if (end == r[c].c_str() || !trim(end).empty())
      throw InputError(fmt::format("{}:{}: column `{}`: expected a number, got \"{}\"", file,
                                   line_of[row], header[c], r[c]));
    return v;
  }
  [[nodiscard]] std::vector<double> column(int col) const {
    std::vector<double> v;
    v.reserve(rows.size());
    for (std::size_t k = 0; k < rows.size(); ++k) v.push_back(number(k, col));
    return v;
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) cells.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

Csv read_csv(const std::string& file, const std::string& role) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw InputError(
        fmt::format("{}: cannot read the {} (no such file); expected a CSV file", file, role));
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open the {}", file, role));
  Csv t;
  t.file = file;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trim(line).empty() || line[0] == '#') continue;
    if (t.header.empty()) {
      t.header = split(line);
    } else {
      t.rows.push_back(split(line));
      t.line_of.push_back(n);
    }
  }
  if (t.header.empty()) throw InputError(fmt::format("{}: the {} has no header line", file, role));
  return t;
}

// ---- quantities --------------------------------------------------------------------------------

std::optional<double> quantity(const std::string& text, Dimension d, const std::string& flag) {
  if (text.empty()) return std::nullopt;
  const auto p = parse_scalar(text, d);
  if (!p) throw InputError(fmt::format("{} \"{}\": {}", flag, text, p.error()));
  return p.value();
}

double unit_factor(const std::string& unit, Dimension d, const std::string& where) {
  if (unit.empty()) return 1.0;
  const auto u = parse_unit(unit);
  if (!u || !is_compatible(d, u.value().dimension))
    throw InputError(
        fmt::format("{}: unit \"{}\": expected {}", where, unit,
                    d == dimension::kForce ? "a force unit (N, kN)" : "a length unit (m, mm)"));
  return u.value().value;
}

// ---- PSDs --------------------------------------------------------------------------------------

struct SamplePsd {
  std::string file;
  measure::Psd psd;
  double mass = kNaN;     // sum of the mass column [kg]; NaN for a grading table
  double r_low = 0;       // below this radius nothing passes [m]
  double r_high = 0;      // everything passes [m]
  theory::PsdLawFit fit;  // eq. 5.17 fitted to the points
  bool fitted = false;    // use the fit for F(r)

  [[nodiscard]] double passing(double r) const {
    return fitted ? fit.law.passing(r) : psd.percent_passing(2 * r) / 100.0;
  }
};

SamplePsd read_psd(const std::string& file, const std::string& role, bool fitted, double alpha) {
  const Csv t = read_csv(file, role);
  SamplePsd s{file, measure::Psd::from_points({{1.0, 100.0}}), kNaN, 0, 0, {}, fitted};
  const int mass = t.find("mass"), dia = t.find("equivalent_diameter");
  try {
    if (mass >= 0 && dia >= 0) {
      const auto m = t.column(mass), d = t.column(dia);
      if (m.empty()) throw InputError(fmt::format("{}: the {} has no particle rows", file, role));
      s.psd = measure::Psd::from_particles(d, m);
      s.mass = 0;
      for (double x : m) s.mass += x;
      s.r_low = 0.5 * s.psd.min_size() * (1 - 1e-6);  // the smallest particle's mass is counted
    } else if (t.find("diameter") >= 0 && t.find("percent_passing") >= 0) {
      const auto d = t.column(t.find("diameter")), p = t.column(t.find("percent_passing"));
      std::vector<measure::PsdPoint> pts;
      for (std::size_t k = 0; k < d.size(); ++k) pts.push_back({d[k], p[k]});
      s.psd = measure::Psd::from_points(pts);
      s.r_low = 0.5 * s.psd.min_size();
      if (s.psd.points().front().percent_passing > 0) s.r_low *= 1 - 1e-6;
    } else {
      throw InputError(
          fmt::format("{}: the {} needs the columns mass and equivalent_diameter (an oedometer "
                      "psd/*.csv) or diameter and percent_passing (a grading) (columns found: {})",
                      file, role, t.columns()));
    }
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("{}: the {} is not a valid PSD: {}", file, role, e.what()));
  }
  s.r_high = 0.5 * s.psd.max_size();
  std::vector<theory::PsdPointRadius> pts;
  for (const auto& p : s.psd.points())
    if (p.size / 2 > 0 && p.size / 2 <= s.r_high)
      pts.push_back({p.size / 2, p.percent_passing / 100.0});
  if (fitted) {
    if (pts.size() < 2)
      throw InputError(
          fmt::format("{}: --psd-model fitted needs at least two PSD points; use --psd-model "
                      "measured",
                      file));
    s.fit = theory::fit_psd_law(pts, s.r_high, alpha);
  }
  return s;
}

// ---- the load curve ----------------------------------------------------------------------------

struct LoadCurve {
  std::string file, force_column, displacement_column;
  double work = 0;           // W [J]
  double max_force = 0;      // [N]
  double max_stress = kNaN;  // [Pa]
  double initial_void_ratio = kNaN;
  std::size_t points = 0;
};

LoadCurve read_load(const EnergyRequest& r, const std::string& file, std::optional<double> area) {
  const Csv t = read_csv(file, "load-displacement curve");
  LoadCurve c;
  c.file = file;
  int fc = -1, uc = -1;
  bool reaction = false;  // history.csv: the particles' force on the platen
  if (!r.force_column.empty() || !r.displacement_column.empty()) {
    if (r.force_column.empty() || r.displacement_column.empty())
      throw InputError("give both --force-column and --displacement-column, or neither");
    fc = t.require(r.force_column, "the force column named by --force-column");
    uc = t.require(r.displacement_column, "the displacement column named by --displacement-column");
    reaction = r.force_column.starts_with("wall.");
  } else if (t.find("wall.top.fz") >= 0 || t.find("wall.top.uz") >= 0) {
    fc = t.require("wall.top.fz", "the top platen's force [N] of a fragdem history.csv");
    uc = t.require("wall.top.uz", "the top platen's displacement [m] of a fragdem history.csv");
    reaction = true;
  } else if (t.header.size() == 2) {
    fc = 0;
    uc = 1;
  } else {
    throw InputError(
        fmt::format("{}: cannot tell the force and displacement columns; expected a fragdem "
                    "history.csv (wall.top.fz, wall.top.uz), a two-column CSV (force, "
                    "displacement), or --force-column and --displacement-column (columns "
                    "found: {})",
                    file, t.columns()));
  }
  c.force_column = t.header[static_cast<std::size_t>(fc)];
  c.displacement_column = t.header[static_cast<std::size_t>(uc)];
  const double kf =
      unit_factor(r.force_unit.empty() ? t.unit_of(fc) : r.force_unit, dimension::kForce,
                  fmt::format("{}: column `{}`", file, c.force_column));
  const double ku =
      unit_factor(r.displacement_unit.empty() ? t.unit_of(uc) : r.displacement_unit,
                  dimension::kLength, fmt::format("{}: column `{}`", file, c.displacement_column));
  std::vector<double> f, u;
  const auto fv = t.column(fc), uv = t.column(uc);
  for (std::size_t k = 0; k < fv.size(); ++k)
    if (std::isfinite(fv[k]) && std::isfinite(uv[k])) {
      f.push_back(fv[k] * kf * (reaction ? -1.0 : 1.0));  // the platen's force on the sample
      u.push_back(uv[k] * ku);
    }
  if (f.size() < 2)
    throw InputError(
        fmt::format("{}: columns `{}` and `{}` hold fewer than two rows of numbers; expected a "
                    "load-displacement curve",
                    file, c.force_column, c.displacement_column));
  c.points = f.size();
  c.work = theory::work_input(u, f);  // eq. 5.20
  for (double x : f) c.max_force = std::max(c.max_force, std::abs(x));
  if (const int sc = t.find("oedometer.axial_stress_top"); sc >= 0) {
    c.max_stress = 0;
    for (double x : t.column(sc))
      if (std::isfinite(x)) c.max_stress = std::max(c.max_stress, x);
  } else if (area) {
    c.max_stress = c.max_force / *area;
  }
  const int ec = t.find("oedometer.void_ratio"), sc = t.find("oedometer.axial_strain");
  if (ec >= 0 && sc >= 0) {
    // The state when the compression starts, from the first row under compression (rows before
    // it may predate the platen's placement): with the solid volume unchanged,
    // 1 + e = (1 + e_0)(1 - strain).
    const auto e = t.column(ec), s = t.column(sc);
    for (std::size_t k = 0; k < e.size(); ++k)
      if (std::isfinite(s[k]) && s[k] > 0 && s[k] < 1 && std::isfinite(e[k]) && e[k] > 0) {
        c.initial_void_ratio = (1 + e[k]) / (1 - s[k]) - 1;
        break;
      }
  }
  return c;
}

// ---- the elastic DEM step ----------------------------------------------------------------------

struct DemRun {
  long long seed = 0;
  std::string dir;
  std::size_t particles = 0;
  long long step = 0;
  double stress = 0;         // reached [Pa]
  double strain_energy = 0;  // Psi_DEM, ledger [J]
  double mass = 0;           // M_DEM [kg]
  double surface = 0;        // S_DEM = sum 4 pi r^2 [m^2]
  double psi_kept = 0;       // Psi_DEM / M_DEM [J/kg]
  double c = 0;              // E_p / S_p [J/m^2]
  double psi = 0;            // extrapolated to the full sample [J/kg]
};

struct ElasticStep {
  std::vector<DemRun> runs;
  double r_cut = 0;            // lower radius of the DEM sample [m]
  double kept_fraction = 1;    // phi_kept
  double removed_surface = 0;  // s_removed [m^2/kg]
  double target_stress = 0;    // [Pa]
  std::string psd_file;
};

// The final PSD above r_cut as a grading table for random_fill (sizes = "table").
std::string dem_psd_table(const SamplePsd& p, double r_cut) {
  std::vector<double> radii = {r_cut, p.r_high};
  for (const auto& q : p.psd.points())
    if (q.size / 2 > r_cut && q.size / 2 < p.r_high) radii.push_back(q.size / 2);
  if (p.fitted) {
    for (int k = 1; k < 40; ++k) radii.push_back(r_cut * std::pow(p.r_high / r_cut, k / 40.0));
    if (p.fit.law.r_b > r_cut && p.fit.law.r_b < p.r_high) radii.push_back(p.fit.law.r_b);
  }
  std::sort(radii.begin(), radii.end());
  radii.erase(
      std::unique(radii.begin(), radii.end(),
                  [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::abs(b); }),
      radii.end());
  const double f0 = p.passing(r_cut);
  const double span = p.passing(p.r_high) - f0;
  if (!(span > 0)) throw InputError(fmt::format("{}: no mass above r_t = {} m", p.file, r_cut));
  std::string text = "diameter,percent_passing\n";  // random_fill's psd_file takes no comments
  double last = 0;
  for (std::size_t k = 0; k < radii.size(); ++k) {
    double pct = k == 0                  ? 0.0
                 : k + 1 == radii.size() ? 100.0
                                         : 100.0 * (p.passing(radii[k]) - f0) / span;
    pct = std::clamp(std::max(pct, last), 0.0, 100.0);
    last = pct;
    text += fmt::format("{:.17g},{:.17g}\n", 2 * radii[k], pct);
  }
  return text;
}

DemRun read_dem_run(const std::string& dir, long long seed, const std::string& stress_column,
                    double target, const ElasticStep& step) {
  DemRun d;
  d.seed = seed;
  d.dir = dir;
  const Csv h = read_csv((fs::path(dir) / "history.csv").string(), "DEM history");
  const int sc = h.require(stress_column, "the axial stress [Pa] (--stress-column)");
  const int ec = h.require("strain_energy", "the ledger's strain energy [J]");
  const int tc = h.require("step", "the step number");
  const auto s = h.column(sc), e = h.column(ec), st = h.column(tc);
  double peak = 0;
  bool found = false;
  for (std::size_t k = 0; k < s.size() && !found; ++k) {
    if (std::isfinite(s[k])) peak = std::max(peak, s[k]);
    if (std::isfinite(s[k]) && s[k] >= target) {
      found = true;
      d.stress = s[k];
      d.strain_energy = e[k];
      d.step = static_cast<long long>(st[k]);
    }
  }
  if (!found)
    throw DemError(fmt::format(
        "{}: the DEM run (seed {}) reached {:.4g} Pa in `{}`, below the target {:.4g} Pa; "
        "compress further (e.g. --elastic-set lab.axial_strain=...)",
        h.file, seed, peak, stress_column, target));
  const Csv p = read_csv((fs::path(dir) / "psd" / "initial.csv").string(), "DEM sample PSD");
  const int mc = p.require("mass", "the particle mass [kg] (an oedometer psd/initial.csv)");
  const int dc = p.require("equivalent_diameter", "the particle diameter [m]");
  const auto m = p.column(mc), dd = p.column(dc);
  for (std::size_t k = 0; k < m.size(); ++k) {
    d.mass += m[k];
    d.surface += std::numbers::pi * dd[k] * dd[k];
  }
  d.particles = m.size();
  if (!(d.mass > 0)) throw DemError(fmt::format("{}: the DEM sample has no mass", p.file));
  d.psi_kept = d.strain_energy / d.mass;
  d.c = theory::fit_energy_per_surface(d.strain_energy, d.surface);
  d.psi = theory::elastic_with_removed(d.psi_kept, step.kept_fraction, d.c, step.removed_surface);
  return d;
}

ElasticStep elastic_step(const EnergyRequest& r, const SamplePsd& final_psd, double density,
                         std::optional<double> r_t, double target) {
  ElasticStep es;
  es.target_stress = target;
  es.r_cut = r_t ? std::max(*r_t, final_psd.r_low) : final_psd.r_low;
  if (es.r_cut >= final_psd.r_high)
    throw InputError(fmt::format("--r-t {} m is not below the largest radius {} m of {}", es.r_cut,
                                 final_psd.r_high, final_psd.file));
  es.kept_fraction = 1.0 - final_psd.passing(es.r_cut);
  if (es.r_cut > final_psd.r_low * (1 + 1e-9))
    es.removed_surface = theory::surface_per_mass([&](double x) { return final_psd.passing(x); },
                                                  final_psd.r_low, es.r_cut, r.bins, density);
  const fs::path dir = fs::path(r.out_dir) / "elastic";
  fs::create_directories(dir);
  es.psd_file = fs::absolute(dir / "dem_psd.csv").lexically_normal().string();
  io::write_file_atomic(es.psd_file, dem_psd_table(final_psd, es.r_cut));
  std::error_code ec;
  if (!fs::is_regular_file(r.elastic_scenario, ec))
    throw InputError(
        fmt::format("{}: cannot read the elastic scenario (--elastic-scenario); expected a "
                    "scenario file like examples/chapter5/estimation/elastic.toml",
                    r.elastic_scenario));
  for (long long seed : r.seeds) {
    RunRequest run;
    run.scenario_file = r.elastic_scenario;
    run.out_dir = (dir / fmt::format("seed_{}", seed)).string();
    run.threads = r.threads;
    run.quiet = true;
    // A second `fragdem energy` into the same folder reuses the DEM runs it already completed
    // (or resumes them), and is refused, as a run would be, where another scenario ran there.
    run.keep_going = true;
    run.overrides = {fmt::format("generate[0].psd_file=\"{}\"", es.psd_file),
                     fmt::format("run.seed={}", seed)};
    for (const auto& o : r.elastic_overrides) run.overrides.push_back(o);
    if (!r.quiet)
      std::cerr << fmt::format("fragdem energy: DEM step, seed {} -> {}\n", seed, run.out_dir);
    const int rc = run_scenario(run);
    if (rc == kExitInvalid)
      throw InputError(
          fmt::format("{}: the elastic scenario is invalid (see above)", r.elastic_scenario));
    if (rc != kExitCompleted)
      throw DemError(
          fmt::format("the DEM run for seed {} did not complete (exit {}); see {}/run.json", seed,
                      rc, run.out_dir));
    es.runs.push_back(read_dem_run(run.out_dir, seed, r.stress_column, target, es));
  }
  return es;
}

// ---- results -----------------------------------------------------------------------------------

struct EnergyRow {
  std::string test;
  double initial_void_ratio = kNaN;
  double max_stress = kNaN;          // [Pa]
  double surface_increase = 0;       // [m^2/kg]
  std::vector<double> elastic_runs;  // [J/kg]
  theory::EnergyBalance balance;     // [J/kg]
};

std::string num(double v, int digits = 2) {
  if (!std::isfinite(v)) return "-";
  return fmt::format("{:.{}f}", v, digits);
}
std::string sci(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : "-"; }
std::string json_num(double v) { return std::isfinite(v) ? fmt::format("{:.17g}", v) : "null"; }

void write_outputs(const std::string& out, const std::vector<EnergyRow>& rows,
                   const std::string& details, nlohmann::json extra, double gamma) {
  fs::create_directories(out);
  std::size_t sims = 0;
  for (const auto& r : rows) sims = std::max(sims, r.elastic_runs.size());
  // Table 5.4
  std::string md =
      "# Energy estimation (seed sec. 5.3)\n\nEnergies per unit mass in N mm/g (= J/kg); surface "
      "in mm^2/g.\n\n## Elastic energy (layout of seed table 5.4)\n\n| Test |";
  for (std::size_t k = 0; k < sims; ++k) md += fmt::format(" Simulation {} |", k + 1);
  md += " Average |\n|---|";
  for (std::size_t k = 0; k <= sims; ++k) md += "---|";
  md += "\n";
  for (const auto& r : rows) {
    md += fmt::format("| {} |", r.test);
    for (std::size_t k = 0; k < sims; ++k)
      md += fmt::format(" {} |",
                        k < r.elastic_runs.size() ? num(r.elastic_runs[k]) : std::string("-"));
    md += fmt::format(" {} |\n", num(r.balance.elastic));
  }
  md +=
      "\n## Surface increase (layout of seed table 5.5)\n\n| Test | Initial void ratio | Maximum "
      "stress (MPa) | "
      "Surface increase (mm^2/g) |\n|---|---|---|---|\n";
  for (const auto& r : rows)
    md +=
        fmt::format("| {} | {} | {} | {} |\n", r.test, num(r.initial_void_ratio, 3),
                    num(r.max_stress / 1e6, 3), sci(r.surface_increase / theory::kSquareMmPerGram));
  md += fmt::format(
      "\n## Energy distribution (layout of seed table 5.6, Gamma = {} N/m)\n\n| Test | Input "
      "energy | "
      "Breakage energy | Elastic energy | Redistribution energy |\n|---|---|---|---|---|\n",
      gamma);
  for (const auto& r : rows)
    md +=
        fmt::format("| {} | {} | {} | {} | {} |\n", r.test, num(r.balance.input),
                    num(r.balance.breakage), num(r.balance.elastic), num(r.balance.redistribution));
  md += "\n" + details;
  io::write_file_atomic((fs::path(out) / "energy_estimate.md").string(), md);

  std::string csv = "test,initial_void_ratio,max_stress_mpa,surface_increase_mm2_per_g";
  for (std::size_t k = 0; k < sims; ++k) csv += fmt::format(",elastic_simulation_{}", k + 1);
  csv += ",input_nmm_per_g,breakage_nmm_per_g,elastic_nmm_per_g,redistribution_nmm_per_g\n";
  nlohmann::json tests = nlohmann::json::array();
  for (const auto& r : rows) {
    csv += fmt::format("{},{},{},{}", r.test, json_num(r.initial_void_ratio),
                       json_num(r.max_stress / 1e6),
                       json_num(r.surface_increase / theory::kSquareMmPerGram));
    for (std::size_t k = 0; k < sims; ++k)
      csv += fmt::format(",{}",
                         k < r.elastic_runs.size() ? json_num(r.elastic_runs[k]) : std::string());
    csv += fmt::format(",{},{},{},{}\n", json_num(r.balance.input), json_num(r.balance.breakage),
                       json_num(r.balance.elastic), json_num(r.balance.redistribution));
    nlohmann::json t;
    t["test"] = r.test;
    t["initial_void_ratio"] = std::isfinite(r.initial_void_ratio)
                                  ? nlohmann::json(r.initial_void_ratio)
                                  : nlohmann::json();
    t["max_stress_pa"] =
        std::isfinite(r.max_stress) ? nlohmann::json(r.max_stress) : nlohmann::json();
    t["surface_increase_m2_per_kg"] = r.surface_increase;
    t["elastic_simulations_j_per_kg"] = r.elastic_runs;
    t["input_j_per_kg"] = r.balance.input;
    t["breakage_j_per_kg"] = r.balance.breakage;
    t["elastic_j_per_kg"] = r.balance.elastic;
    t["redistribution_j_per_kg"] = r.balance.redistribution;
    tests.push_back(t);
  }
  io::write_file_atomic((fs::path(out) / "energy_estimate.csv").string(), csv);
  extra["units_note"] = "J/kg equals N mm/g; m^2/kg is 1000 mm^2/g";
  extra["gamma_n_per_m"] = gamma;
  extra["tests"] = tests;
  io::write_file_atomic((fs::path(out) / "energy_estimate.json").string(), extra.dump(2) + "\n");
}

void print_rows(const std::vector<EnergyRow>& rows) {
  std::cout << fmt::format("{:<10} {:>12} {:>12} {:>12} {:>14}   (N mm/g)\n", "test", "input",
                           "breakage", "elastic", "redistribution");
  for (const auto& r : rows)
    std::cout << fmt::format("{:<10} {:>12} {:>12} {:>12} {:>14}\n", r.test, num(r.balance.input),
                             num(r.balance.breakage), num(r.balance.elastic),
                             num(r.balance.redistribution));
}

// --tables DIR: seed table 5.6 from tables 5.4, 5.5 and the input column of 5.6.
int run_tables(const EnergyRequest& r, double gamma) {
  const fs::path dir(r.tables_dir);
  const Csv t4 = read_csv((dir / "table_5_4_elastic.csv").string(), "seed table 5.4");
  const Csv t5 = read_csv((dir / "table_5_5_surface.csv").string(), "seed table 5.5");
  const Csv t6 = read_csv((dir / "table_5_6_energy.csv").string(), "seed table 5.6");
  const int n4 = t4.require("test", "the test name"), n5 = t5.require("test", "the test name"),
            n6 = t6.require("test", "the test name");
  std::vector<int> sim_cols;
  for (int k = 1; t4.find(fmt::format("simulation_{}", k)) >= 0; ++k)
    sim_cols.push_back(t4.find(fmt::format("simulation_{}", k)));
  if (sim_cols.empty())
    (void)t4.require("simulation_1", "the elastic energy of each simulation [N mm/g]");
  const int e5 = t5.require("initial_void_ratio", "the initial void ratio"),
            s5 = t5.require("max_stress_mpa", "the maximum stress [MPa]"),
            a5 = t5.require("surface_increase_mm2_per_g", "the surface increase [mm^2/g]");
  const int i6 = t6.require("input", "the input energy [N mm/g]");
  const int avg4 = t4.find("average");  // the printed average, which table 5.6 uses
  std::vector<EnergyRow> rows;
  std::string mismatch;
  nlohmann::json check = nlohmann::json::array();
  for (std::size_t k = 0; k < t5.rows.size(); ++k) {
    EnergyRow row;
    row.test = t5.rows[k][static_cast<std::size_t>(n5)];
    auto find_row = [&](const Csv& t, int col) -> std::size_t {
      for (std::size_t j = 0; j < t.rows.size(); ++j)
        if (t.rows[j][static_cast<std::size_t>(col)] == row.test) return j;
      throw InputError(
          fmt::format("{}: no row for test `{}` (listed in {})", t.file, row.test, t5.file));
    };
    const std::size_t j4 = find_row(t4, n4), j6 = find_row(t6, n6);
    row.initial_void_ratio = t5.number(k, e5);
    row.max_stress = t5.number(k, s5) * 1e6;
    row.surface_increase = t5.number(k, a5) * theory::kSquareMmPerGram;
    for (int c : sim_cols) row.elastic_runs.push_back(t4.number(j4, c) * theory::kNmmPerGram);
    const double input = t6.number(j6, i6) * theory::kNmmPerGram;
    const double mean = theory::mean(row.elastic_runs);
    const double elastic = avg4 >= 0 ? t4.number(j4, avg4) * theory::kNmmPerGram : mean;
    if (std::abs(elastic - mean) > 0.01)
      mismatch += fmt::format(
          "- {}: the printed average {:.2f} is not the mean {:.2f} of the simulations; "
          "the printed average is used, as in table 5.6.\n",
          row.test, elastic, mean);
    row.balance = theory::energy_balance(input, elastic,
                                         theory::breakage_energy(row.surface_increase, gamma));
    rows.push_back(row);
  }
  const std::string details = std::string(
                                  "Recomputed from the seed's tables 5.4 (elastic energy: the "
                                  "printed average), 5.5 (surface "
                                  "increase) and the input energies of table 5.6: breakage = Gamma "
                                  "x surface increase, redistribution = "
                                  "input - elastic - breakage (seed eq. 5.14).  The printed table "
                                  "5.6 swaps the breakage and elastic columns "
                                  "for L1-L4 (its L1 'breakage' 1.54 is the table 5.4 average; its "
                                  "'elastic' 1.10 is 0.5 x 2224.84e-3).\n") +
                              mismatch;
  nlohmann::json extra;
  extra["mode"] = "seed tables";
  extra["tables_dir"] = r.tables_dir;
  write_outputs(r.out_dir, rows, details, extra, gamma);
  if (!r.quiet) print_rows(rows);
  return 0;
}

int run_sample(const EnergyRequest& r, double gamma) {
  EnergyRequest q = r;
  if (!q.run_dir.empty()) {
    const fs::path d(q.run_dir);
    if (q.load_file.empty()) q.load_file = (d / "history.csv").string();
    if (q.initial_psd.empty()) q.initial_psd = (d / "psd" / "initial.csv").string();
    if (q.final_psd.empty()) {
      int best = -1;
      std::error_code ec;
      for (int k = 0; k < 1000; ++k)
        if (fs::is_regular_file(d / "psd" / fmt::format("psd_{}.csv", k), ec)) best = k;
      if (best < 0)
        throw InputError(fmt::format(
            "{}: no psd/psd_<k>.csv; expected the output of an oedometer run (lab.psd_strains)",
            q.run_dir));
      q.final_psd = (d / "psd" / fmt::format("psd_{}.csv", best)).string();
    }
  }
  if (q.load_file.empty())
    throw InputError("no load-displacement curve: give --load FILE or --run DIR");
  if (q.initial_psd.empty() || q.final_psd.empty())
    throw InputError("give --initial-psd and --final-psd (or --run DIR)");
  if (q.psd_model != "fitted" && q.psd_model != "measured")
    throw InputError(fmt::format("--psd-model \"{}\": expected fitted or measured", q.psd_model));
  if (q.bins < 1) throw InputError("--bins: expected an integer >= 1");
  const bool fitted = q.psd_model == "fitted";
  const double density = *quantity(q.density, dimension::kDensity, "--density");
  if (!(density > 0)) throw InputError("--density: expected a value > 0");
  const auto area = quantity(q.area, dimension::kArea, "--area");
  const auto r_t = quantity(q.r_t, dimension::kLength, "--r-t");

  const LoadCurve load = read_load(q, q.load_file, area);
  SamplePsd p0 = read_psd(q.initial_psd, "initial PSD", fitted, q.alpha);
  SamplePsd p1 = read_psd(q.final_psd, "final PSD", fitted, q.alpha);
  double mass = kNaN;
  if (auto m = quantity(q.mass, dimension::kMass, "--mass"))
    mass = *m;
  else
    mass = p0.mass;
  if (!(mass > 0))
    throw InputError(fmt::format(
        "the sample mass is unknown: give --mass (e.g. \"120 g\") or an initial PSD with a "
        "mass column ({} has none)",
        q.initial_psd));

  if (auto rm = quantity(q.r_min, dimension::kLength, "--r-min")) {
    for (SamplePsd* p : {&p0, &p1}) {
      if (!(*rm > 0 && *rm < p->r_high))
        throw InputError(
            fmt::format("--r-min {} m: expected a radius in (0, {}) m, the largest of {}", *rm,
                        p->r_high, p->file));
      p->r_low = *rm;
    }
  }
  auto surface = [&](const SamplePsd& p) {
    return theory::surface_per_mass([&](double x) { return p.passing(x); }, p.r_low, p.r_high,
                                    q.bins, density);
  };
  const double s0 = surface(p0), s1 = surface(p1);
  EnergyRow row;
  row.test = q.label;
  row.surface_increase = s1 - s0;
  row.max_stress = load.max_stress;
  if (auto e = quantity(q.initial_void_ratio, dimension::kDimensionless, "--initial-void-ratio"))
    row.initial_void_ratio = *e;
  else
    row.initial_void_ratio = load.initial_void_ratio;
  auto final_stress = quantity(q.final_stress, dimension::kPressure, "--final-stress");
  if (final_stress && !std::isfinite(row.max_stress)) row.max_stress = *final_stress;

  std::optional<ElasticStep> es;
  double elastic = 0;
  std::string elastic_note;
  if (auto e = quantity(q.elastic, kEnergyPerMass, "--elastic")) {
    elastic = *e;
    row.elastic_runs = {elastic};
    elastic_note = "Elastic energy given on the command line (--elastic).\n";
  } else if (!q.elastic_scenario.empty()) {
    const double target = final_stress ? *final_stress : load.max_stress;
    if (!std::isfinite(target) || !(target > 0))
      throw InputError(fmt::format(
          "the DEM step needs the test's final stress: give --final-stress, --area, or a "
          "load curve with oedometer.axial_stress_top ({})",
          q.load_file));
    if (q.seeds.empty()) throw InputError("--seeds: expected at least one seed");
    es = elastic_step(q, p1, density, r_t, target);
    for (const auto& d : es->runs) row.elastic_runs.push_back(d.psi);
    elastic = theory::mean(row.elastic_runs);
  } else {
    elastic_note = "No elastic energy (neither --elastic nor --elastic-scenario): taken as 0.\n";
  }
  row.balance = theory::energy_balance(load.work / mass, elastic,
                                       theory::breakage_energy(row.surface_increase, gamma));

  // Details
  std::string d = "## Inputs and intermediate values\n\n";
  d += fmt::format(
      "- load curve: {} (force `{}`, displacement `{}`, {} points); work input W = {:.6g} J "
      "(trapezoids of F du, seed eq. 5.20)\n",
      load.file, load.force_column, load.displacement_column, load.points, load.work);
  d += fmt::format("- sample mass M_T = {:.6g} kg; density {} kg/m^3; Gamma = {} N/m\n", mass,
                   density, gamma);
  auto psd_line = [&](const char* name, const SamplePsd& p, double s) {
    std::string l = fmt::format(
        "- {} PSD: {} (radii {:.4g} to {:.4g} m); surface {:.6g} m^2/kg = {:.6g} mm^2/g "
        "(seed eq. 5.18, {} bins; mass fraction below the lower radius, not counted: {:.4g})",
        name, p.file, p.r_low, p.r_high, s, s / theory::kSquareMmPerGram, q.bins,
        p.passing(p.r_low));
    if (p.fitted)
      l += fmt::format("; PSD law eq. 5.17 fitted: a = {:.4f}, r_b = {:.4g} mm, rms {:.3g}",
                       p.fit.law.a, p.fit.law.r_b * 1e3, p.fit.rms);
    return l + "\n";
  };
  d += fmt::format("- PSD model: {}\n", q.psd_model);
  d += psd_line("initial", p0, s0);
  d += psd_line("final", p1, s1);
  d += elastic_note;
  nlohmann::json extra;
  extra["mode"] = "sample";
  extra["load"] = {{"file", load.file},
                   {"force_column", load.force_column},
                   {"displacement_column", load.displacement_column},
                   {"points", load.points},
                   {"work_j", load.work},
                   {"max_force_n", load.max_force}};
  extra["mass_kg"] = mass;
  extra["density_kg_per_m3"] = density;
  extra["psd_model"] = q.psd_model;
  extra["surface_initial_m2_per_kg"] = s0;
  extra["uncounted_mass_fraction_initial"] = p0.passing(p0.r_low);
  extra["uncounted_mass_fraction_final"] = p1.passing(p1.r_low);
  extra["surface_final_m2_per_kg"] = s1;
  if (es) {
    d += fmt::format(
        "\n## Elastic DEM step\n\nScenario {}; sample: the final PSD above r = {:.4g} m ({}), "
        "kept mass fraction {:.4f}, removed surface {:.6g} m^2/kg; target stress {:.4g} Pa in "
        "`{}`. "
        "The removed particles get E_p = c S_p with c = Psi_DEM / S_DEM of each run.\n\n"
        "| Seed | Particles | Step | Stress (Pa) | Strain energy (J) | DEM mass (kg) | c (J/m^2) | "
        "Psi_DEM/M_DEM (N mm/g) | Elastic (N mm/g) |\n|---|---|---|---|---|---|---|---|---|\n",
        q.elastic_scenario, es->r_cut, es->psd_file, es->kept_fraction, es->removed_surface,
        es->target_stress, q.stress_column);
    nlohmann::json runs = nlohmann::json::array();
    for (const auto& x : es->runs) {
      d += fmt::format("| {} | {} | {} | {:.5g} | {:.6g} | {:.6g} | {:.4g} | {:.4f} | {:.4f} |\n",
                       x.seed, x.particles, x.step, x.stress, x.strain_energy, x.mass, x.c,
                       x.psi_kept, x.psi);
      runs.push_back({{"seed", x.seed},
                      {"dir", x.dir},
                      {"particles", x.particles},
                      {"step", x.step},
                      {"stress_pa", x.stress},
                      {"strain_energy_j", x.strain_energy},
                      {"mass_kg", x.mass},
                      {"surface_m2", x.surface},
                      {"energy_per_surface_j_per_m2", x.c},
                      {"psi_kept_j_per_kg", x.psi_kept},
                      {"elastic_j_per_kg", x.psi}});
    }
    extra["elastic_step"] = {{"scenario", q.elastic_scenario},
                             {"psd_file", es->psd_file},
                             {"r_cut_m", es->r_cut},
                             {"kept_mass_fraction", es->kept_fraction},
                             {"removed_surface_m2_per_kg", es->removed_surface},
                             {"target_stress_pa", es->target_stress},
                             {"stress_column", q.stress_column},
                             {"runs", runs}};
  }
  write_outputs(q.out_dir, {row}, d, extra, gamma);
  if (!q.quiet) print_rows({row});
  return 0;
}

}  // namespace

int run_energy(const EnergyRequest& request) {
  try {
    if (request.out_dir.empty()) throw InputError("no output directory: give --out DIR");
    const double gamma = *quantity(request.gamma, dimension::kStiffness, "--gamma");
    if (!(gamma >= 0))
      throw InputError("--gamma: expected a surface free energy >= 0 (e.g. \"0.5 N/m\")");
    if (!request.tables_dir.empty()) return run_tables(request, gamma);
    return run_sample(request, gamma);
  } catch (const InputError& e) {
    std::cerr << "fragdem energy: error: " << e.what() << "\n";
    return kExitInvalid;
  } catch (const DemError& e) {
    std::cerr << "fragdem energy: error: " << e.what() << "\n";
    return kExitFailed;
  } catch (const std::exception& e) {
    std::cerr << "fragdem energy: error: " << e.what() << "\n";
    return kExitFailed;
  }
}

}  // namespace fragdem::run
