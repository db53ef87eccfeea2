#include "fragdem/run/plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "fragdem/core/constants.hpp"
#include "fragdem/core/units.hpp"
#include "fragdem/io/json_file.hpp"
#include "fragdem/io/near_miss.hpp"
#include "fragdem/run/plot_fit.hpp"
#include "fragdem/run/plot_gnuplot.hpp"
#include "fragdem/run/plot_lab.hpp"
#include "fragdem/run/plot_quantities.hpp"
#include "fragdem/run/plot_render.hpp"
#include "fragdem/run/run_directory.hpp"
#include "fragdem/run/run_units.hpp"
#include "fragdem/run/sweep_csv.hpp"

namespace fragdem::run {
namespace {

namespace fs = std::filesystem;

constexpr int kOk = 0, kFailed = 1, kBadArguments = 2;
constexpr std::size_t kMaxRows = 200000;  // longer histories are thinned to about this many rows

std::optional<double> number(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  if (s.empty()) return std::nullopt;
  if (s.front() == '+') s.remove_prefix(1);
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

std::vector<double> column_values(const CsvTable& t, int column) {
  std::vector<double> v;
  const std::size_t stride =
      t.rows.size() > kMaxRows ? (t.rows.size() + kMaxRows - 1) / kMaxRows : 1;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (r % stride != 0 && r + 1 != t.rows.size()) continue;
    v.push_back(number(t.rows[r][static_cast<std::size_t>(column)]).value_or(kNaN));
  }
  return v;
}

// Converts `values` in place by unit_factor; false (after saying why) when it cannot.
bool convert(std::vector<double>& values, std::string& unit, const std::string& column,
             const std::string& to, const char* option) {
  if (to.empty()) return true;
  const auto factor = unit_factor(column, unit, to, option);
  if (!factor) {
    std::cerr << "fragdem plot: " << factor.error() << "\n";
    return false;
  }
  for (double& v : values) v *= factor.value();
  unit = to;
  return true;
}

// "material[0].friction" -> "material_0_friction": a column name as part of a file name.
std::string file_part(const std::string& name) {
  std::string s;
  for (char c : name) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '-';
    if (keep)
      s += c;
    else if (!s.empty() && s.back() != '_')
      s += '_';
  }
  while (!s.empty() && s.back() == '_') s.pop_back();
  return s.empty() ? "column" : s;
}

std::string column_list(const std::vector<std::string>& columns) {
  std::string s;
  for (const auto& c : columns) s += (s.empty() ? "" : ", ") + c;
  return s;
}

int unknown_column(const std::string& name, const std::string& file,
                   const std::vector<std::string>& columns) {
  std::cerr << fmt::format("fragdem plot: no column `{}` in {}{}; columns: {}\n", name, file,
                           io::did_you_mean(name, columns), column_list(columns));
  return kBadArguments;
}

// Range and tics of a log axis over `values`: gnuplot labels only whole decades, which a
// narrow sweep (0.8 to 1 mm) may not reach.
std::string log_axis(const std::string& axis, const std::vector<double>& values) {
  const auto [lo_it, hi_it] = std::minmax_element(values.begin(), values.end());
  const double lo = *lo_it, hi = *hi_it;
  const double pad = hi > lo ? std::pow(hi / lo, 0.06) : 1.2;
  std::string tics;
  constexpr int kTics = 5;
  for (int i = 0; i < kTics; ++i) {
    const double v = hi > lo ? lo * std::pow(hi / lo, i / double(kTics - 1)) : lo;
    tics += fmt::format("{}'{:.3g}' {:.17g}", i ? ", " : "", v, v);
    if (hi <= lo) break;
  }
  return fmt::format("set {0}range [{1:.17g}:{2:.17g}]\nset {0}tics ({3})\nset m{0}tics default\n",
                     axis, lo / pad, hi * pad, tics);
}

// Whether y rises with x: the y of the largest x above that of the smallest.
bool rising(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() < 2) return true;
  const auto lo = std::min_element(x.begin(), x.end()) - x.begin();
  const auto hi = std::max_element(x.begin(), x.end()) - x.begin();
  return y[static_cast<std::size_t>(hi)] >= y[static_cast<std::size_t>(lo)];
}

// A fixed range around a column whose values are all equal (gnuplot would warn of an empty
// range); nothing otherwise.
std::string constant_axis(const std::string& axis, const std::vector<double>& values) {
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  if (*lo != *hi) return "";
  const double d = *lo != 0 ? 0.05 * std::abs(*lo) : 1.0;
  return fmt::format("set {}range [{:.17g}:{:.17g}]\n", axis, *lo - d, *lo + d);
}

// The figure's files: --out (its PNG's name) when it names the only figure, else DIR/NAME.
std::string figure_path(const PlotRequest& r, const fs::path& dir, const std::string& name) {
  return r.out.empty() ? (dir / name).string() : figure_stem(r.out);
}

// An axis label: --xlabel/--ylabel when given; the quantity and the unit asked for (--x-unit)
// or found; the column's own name with its unit for a column the table does not know.
std::string axis_label(const std::string& given, const std::string& column, const std::string& unit,
                       const std::string& test = "") {
  if (!given.empty()) return given;
  const std::string name = quantity_name(column, test);
  return unit.empty() || unit == "1" ? name : fmt::format("{} [{}]", name, unit);
}

// The SI values of a known column in the unit that reads best, when no unit was asked for.
void auto_unit(std::vector<double>& values, std::string& unit, const std::string& column,
               const std::string& asked, const std::string& test = "") {
  if (!asked.empty() || quantity_si_unit(column).empty()) return;
  if (!unit.empty() && unit != quantity_si_unit(column)) return;  // not SI: keep it
  const auto a = display_axis(column, values, test);
  for (double& v : values) v *= a.factor;
  unit = a.unit;
}

int plot_run(const PlotRequest& r, const fs::path& dir, const std::string& gnuplot) {
  const CsvTable t = read_csv((dir / "history.csv").string());
  const auto units = history_units(t.header);
  const auto unit = [&](const std::string& c) { return units.value(c, std::string()); };
  const auto run_json = io::read_json(dir / "run.json").value_or(nlohmann::json::object());
  std::string name = dir.filename().string();
  if (name.empty() || name == ".") name = fs::absolute(dir).parent_path().filename().string();
  if (run_json.is_object() && run_json.contains("name") && run_json["name"].is_string() &&
      !run_json["name"].get<std::string>().empty())
    name = run_json["name"].get<std::string>();
  std::string test;
  if (run_json.is_object() && run_json.contains("scenario") && run_json["scenario"].is_object() &&
      run_json["scenario"].contains("lab") && run_json["scenario"]["lab"].is_object() &&
      run_json["scenario"]["lab"].value("test", std::string()) != "none")
    test = run_json["scenario"]["lab"].value("test", std::string());
  if (t.rows.empty()) {
    std::cerr << "fragdem plot: " << (dir / "history.csv").string() << " has no rows to plot\n";
    return kFailed;
  }
  const std::string title = r.title.empty() ? name : r.title;

  std::vector<Figure> figures;
  if (!r.x.empty() || !r.y.empty()) {
    if (r.y.empty()) {
      std::cerr << "fragdem plot: --x needs --y COLUMN too (the quantity to plot)\n";
      return kBadArguments;
    }
    const std::string x = r.x.empty() ? "time" : r.x;
    for (const auto& c : {x, r.y})
      if (t.column(c) < 0) return unknown_column(c, (dir / "history.csv").string(), t.header);
    std::vector<double> xv = column_values(t, t.column(x)), yv = column_values(t, t.column(r.y));
    std::string xu = unit(x), yu = unit(r.y);
    if (!convert(xv, xu, x, r.x_unit, "--x-unit") || !convert(yv, yu, r.y, r.y_unit, "--y-unit"))
      return kBadArguments;
    auto_unit(xv, xu, x, r.x_unit, test);
    auto_unit(yv, yu, r.y, r.y_unit, test);
    Figure f{figure_path(r, dir, file_part(r.y) + "_vs_" + file_part(x)), ""};
    f.body = gnuplot_datablock("d", {xv, yv}) +
             plot_commands(title, axis_label(r.xlabel, x, xu, test),
                           axis_label(r.ylabel, r.y, yu, test)) +
             (r.y_from_zero ? "set yrange [0:*]\n" : "") +
             fmt::format("plot $d using 1:2 with lines lw 2 lc rgb '#1f4e9c' title {}\n",
                         gnuplot_quote(quantity_name(r.y, test)));
    figures.push_back(std::move(f));
    return render(figures, gnuplot);
  }

  // A preset's figures; without a preset, the energy terms against time.
  std::optional<std::vector<Figure>> lab;
  try {
    lab = lab_figures(dir, t, run_json, r);
  } catch (const PlotUnitError& e) {
    std::cerr << "fragdem plot: " << e.what() << "\n";
    return kBadArguments;
  }
  if (lab) {
    figures = std::move(*lab);
  } else {
    const int time = t.column("time");
    if (time < 0) return unknown_column("time", (dir / "history.csv").string(), t.header);
    std::vector<std::vector<double>> columns{column_values(t, time)};
    std::string tu = unit("time");
    if (!convert(columns[0], tu, "time", r.x_unit, "--x-unit")) return kBadArguments;
    auto_unit(columns[0], tu, "time", r.x_unit);
    std::vector<std::string> present;
    for (const char* c :
         {"kinetic_energy", "strain_energy", "friction_dissipated", "damping_dissipated",
          "boundary_work", "gravity_work", "bond_strain_energy", "bond_breakage_energy"}) {
      const int k = t.column(c);
      if (k < 0) continue;
      const auto v = column_values(t, k);
      if (std::all_of(v.begin(), v.end(), [](double e) { return e == 0 || !std::isfinite(e); }))
        continue;
      columns.push_back(v);
      present.emplace_back(c);
    }
    if (present.empty()) {
      std::cerr << "fragdem plot: " << (dir / "history.csv").string()
                << " has no non-zero energy column (kinetic_energy, strain_energy, ...)\n";
      return kFailed;
    }
    // One unit for every curve: that of the largest.
    std::vector<double> all;
    for (std::size_t k = 1; k < columns.size(); ++k)
      all.insert(all.end(), columns[k].begin(), columns[k].end());
    std::string eu = "J";
    double factor = 1;
    if (!r.y_unit.empty()) {
      const auto f = unit_factor("energy", "J", r.y_unit, "--y-unit");
      if (!f) {
        std::cerr << "fragdem plot: " << f.error() << "\n";
        return kBadArguments;
      }
      factor = f.value();
      eu = r.y_unit;
    } else {
      const auto a = display_axis("kinetic_energy", all);
      factor = a.factor;
      eu = a.unit;
    }
    std::string plot;
    for (std::size_t k = 1; k < columns.size(); ++k) {
      for (double& v : columns[k]) v *= factor;
      plot += fmt::format("{}$d using 1:{} with lines lw 2 title {}", plot.empty() ? "plot " : ", ",
                          k + 1, gnuplot_quote(quantity_name(present[k - 1])));
    }
    Figure f{(dir / "energy").string(), ""};
    f.body = gnuplot_datablock("d", columns) +
             plot_commands(title, axis_label(r.xlabel, "time", tu),
                           r.ylabel.empty() ? fmt::format("energy [{}]", eu) : r.ylabel) +
             (r.y_from_zero ? "set yrange [0:*]\n" : "") + plot + "\n";
    figures.push_back(std::move(f));
  }
  if (figures.empty()) {
    std::cerr << "fragdem plot: " << dir.string()
              << ": the run has none of its preset's columns to plot\n";
    return kFailed;
  }
  if (!r.xlabel.empty() || !r.ylabel.empty()) {
    // --xlabel/--ylabel over a preset's labels: set just before its plot line.
    for (auto& f : figures) {
      const auto at = f.body.rfind("\nplot ");
      std::string labels;
      if (!r.xlabel.empty()) labels += "set xlabel " + gnuplot_quote(r.xlabel) + "\n";
      if (!r.ylabel.empty()) labels += "set ylabel " + gnuplot_quote(r.ylabel) + "\n";
      if (at != std::string::npos) f.body.insert(at + 1, labels);
    }
  }
  if (!r.out.empty()) {
    if (figures.size() != 1) {
      std::cerr << fmt::format(
          "fragdem plot: --out names one figure, but {} are drawn here; add --y COLUMN\n",
          figures.size());
      return kBadArguments;
    }
    figures.front().stem = figure_stem(r.out);
  }
  const int code = render(figures, gnuplot);
  // Figures drawn into a run's folder are the run's outputs: `run --overwrite` removes them.
  if (fs::exists(dir / kManifestName)) {
    OutputManifest manifest(dir);
    for (const auto& f : figures)
      for (const char* ext : kFigureFormats)
        if (fs::exists(f.stem + ext) && fs::path(f.stem).parent_path() == dir)
          manifest.add(f.stem + ext);
  }
  return code;
}

// The values of a summary column as numbers to plot: plain numbers as they are; quantity
// strings in their common unit ("0.2 mm" -> 0.2, unit mm) or else in SI; booleans as 0/1.
struct Axis {
  std::vector<double> values;  // NaN where a cell is empty or not a number
  std::string unit;
  bool ok = true;
};

Axis axis_values(const std::vector<std::string>& cells) {
  Axis a;
  bool numbers = true, booleans = true, same_unit = true, quantities = true;
  std::optional<std::string> common_unit;
  std::optional<Dimension> common_dim;
  for (const auto& c : cells) {
    if (c.empty()) continue;
    numbers = numbers && number(c).has_value();
    booleans = booleans && (c == "true" || c == "false");
    const auto q = parse_quantity(c);
    quantities = quantities && q.ok() && (!common_dim || *common_dim == q.value().dimension);
    if (q.ok() && !common_dim) common_dim = q.value().dimension;
    const auto space = c.find(' ');
    const std::string u = space == std::string::npos ? "" : c.substr(space + 1);
    same_unit = same_unit && q.ok() && number(c.substr(0, space)).has_value() &&
                (!common_unit || *common_unit == u);
    if (!common_unit) common_unit = u;
  }
  for (const auto& c : cells) {
    if (c.empty()) {
      a.values.push_back(kNaN);
    } else if (numbers) {
      a.values.push_back(*number(c));
    } else if (booleans) {
      a.values.push_back(c == "true" ? 1.0 : 0.0);
    } else if (same_unit) {
      a.values.push_back(*number(c.substr(0, c.find(' '))));
    } else if (quantities) {
      a.values.push_back(parse_quantity(c).value().value);
    } else {
      a.ok = false;
      return a;
    }
  }
  if (!numbers && !booleans)
    a.unit = same_unit ? common_unit.value_or("") : common_dim ? si_unit(*common_dim) : "";
  return a;
}

// The units of a sweep's plain-number columns named by --x/--y with a unit asked for, to check
// that unit: wall_seconds is a time; a results column's unit comes from "results_units" in the
// completed runs' run.json, merged until every column asked about is found (a key may be
// missing from some runs, e.g. bonds_broken_<type>).  A column left out (the run folders gone,
// or older than that list) is taken as SI of the unit asked for, unchecked.
nlohmann::json sweep_column_units(const fs::path& dir, const CsvTable& t,
                                  const std::vector<std::size_t>& completed,
                                  const std::vector<std::string>& wanted) {
  nlohmann::json units = nlohmann::json::object();
  std::size_t missing = 0;
  for (const auto& c : wanted) {
    if (c == "wall_seconds")
      units[c] = "s";
    else if (!c.empty())
      ++missing;
  }
  // The point's folder: the `dir` column, or run_<index> in a summary written before it.
  const int run = t.column("run"), folder = t.column("dir");
  for (std::size_t k = 0; k < completed.size() && missing > 0; ++k) {
    const auto& row = t.rows[completed[k]];
    fs::path point;
    if (folder >= 0) {
      point = row[static_cast<std::size_t>(folder)];
    } else if (const auto index = number(row[static_cast<std::size_t>(run)])) {
      point = run_dir_name(static_cast<int>(*index));
    } else {
      continue;
    }
    const auto j = io::read_json(dir / point / "run.json");
    if (!j || !j->is_object() || !j->contains("results_units") ||
        !(*j)["results_units"].is_object())
      continue;
    for (const auto& c : wanted)
      if (!c.empty() && !units.contains(c) && (*j)["results_units"].contains(c)) {
        units[c] = (*j)["results_units"][c];
        --missing;
      }
  }
  return units;
}

int plot_sweep(const PlotRequest& r, const fs::path& dir, const std::string& gnuplot) {
  const std::string file = (dir / "summary.csv").string();
  const CsvTable t = read_csv(file);
  const auto& h = t.header;
  const int seed = t.column("seed"), wall = t.column("wall_seconds"), status = t.column("status");
  if (h.empty() || h.front() != "run" || seed < 1 || wall < seed || status < 0 ||
      h.back() != "error") {
    std::cerr << "fragdem plot: " << file << " is not a summary written by `fragdem sweep`\n";
    return kBadArguments;
  }
  const int first_swept = t.column("dir") == 1 ? 2 : 1;  // summaries before the dir column: 1
  std::vector<std::string> xs(h.begin() + first_swept, h.begin() + seed);
  std::vector<std::string> ys(h.begin() + wall + 1, h.end() - 1);
  if (ys.empty()) ys = {"wall_seconds"};  // a sweep of plain scenarios: the cost of each run
  if (!r.x.empty()) {
    if (t.column(r.x) < 0) return unknown_column(r.x, file, h);
    xs = {r.x};
  }
  if (!r.y.empty()) {
    if (t.column(r.y) < 0) return unknown_column(r.y, file, h);
    ys = {r.y};
  }
  if (xs.empty()) {
    std::cerr << "fragdem plot: the sweep has no swept parameters; give --x COLUMN\n";
    return kBadArguments;
  }
  const auto model = parse_fit_model(r.fit);
  if (!model) {
    std::cerr << "fragdem plot: --fit " << r.fit << ": expected none, linear, power or quadratic\n";
    return kBadArguments;
  }
  // A summary's results are plain numbers (SI by the run.json contract): the unit asked for
  // is taken to be of their dimension, so it must name the one column it is meant for.
  if ((!r.x_unit.empty() && r.x.empty()) || (!r.y_unit.empty() && r.y.empty())) {
    std::cerr << "fragdem plot: --x-unit needs --x COLUMN and --y-unit --y COLUMN for a sweep "
                 "(the unit is for that column)\n";
    return kBadArguments;
  }
  if (r.y_from_zero && *model == FitModel::kPower) {
    std::cerr << "fragdem plot: --y-from-zero cannot be drawn on the log axes of --fit power\n";
    return kBadArguments;
  }
  std::vector<std::size_t> completed;
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    if (t.rows[i][static_cast<std::size_t>(status)] == "completed") completed.push_back(i);
  if (completed.empty()) {
    std::cerr << "fragdem plot: " << file << " has no completed runs to plot\n";
    return kFailed;
  }
  const auto cells = [&](const std::string& column) {
    std::vector<std::string> v;
    for (std::size_t i : completed)
      v.push_back(t.rows[i][static_cast<std::size_t>(t.column(column))]);
    return v;
  };

  // Units to check --x-unit/--y-unit against; without them the columns keep their own labels.
  const nlohmann::json units = sweep_column_units(
      dir, t, completed, {r.x_unit.empty() ? "" : r.x, r.y_unit.empty() ? "" : r.y});
  const auto known_unit = [&](const std::string& column) {
    return units.value(column, std::string());
  };
  std::vector<Figure> figures;
  nlohmann::json fits = nlohmann::json::array();
  const bool power = *model == FitModel::kPower;
  // Without --x/--y, what varies against what varies: a swept key held at one value, or a
  // result that every run shares (a constant such as kappa), makes no figure.
  const auto varies = [&](const std::string& column) {
    const auto v = cells(column);
    return std::any_of(v.begin(), v.end(), [&](const std::string& c) { return c != v.front(); });
  };
  if (r.x.empty()) std::erase_if(xs, [&](const std::string& c) { return !varies(c); });
  if (r.y.empty()) std::erase_if(ys, [&](const std::string& c) { return !varies(c); });
  if (xs.empty() || ys.empty()) {
    std::cerr << "fragdem plot: in " << file << " nothing varies "
              << (xs.empty() ? "among the swept keys" : "in the results")
              << "; name the columns with --x and --y\n";
    return kFailed;
  }
  for (const auto& x : xs) {
    Axis ax = axis_values(cells(x));
    if (!ax.ok) {
      std::cerr << "fragdem plot: cannot plot against `" << x << "`: its values are not numbers\n";
      continue;
    }
    if (ax.unit.empty() && !r.x_unit.empty()) ax.unit = known_unit(x);
    if (!convert(ax.values, ax.unit, x, r.x_unit, "--x-unit")) return kBadArguments;
    for (const auto& y : ys) {
      if (y == x) continue;
      Axis ay = axis_values(cells(y));
      if (!ay.ok) {
        std::cerr << "fragdem plot: cannot plot `" << y << "`: its values are not numbers\n";
        continue;
      }
      if (ay.unit.empty() && !r.y_unit.empty()) ay.unit = known_unit(y);
      if (!convert(ay.values, ay.unit, y, r.y_unit, "--y-unit")) return kBadArguments;
      std::vector<double> px, py;
      std::size_t dropped = 0;
      for (std::size_t i = 0; i < ax.values.size(); ++i) {
        if (!std::isfinite(ax.values[i]) || !std::isfinite(ay.values[i])) continue;
        if (power && (ax.values[i] <= 0 || ay.values[i] <= 0)) {
          ++dropped;
          continue;
        }
        px.push_back(ax.values[i]);
        py.push_back(ay.values[i]);
      }
      if (dropped)
        std::cerr << fmt::format(
            "fragdem plot: {} vs {}: {} point{} with x <= 0 or y <= 0 left out of the "
            "log-log power plot\n",
            y, x, dropped, dropped == 1 ? "" : "s");
      if (px.empty()) {
        std::cerr << "fragdem plot: " << y << " vs " << x << ": no completed run has both values\n";
        continue;
      }
      if (ay.unit.empty() && r.y_unit.empty() && quantity_si_unit(y) != "" &&
          quantity_si_unit(y) != "1") {
        // a result in SI: drawn in the unit that reads best (the fit's coefficients follow)
        const auto a = display_axis(y, ay.values);
        for (double& v : ay.values) v *= a.factor;
        for (double& v : py) v *= a.factor;
        ay.unit = a.unit;
      }
      Figure f{(dir / (file_part(y) + "_vs_" + file_part(x))).string(), ""};
      f.body = gnuplot_datablock("d", {px, py}) +
               plot_commands(r.title.empty() ? fmt::format("{} against {} ({} completed run{})",
                                                           quantity_name(y), quantity_name(x),
                                                           px.size(), px.size() == 1 ? "" : "s")
                                             : r.title,
                             axis_label(r.xlabel, x, ax.unit), axis_label(r.ylabel, y, ay.unit)) +
               // The key in the upper corner the points leave free: left for a rising trend.
               fmt::format(
                   "set samples 400\nset key top {} box opaque Left reverse\nset autoscale fix\n",
                   rising(px, py) ? "left" : "right") +
               fmt::format("set offsets graph 0.05, graph 0.05, graph 0.08, graph {}\n",
                           r.y_from_zero ? 0 : 0.08);  // no margin below a y axis that starts at 0
      if (power)
        f.body += "set logscale xy\n" + log_axis("x", px) + log_axis("y", py);
      else
        f.body += constant_axis("x", px) + constant_axis("y", py) +
                  (r.y_from_zero ? "set yrange [0:*]\n" : "");
      std::string plot = "plot $d using 1:2 with points pt 7 ps 1.5 title 'runs'";
      nlohmann::json record = {{"x", x},
                               {"y", y},
                               {"x_unit", ax.unit},
                               {"y_unit", ay.unit},
                               {"model", fit_model_name(*model)},
                               {"points", px.size()},
                               {"figure", f.stem}};
      if (*model != FitModel::kNone) {
        const auto fit = fit_curve(*model, px, py);
        if (fit) {
          const FitResult& fr = fit.value();
          nlohmann::json coefficients = nlohmann::json::object();
          std::string line = fmt::format("fit x={} y={} model={}", x, y, fit_model_name(*model));
          const auto names = fr.coefficient_names();
          for (std::size_t c = 0; c < names.size(); ++c) {
            coefficients[names[c]] = fr.coefficients[c];
            line += fmt::format(" {}={:.10g}", names[c], fr.coefficients[c]);
          }
          line += fmt::format(" r2={:.10g} n={}", fr.r_squared, fr.points);
          if (!ax.unit.empty()) line += " x_unit=" + ax.unit;
          if (!ay.unit.empty()) line += " y_unit=" + ay.unit;
          std::cout << line << "\n";
          record["coefficients"] = coefficients;
          record["equation"] = fr.equation();
          record["r_squared"] = fr.r_squared;
          f.body += "f(x) = " + fr.gnuplot_expression() + "\n";
          plot += fmt::format(
              ", f(x) with lines lw 2 title {}",
              gnuplot_quote(fmt::format("{} fit: {}, R^2 = {:.6f}", fit_model_name(*model),
                                        fr.equation(), fr.r_squared)));
        } else {
          std::cerr << fmt::format("fragdem plot: no {} fit of {} vs {}: {}\n",
                                   fit_model_name(*model), y, x, fit.error());
          record["error"] = fit.error();
        }
      }
      f.body += plot + "\n";
      figures.push_back(std::move(f));
      fits.push_back(std::move(record));
    }
  }
  if (figures.empty()) {
    std::cerr << "fragdem plot: nothing to plot in " << file << "\n";
    return kFailed;
  }
  if (!r.out.empty()) {
    if (figures.size() != 1) {
      std::cerr << fmt::format(
          "fragdem plot: --out names one figure, but {} are drawn here; add --x and --y\n",
          figures.size());
      return kBadArguments;
    }
    figures.front().stem = figure_stem(r.out);
    fits.front()["figure"] = figures.front().stem;
  }
  // Fits are kept per figure: this call's replace those of the same figure, the others stay.
  nlohmann::json kept = nlohmann::json::array();
  if (const auto old = io::read_json(dir / "fits.json");
      old && old->contains("fits") && (*old)["fits"].is_array())
    for (const auto& e : (*old)["fits"])
      if (std::none_of(fits.begin(), fits.end(), [&](const nlohmann::json& n) {
            return n.value("figure", std::string()) == e.value("figure", std::string("?"));
          }))
        kept.push_back(e);
  for (auto& e : fits) kept.push_back(std::move(e));
  io::write_json_atomic((dir / "fits.json").string(), {{"summary", file}, {"fits", kept}});
  return render(figures, gnuplot);
}

}  // namespace

int plot_dir(const PlotRequest& request) {
  const fs::path dir(request.dir);
  const bool sweep = fs::exists(dir / "summary.csv");
  const bool run = fs::exists(dir / "history.csv");
  if (!sweep && !run) {
    std::cerr << "fragdem plot: " << request.dir
              << " holds neither history.csv (a run) nor summary.csv (a sweep)\n";
    return kBadArguments;
  }
  const auto gnuplot = find_gnuplot();
  if (!gnuplot) {
    std::cerr << "gnuplot not found: install gnuplot-nox (scripts/setup does)\n";
    return kFailed;
  }
  try {
    return sweep ? plot_sweep(request, dir, *gnuplot) : plot_run(request, dir, *gnuplot);
  } catch (const std::exception& e) {
    std::cerr << "fragdem plot: " << e.what() << "\n";
    return kFailed;
  }
}

}  // namespace fragdem::run
