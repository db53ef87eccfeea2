#include "fragdem/run/plot_lab.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "fragdem/lab/protocols/oedometer_report.hpp"
#include "fragdem/measure/breakage_indices.hpp"
#include "fragdem/run/plot_gnuplot.hpp"
#include "fragdem/run/plot_quantities.hpp"

namespace fragdem::run {

namespace {

namespace fs = std::filesystem;

std::vector<double> column(const CsvTable& t, const std::string& name) {
  std::vector<double> v;
  const int c = t.column(name);
  if (c < 0) return v;
  for (const auto& row : t.rows) {
    double x = std::nan("");
    const auto& cell = row[static_cast<std::size_t>(c)];
    std::from_chars(cell.data(), cell.data() + cell.size(), x);
    v.push_back(x);
  }
  return v;
}

std::vector<double> scaled(std::vector<double> v, double factor) {
  for (double& x : v) x *= factor;
  return v;
}

double result(const nlohmann::json& run, const std::string& key) {
  if (!run.is_object() || !run.contains("results") || !run["results"].is_object() ||
      !run["results"].contains(key) || !run["results"][key].is_number())
    return std::nan("");
  return run["results"][key].get<double>();
}

struct Context {
  const fs::path& dir;
  const CsvTable& t;
  const nlohmann::json& run;
  const PlotRequest& r;
  std::string test, title;
  std::vector<Figure> figures;
};

// A line drawn over a curve: points in SI, its key title.
struct Overlay {
  std::vector<double> x, y;
  std::string title;
};

// One curve of y against x (history columns), with a point marked (peak) when finite.
void curve(Context& c, const std::string& file, const std::string& xcol, const std::string& ycol,
           double mark_x, double mark_y, const std::string& mark_name,
           const std::optional<Overlay>& overlay = std::nullopt) {
  const auto xs = column(c.t, xcol), ys = column(c.t, ycol);
  if (xs.empty() || ys.empty()) return;
  const auto ax = display_axis_in(xcol, xs, c.r.x_unit, "--x-unit", c.test);
  const auto ay = display_axis_in(ycol, ys, c.r.y_unit, "--y-unit", c.test);
  Figure f{(c.dir / file).string(), ""};
  f.body = gnuplot_datablock("d", {scaled(xs, ax.factor), scaled(ys, ay.factor)}) +
           plot_commands(c.title, ax.label(), ay.label()) +
           (c.r.y_from_zero ? "set yrange [0:*]\n" : "");
  std::string plot =
      fmt::format("plot $d using 1:2 with {} lw 2 lc rgb '#1f4e9c' title {}",
                  ycol == "lab.broken_bonds" ? "steps" : "lines", gnuplot_quote(ay.name));
  if (std::isfinite(mark_x) && std::isfinite(mark_y)) {
    f.body += gnuplot_datablock("m", {{mark_x * ax.factor}, {mark_y * ay.factor}});
    plot += fmt::format(
        ", $m using 1:2 with points pt 7 ps 1.6 lc rgb '#c0392b' title {}",
        gnuplot_quote(fmt::format("{}: {:.4g}{} at {:.4g}{}", mark_name, mark_y * ay.factor,
                                  ay.unit.empty() ? "" : " " + ay.unit, mark_x * ax.factor,
                                  ax.unit.empty() ? "" : " " + ax.unit)));
  }
  if (overlay) {
    f.body +=
        gnuplot_datablock("o", {scaled(overlay->x, ax.factor), scaled(overlay->y, ay.factor)});
    plot += fmt::format(", $o using 1:2 with lines lw 1.5 dt 2 lc rgb '#555555' title {}",
                        gnuplot_quote(overlay->title));
  }
  f.body += plot + "\n";
  c.figures.push_back(std::move(f));
}

void crush_figures(Context& c) {
  // A crush reports its first peak (seed ch. 3); a platen test of unknown kind its peak.
  const bool first = std::isfinite(result(c.run, "first_peak_force"));
  const double px = result(c.run, "displacement_at_peak"),
               pf = result(c.run, first ? "first_peak_force" : "peak_force");
  curve(c, "force_displacement", "lab.platen_displacement", "lab.platen_force", px, pf,
        first ? "first peak" : "peak");
  // The bonds broken by the first peak, against the displacement.
  curve(c, "broken_bonds", "lab.platen_displacement", "lab.broken_bonds", px,
        result(c.run, "broken_bonds_at_peak"), "at the first peak");
}

void brazilian_figures(Context& c) {
  const double px = result(c.run, "displacement_at_peak");
  curve(c, "tensile_stress_displacement", "lab.platen_displacement", "lab.stress", px,
        result(c.run, "strength"), "BTS");
  curve(c, "force_displacement", "lab.platen_displacement", "lab.platen_force", px,
        result(c.run, "peak_force"), "peak");
  curve(c, "broken_bonds", "lab.platen_displacement", "lab.broken_bonds", std::nan(""),
        std::nan(""), "");
}

void uniaxial_figures(Context& c) {
  const auto strain = column(c.t, "lab.strain"), stress = column(c.t, "lab.stress");
  const double ucs = result(c.run, "strength"), at = result(c.run, "strain_at_peak");
  // E50: the secant modulus to the first point of the loading branch at half the peak, drawn
  // from the origin to the peak stress.
  std::optional<Overlay> secant;
  if (std::isfinite(ucs) && ucs > 0)
    for (std::size_t k = 0; k < strain.size() && k < stress.size(); ++k)
      if (stress[k] >= 0.5 * ucs && strain[k] > 0) {
        const double e50 = stress[k] / strain[k];
        secant = Overlay{{0.0, ucs / e50},
                         {0.0, ucs},
                         fmt::format("secant modulus E50 = {:.3g} GPa", e50 / 1e9)};
        break;
      }
  curve(c, "stress_strain", "lab.strain", "lab.stress", at, ucs, "UCS", secant);
  curve(c, "broken_bonds", "lab.strain", "lab.broken_bonds", std::nan(""), std::nan(""), "");
}

// A PSD snapshot file (lab::assembly_psd_csv): its curve and its header's strain and time.
struct Snapshot {
  measure::Psd psd;
  double strain = std::nan(""), time = std::nan("");
};

std::optional<Snapshot> read_snapshot(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  try {
    Snapshot s{lab::psd_from_csv(text)};
    std::istringstream first(text.substr(0, text.find('\n')));
    std::string word;
    while (first >> word) {
      if (word == "strain") first >> s.strain;
      if (word == "time") first >> s.time;
    }
    return s;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

void oedometer_figures(Context& c) {
  const auto strain = column(c.t, "oedometer.axial_strain"),
             stress = column(c.t, "oedometer.axial_stress_top");
  const auto voids = column(c.t, "oedometer.void_ratio"), time = column(c.t, "time");
  if (strain.empty() || stress.empty()) return;
  curve(c, "stress_strain", "oedometer.axial_strain", "oedometer.axial_stress_top", std::nan(""),
        std::nan(""), "");
  const auto ay = display_axis("oedometer.axial_stress_top", stress);
  {  // e - log sigma: the compression curve, from a thousandth of the final stress on
    const double top = *std::max_element(stress.begin(), stress.end());
    std::vector<double> s, e;
    for (std::size_t k = 0; k < stress.size() && k < voids.size(); ++k)
      if (stress[k] > 1e-3 * top && std::isfinite(voids[k])) {
        s.push_back(stress[k] * ay.factor);
        e.push_back(voids[k]);
      }
    if (s.size() > 1) {
      Figure f{(c.dir / "void_ratio_log_stress").string(), ""};
      f.body = gnuplot_datablock("d", {s, e}) + plot_commands(c.title, ay.label(), "void ratio e") +
               "set logscale x\nset key top right\n" +
               "plot $d using 1:2 with lines lw 2 lc rgb '#1f4e9c' title 'compression'\n";
      c.figures.push_back(std::move(f));
    }
  }
  // PSD curves and breakage indices at the snapshots.
  const auto initial = read_snapshot(c.dir / "psd" / "initial.csv");
  if (!initial) return;
  std::vector<Snapshot> snaps;
  for (int k = 0;; ++k) {
    auto s = read_snapshot(c.dir / "psd" / fmt::format("psd_{}.csv", k));
    if (!s) break;
    snaps.push_back(std::move(*s));
  }
  {
    Figure f{(c.dir / "psd").string(), ""};
    std::string plot;
    const auto add = [&](const Snapshot& s, int n, const std::string& title) {
      std::vector<double> d, p;
      for (const auto& pt : s.psd.points()) {
        d.push_back(pt.size * 1e3);
        p.push_back(pt.percent_passing);
      }
      f.body += gnuplot_datablock(fmt::format("p{}", n), {d, p});
      plot += fmt::format("{}$p{} using 1:2 with lines lw 2 title {}",
                          plot.empty() ? "plot " : ", ", n, gnuplot_quote(title));
    };
    add(*initial, 0, "before compression");
    for (std::size_t k = 0; k < snaps.size(); ++k)
      add(snaps[k], static_cast<int>(k) + 1,
          fmt::format("axial strain {:.2f} %", 100 * snaps[k].strain));
    f.body += plot_commands(c.title, "particle size (volume-equivalent diameter) [mm]",
                            "mass passing [%]") +
              "set logscale x\nset yrange [0:100]\nset key top left\n" + plot + "\n";
    c.figures.push_back(std::move(f));
  }
  if (snaps.empty()) return;
  std::vector<double> s, br, b, b10;
  for (const auto& snap : snaps) {
    // The stress at the snapshot: the history row at or just before its time.
    double at = std::nan("");
    for (std::size_t k = 0; k < time.size(); ++k)
      if (time[k] <= snap.time) at = stress[k];
    try {
      const auto idx = measure::breakage_indices(initial->psd, snap.psd);
      s.push_back(at * ay.factor);
      br.push_back(idx.hardin.relative);
      b.push_back(idx.einav);
      b10.push_back(idx.lade_b10);
    } catch (const std::exception&) {
      // an index undefined for these PSDs (e.g. no mass above Hardin's cut-off): left out
    }
  }
  if (s.empty()) return;
  Figure f{(c.dir / "breakage_indices").string(), ""};
  f.body = gnuplot_datablock("d", {s, br, b, b10}) +
           plot_commands(c.title, ay.label(), "breakage index [-]") + "set yrange [0:*]\n" +
           "plot $d using 1:2 with linespoints lw 2 pt 7 title 'Hardin Br', $d using 1:3 with "
           "linespoints lw 2 pt 5 "
           "title 'Einav B', $d using 1:4 with linespoints lw 2 pt 9 title 'Lade B10'\n";
  c.figures.push_back(std::move(f));
}

}  // namespace

std::optional<std::vector<Figure>> lab_figures(const fs::path& dir, const CsvTable& history,
                                               const nlohmann::json& run_json,
                                               const PlotRequest& r) {
  std::string test;
  if (run_json.is_object() && run_json.contains("scenario") && run_json["scenario"].is_object() &&
      run_json["scenario"].contains("lab") && run_json["scenario"]["lab"].is_object() &&
      run_json["scenario"]["lab"].contains("test") &&
      run_json["scenario"]["lab"]["test"].is_string())
    test = run_json["scenario"]["lab"]["test"].get<std::string>();
  if (test.empty() || test == "none") {
    // A run folder without its scenario (an older run.json): the platen columns tell.
    if (history.column("lab.platen_force") < 0 || history.column("lab.platen_displacement") < 0)
      return std::nullopt;
    test = "platens";
  }
  Context c{dir, history, run_json, r, test, r.title, {}};
  if (c.title.empty() && run_json.contains("name") && run_json["name"].is_string())
    c.title = run_json["name"].get<std::string>();
  if (test == "single_grain_crush" || test == "shielding" || test == "platens")
    crush_figures(c);
  else if (test == "brazilian")
    brazilian_figures(c);
  else if (test == "uniaxial")
    uniaxial_figures(c);
  else if (test == "oedometer")
    oedometer_figures(c);
  return c.figures;
}

}  // namespace fragdem::run
