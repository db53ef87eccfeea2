// `fragdem plot DIR`: figures of a run directory (history.csv) or of a sweep directory
// (summary.csv), drawn by gnuplot (plot_gnuplot.hpp), each as PNG, SVG and PDF
// (plot_render.hpp), with axes labelled by quantity and unit (plot_quantities.hpp).
//   run:    a preset's figures (plot_lab.hpp); without a preset, energy (the energy terms
//           against time).  --x/--y: one figure of any two history columns.
//   sweep:  one figure per (swept column, results column) that both vary over the completed
//           rows, with a least-squares fit (plot_fit.hpp) whose equation and R^2 are in the key,
//           printed to stdout as `fit x=... y=... model=... a=... b=... r2=... n=...` and kept in
//           DIR/fits.json per figure (a later call replaces only its own figures' fits).
//   --x-unit/--y-unit convert a named column (--x/--y) to a unit of its dimension ("MPa" for a
//   strength in Pa): a history column from its known unit, a swept column of quantity strings
//   from its own, a sweep's results (plain numbers, SI by the run.json contract) from SI of the
//   unit asked for; the fit's coefficients are then in those units.  --y-from-zero and --title
//   are for report figures.
// Exit codes: 0 figures written; 1 gnuplot missing or failed, or nothing to plot; 2 bad
// arguments (no history.csv or summary.csv in DIR, unknown column, --out with several figures).
#pragma once
#include <string>

namespace fragdem::run {

struct PlotRequest {
  std::string dir;
  std::string x, y;            // --x, --y column names; empty = the defaults above
  std::string fit = "linear";  // none | linear | power | quadratic (sweeps)
  std::string out;             // --out FILE.png, when one figure is drawn; empty = in DIR
  std::string x_unit, y_unit;  // --x-unit, --y-unit: draw (and fit) the column in this unit
  bool y_from_zero = false;    // --y-from-zero: the y axis starts at 0 (not with --fit power)
  std::string title;           // --title: replaces the figure's own title
  std::string xlabel, ylabel;  // --xlabel, --ylabel: replace the axis labels
};

int plot_dir(const PlotRequest& request);

}  // namespace fragdem::run
