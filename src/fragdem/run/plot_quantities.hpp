// Axis labels of fragdem's figures: the quantity a column holds, in words, with the unit it is
// drawn in ("axial stress [MPa]", "platen force [N]"), from one table of history columns,
// results and scenario keys, so that no figure shows an internal key.  Values are SI (the
// run.json contract); each axis is drawn in the unit that puts its largest value between 1 and
// 1000 (kPa or MPa, N or kN), displacements in mm, strains in %.
#pragma once
#include <span>
#include <stdexcept>
#include <string>

#include "fragdem/core/units.hpp"

namespace fragdem::run {

struct DisplayAxis {
  std::string name;   // "axial stress"
  std::string unit;   // "MPa"; empty for a count or a plain ratio
  double factor = 1;  // SI value * factor = the drawn value
  [[nodiscard]] std::string label() const { return unit.empty() ? name : name + " [" + unit + "]"; }
};

// `column`: a history.csv column, a run.json result or a swept scenario key ("generate[0].
// diameter" reads as the grain diameter); `test`: the run's lab.test ("brazilian" makes
// lab.stress the tensile stress 2F/(pi D t)); `values` in SI choose the unit.
DisplayAxis display_axis(const std::string& column, std::span<const double> values,
                         const std::string& test = "");

// Thrown for a unit asked for (--x-unit/--y-unit) that is not of the column's dimension.
class PlotUnitError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// `display_axis` in the unit asked for by `option` (--x-unit/--y-unit): a count keeps its
// numbers; PlotUnitError when the unit is not of the column's dimension.
DisplayAxis display_axis_in(const std::string& column, std::span<const double> values,
                            const std::string& unit, const char* option,
                            const std::string& test = "");

// The factor that takes a column's values from `from` (its unit: empty for a column whose unit
// is not known, read as SI of the unit asked for; "1" for a count or ratio) to the unit asked
// for by `option` (--x-unit/--y-unit), or why it cannot.
Parsed<double> unit_factor(const std::string& column, const std::string& from,
                           const std::string& to, const char* option);

// The quantity's name alone ("platen force"), for titles and keys.
std::string quantity_name(const std::string& column, const std::string& test = "");

// The SI unit of a column the table knows ("N", "Pa", "m", "s", "J", "1"); empty if unknown.
std::string quantity_si_unit(const std::string& column);

}  // namespace fragdem::run
