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
#include "fragdem/run/run_units.hpp"
#include "fragdem/run/sweep_csv.hpp"

namespace fragdem::run {
namespace {

namespace fs = std::filesystem;

constexpr int kOk = 0, kFailed = 1, kBadArguments = 2;
constexpr std::size_t kMaxRows = 200000;  // longer histories are thinned to about this many rows

struct Figure {
  std::string path;
  std::string body;  // gnuplot commands after the terminal is opened
};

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

std::string label(const std::string& name, const std::string& unit) {
  return unit.empty() || unit == "1" ? name : fmt::format("{} [{}]", name, unit);
}

// The factor that takes a column's values from `from` (its unit: empty for a column whose unit
// is not known, read as SI of the unit asked for; "1" for a count or ratio) to the unit asked
// for by `option` (--x-unit/--y-unit), or why it cannot.
Parsed<double> unit_factor(const std::string& column, const std::string& from,
                           const std::string& to, const char* option) {
  const auto target = parse_unit(to);
  if (!target) return Parsed<double>::failure(fmt::format("{} {}: {}", option, to, target.error()));
  Quantity source{1.0, target.value().dimension};  // plain numbers: SI of the asked dimension
  if (from == "1") {
    source = Quantity{1.0, Dimension{}};
  } else if (!from.empty()) {
    const auto f = parse_unit(from);
    if (!f)
      return Parsed<double>::failure(
          fmt::format("column `{}`: unit {}: {}", column, from, f.error()));
    source = f.value();
  }
  if (source.dimension != target.value().dimension)
    return Parsed<double>::failure(fmt::format("{} {}: column `{}` is {} ({}), not {}", option, to,
                                               column, describe(source.dimension), from,
                                               describe(target.value().dimension)));
  return Parsed<double>::success(source.value / target.value().value);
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

std::string plot_commands(const std::string& title, const std::string& xlabel,
                          const std::string& ylabel) {
  return fmt::format(
      "set title {}\nset xlabel {}\nset ylabel {}\nset grid\nset key top left box opaque\n",
      gnuplot_quote(title), gnuplot_quote(xlabel), gnuplot_quote(ylabel));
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

// A fixed range around a column whose values are all equal (gnuplot would warn of an empty
// range); nothing otherwise.
std::string constant_axis(const std::string& axis, const std::vector<double>& values) {
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  if (*lo != *hi) return "";
  const double d = *lo != 0 ? 0.05 * std::abs(*lo) : 1.0;
  return fmt::format("set {}range [{:.17g}:{:.17g}]\n", axis, *lo - d, *lo + d);
}

// Draws the figures with one gnuplot process and checks that each PNG was written.
int render(const std::vector<Figure>& figures, const std::string& gnuplot) {
  std::string script;
  for (const auto& f : figures) {
    std::error_code ec;
    fs::remove(f.path, ec);
    if (const auto parent = fs::path(f.path).parent_path(); !parent.empty())
      fs::create_directories(parent, ec);
    script += "reset\n" + gnuplot_png(f.path) + f.body + "unset output\n";
  }
  if (const std::string err = run_gnuplot(gnuplot, script); !err.empty()) {
    std::cerr << "fragdem plot: " << err << "\n";
    return kFailed;
  }
  int code = kOk;
  for (const auto& f : figures) {
    std::error_code ec;
    if (!fs::exists(f.path, ec) || fs::file_size(f.path, ec) == 0) {
      std::cerr << "fragdem plot: gnuplot did not write " << f.path << "\n";
      code = kFailed;
    } else {
      std::cout << "wrote " << f.path << "\n";
    }
  }
  return code;
}

// The figure path: --out when it names the only figure, else DIR/NAME.
std::string figure_path(const PlotRequest& r, const fs::path& dir, const std::string& name) {
  return r.out.empty() ? (dir / name).string() : r.out;
}

int plot_run(const PlotRequest& r, const fs::path& dir, const std::string& gnuplot) {
  const CsvTable t = read_csv((dir / "history.csv").string());
  const auto units = history_units(t.header);
  const auto unit = [&](const std::string& c) { return units.value(c, std::string()); };
  const auto run_json = io::read_json(dir / "run.json");
  std::string name = dir.filename().string();
  if (name.empty() || name == ".") name = fs::absolute(dir).parent_path().filename().string();
  if (run_json && run_json->is_object() && run_json->contains("name") &&
      (*run_json)["name"].is_string() && !(*run_json)["name"].get<std::string>().empty())
    name = (*run_json)["name"].get<std::string>() + " (" + name + ")";
  if (t.rows.empty()) {
    std::cerr << "fragdem plot: " << (dir / "history.csv").string() << " has no rows to plot\n";
    return kFailed;
  }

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
    Figure f{figure_path(r, dir, file_part(r.y) + "_vs_" + file_part(x) + ".png"), ""};
    f.body = gnuplot_datablock("d", {xv, yv}) +
             plot_commands(r.title.empty() ? name : r.title, label(x, xu), label(r.y, yu)) +
             (r.y_from_zero ? "set yrange [0:*]\n" : "") +
             fmt::format("plot $d using 1:2 with lines lw 2 title {}\n", gnuplot_quote(r.y));
    figures.push_back(std::move(f));
    return render(figures, gnuplot);
  }

  // The default figures: --x-unit sets the displacement (default mm) or time axis, --y-unit the
  // force or energy axis; the broken-bonds figure keeps its count.
  if (!r.title.empty()) name = r.title;
  const std::string y_range = r.y_from_zero ? "set yrange [0:*]\n" : "";
  const int disp = t.column("lab.platen_displacement");
  const int force = t.column("lab.platen_force");
  const int broken = t.column("lab.broken_bonds");
  if (disp >= 0 && force >= 0) {
    std::vector<double> xv = column_values(t, disp), yv = column_values(t, force);
    std::string xu = unit("lab.platen_displacement"), yu = unit("lab.platen_force");
    // The peak marker goes through the same conversion as its curve (run.json is in SI).
    // A crush test reports its first peak (seed ch. 3), a Brazilian or uniaxial test its peak.
    std::vector<double> peak_x, peak_y;
    std::string peak_name;
    if (run_json && run_json->is_object() && run_json->contains("results")) {
      const auto& res = (*run_json)["results"];
      const std::string key = res.contains("first_peak_force") ? "first_peak_force" : "peak_force";
      if (res.is_object() && res.contains(key) && res.contains("displacement_at_peak") &&
          res[key].is_number() && res["displacement_at_peak"].is_number()) {
        peak_x = {res["displacement_at_peak"].get<double>()};
        peak_y = {res[key].get<double>()};
        peak_name = key == "peak_force" ? "peak" : "first peak";
      }
    }
    std::string pxu = xu, pyu = yu;
    const std::string x_to = r.x_unit.empty() ? "mm" : r.x_unit;
    if (!convert(xv, xu, "lab.platen_displacement", x_to, "--x-unit") ||
        !convert(yv, yu, "lab.platen_force", r.y_unit, "--y-unit") ||
        !convert(peak_x, pxu, "lab.platen_displacement", x_to, "--x-unit") ||
        !convert(peak_y, pyu, "lab.platen_force", r.y_unit, "--y-unit"))
      return kBadArguments;
    const std::string xlabel = fmt::format("platen displacement [{}]", xu);
    Figure f{(dir / "force_displacement.png").string(), ""};
    f.body = gnuplot_datablock("d", {xv, yv}) +
             plot_commands(name, xlabel, fmt::format("platen force [{}]", yu)) + y_range;
    std::string plot = "plot $d using 1:2 with lines lw 2 title 'platen force'";
    if (!peak_x.empty()) {
      f.body += gnuplot_datablock("peak", {peak_x, peak_y});
      plot += fmt::format(", $peak using 1:2 with points pt 7 ps 2 lc rgb 'red' title {}",
                          gnuplot_quote(fmt::format("{}: {:.4g} {} at {:.4g} {}", peak_name,
                                                    peak_y[0], yu, peak_x[0], xu)));
    }
    f.body += plot + "\n";
    figures.push_back(std::move(f));
    if (broken >= 0) {
      Figure b{(dir / "broken_bonds.png").string(), ""};
      b.body = gnuplot_datablock("d", {xv, column_values(t, broken)}) +
               plot_commands(name, xlabel, "broken bonds") + y_range +
               "plot $d using 1:2 with steps lw 2 title 'broken bonds'\n";
      figures.push_back(std::move(b));
    }
  } else {
    const int time = t.column("time");
    if (time < 0) return unknown_column("time", (dir / "history.csv").string(), t.header);
    std::vector<std::vector<double>> columns{column_values(t, time)};
    std::string tu = unit("time"), eu = "J";
    if (!convert(columns[0], tu, "time", r.x_unit, "--x-unit")) return kBadArguments;
    std::string plot;
    for (const char* c : {"kinetic_energy", "strain_energy", "friction_dissipated",
                          "damping_dissipated", "boundary_work"}) {
      const int k = t.column(c);
      if (k < 0) continue;
      columns.push_back(column_values(t, k));
      eu = unit(c);
      if (!convert(columns.back(), eu, c, r.y_unit, "--y-unit")) return kBadArguments;
      plot += fmt::format("{}$d using 1:{} with lines lw 2 title '{}'",
                          plot.empty() ? "plot " : ", ", columns.size(), c);
    }
    if (plot.empty()) {
      std::cerr << "fragdem plot: " << (dir / "history.csv").string()
                << " has none of the energy columns (kinetic_energy, strain_energy, ...)\n";
      return kFailed;
    }
    Figure f{(dir / "energy.png").string(), ""};
    f.body = gnuplot_datablock("d", columns) +
             plot_commands(name, fmt::format("time [{}]", tu), fmt::format("energy [{}]", eu)) +
             y_range + plot + "\n";
    figures.push_back(std::move(f));
  }
  if (!r.out.empty()) {
    if (figures.size() != 1) {
      std::cerr << fmt::format(
          "fragdem plot: --out names one figure, but {} are drawn here; add --y COLUMN\n",
          figures.size());
      return kBadArguments;
    }
    figures.front().path = r.out;
  }
  return render(figures, gnuplot);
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
  std::vector<std::string> xs(h.begin() + 1, h.begin() + seed);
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
      Figure f{(dir / (file_part(y) + "_vs_" + file_part(x) + ".png")).string(), ""};
      f.body =
          gnuplot_datablock("d", {px, py}) +
          plot_commands(r.title.empty() ? fmt::format("{} vs {} ({} completed run{})", y, x,
                                                      px.size(), px.size() == 1 ? "" : "s")
                                        : r.title,
                        label(x, ax.unit), label(y, ay.unit)) +
          "set samples 400\nset key tmargin center vertical nobox noopaque\nset autoscale fix\n" +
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
                               {"png", f.path}};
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
    figures.front().path = r.out;
    fits.front()["png"] = r.out;
  }
  io::write_json_atomic((dir / "fits.json").string(),
                        {{"summary", file}, {"model", fit_model_name(*model)}, {"fits", fits}});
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
