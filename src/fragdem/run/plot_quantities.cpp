#include "fragdem/run/plot_quantities.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

namespace fragdem::run {

namespace {

// How a quantity is drawn: SI values, or as a percentage (strains, fractions).
enum class Scale { kAuto, kPercent, kMillimetre, kNone };

struct Entry {
  std::string_view column;  // exact column, or ".name" for the last segment of a key
  std::string_view name;
  std::string_view si;  // "N", "Pa", "m", "s", "J", "1"
  Scale scale = Scale::kAuto;
};

// One entry per quantity; a key's last segment (".diameter") covers every table it appears in.
constexpr std::array kQuantities{
    Entry{"time", "time", "s"},
    Entry{"step", "step", "1", Scale::kNone},
    Entry{"kinetic_energy", "kinetic energy", "J"},
    Entry{"strain_energy", "contact strain energy", "J"},
    Entry{"friction_dissipated", "friction dissipation", "J"},
    Entry{"damping_dissipated", "damping dissipation", "J"},
    Entry{"boundary_work", "boundary work", "J"},
    Entry{"gravity_work", "work of gravity", "J"},
    Entry{"bond_strain_energy", "bond strain energy", "J"},
    Entry{"bond_breakage_energy", "energy released by broken bonds", "J"},
    Entry{"energy_residual", "energy balance residual", "J"},
    Entry{"unbalanced_force_ratio", "unbalanced-force ratio", "1", Scale::kNone},
    Entry{"contacts", "contacts", "1", Scale::kNone},
    Entry{"particles", "particles", "1", Scale::kNone},
    Entry{"lab.platen_force", "platen force", "N"},
    Entry{"lab.platen_displacement", "platen displacement", "m", Scale::kMillimetre},
    Entry{"lab.broken_bonds", "broken bonds", "1", Scale::kNone},
    Entry{"lab.strain", "axial strain", "1", Scale::kPercent},
    Entry{"lab.stress", "axial stress", "Pa"},
    Entry{"oedometer.axial_stress_top", "axial stress", "Pa"},
    Entry{"oedometer.axial_stress_bottom", "axial stress at the base", "Pa"},
    Entry{"oedometer.radial_stress", "radial stress", "Pa"},
    Entry{"oedometer.axial_strain", "axial strain", "1", Scale::kPercent},
    Entry{"oedometer.void_ratio", "void ratio e", "1", Scale::kNone},
    Entry{"oedometer.coordination", "coordination number", "1", Scale::kNone},
    // run.json results
    Entry{"first_peak_force", "first peak force", "N"},
    Entry{"peak_force", "peak force", "N"},
    Entry{"displacement_at_peak", "displacement at the peak", "m", Scale::kMillimetre},
    Entry{"fragmentation_displacement", "displacement at fragmentation", "m", Scale::kMillimetre},
    Entry{"broken_bonds_at_peak", "broken bonds at the peak", "1", Scale::kNone},
    Entry{"tensile_strength", "tensile strength", "Pa"},
    Entry{"strength", "strength", "Pa"},
    Entry{"strain_at_peak", "strain at the peak", "1", Scale::kPercent},
    Entry{"young_modulus", "Young's modulus", "Pa"},
    Entry{"apparent_modulus", "apparent modulus", "Pa"},
    Entry{"grain_diameter", "grain diameter", "m", Scale::kMillimetre},
    Entry{"fragment_count", "fragments", "1", Scale::kNone},
    Entry{"largest_fragment_mass_fraction", "largest fragment's mass fraction", "1",
          Scale::kPercent},
    Entry{"bonds_broken", "broken bonds", "1", Scale::kNone},
    Entry{"wall_seconds", "wall time", "s"},
    Entry{"relative_breakage", "relative breakage Br", "1", Scale::kNone},
    // the last segment of a swept key
    Entry{".diameter", "grain diameter", "m", Scale::kMillimetre},
    Entry{".radius", "ball radius", "m", Scale::kMillimetre},
    Entry{".min_radius", "smallest ball radius", "m", Scale::kMillimetre},
    Entry{".friction", "friction coefficient", "1", Scale::kNone},
    Entry{".porosity", "porosity", "1", Scale::kPercent},
    Entry{".young", "Young's modulus", "Pa"},
    Entry{".tensile_strength", "bond tensile strength", "Pa"},
    Entry{".shear_strength", "bond shear strength", "Pa"},
    Entry{".fracture_energy", "fracture energy", "N/m"},
    Entry{".platen_velocity", "platen velocity", "m/s"},
    Entry{".itz_fraction", "ITZ bonds kept", "1", Scale::kPercent},
    Entry{".seed", "random seed", "1", Scale::kNone},
};

const Entry* find(const std::string& column) {
  for (const auto& q : kQuantities)
    if (q.column == column) return &q;
  const auto dot = column.find_last_of('.');
  if (dot != std::string::npos) {
    const std::string_view last = std::string_view(column).substr(dot);
    for (const auto& q : kQuantities)
      if (q.column == last) return &q;
  }
  return nullptr;
}

// The prefix that puts the largest |value| in [1, 1000), or in [0.1, 1) without a prefix (a
// 0.6 N peak reads as 0.6 N, not 600 mN): for N, Pa, J, s (no kilo-seconds).
std::pair<std::string, double> prefixed(std::string_view si, double largest) {
  struct Prefix {
    const char* symbol;
    double factor;
  };
  constexpr std::array<Prefix, 7> prefixes{
      {{"G", 1e9}, {"M", 1e6}, {"k", 1e3}, {"", 1}, {"m", 1e-3}, {"µ", 1e-6}, {"n", 1e-9}}};
  if (largest >= 0.1 && largest < 1000) return {std::string(si), 1.0};
  for (const auto& p : prefixes) {
    if (si == "s" && p.factor > 1) continue;
    if (largest >= p.factor || p.factor == 1e-9)
      return {p.symbol + std::string(si), 1.0 / p.factor};
  }
  return {std::string(si), 1.0};
}

std::string words(const std::string& column) {
  std::string last = column.substr(
      column.find_last_of('.') == std::string::npos ? 0 : column.find_last_of('.') + 1);
  std::replace(last.begin(), last.end(), '_', ' ');
  return last;
}

}  // namespace

// The factor that takes a column's values from `from` (its unit: empty for a column whose unit
// is not known, read as SI of the unit asked for; "1" for a count or ratio) to the unit asked
// for by `option` (--x-unit/--y-unit), or why it cannot.
Parsed<double> unit_factor(const std::string& column, const std::string& from,
                           const std::string& to, const char* option) {
  const auto target = parse_unit(to);
  if (!target) return Parsed<double>::failure(fmt::format("{} {}: {}", option, to, target.error()));
  fragdem::Quantity source{1.0,
                           target.value().dimension};  // plain numbers: SI of the asked dimension
  if (from == "1") {
    source = fragdem::Quantity{1.0, Dimension{}};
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

std::string quantity_name(const std::string& column, const std::string& test) {
  if (column == "lab.stress" && test == "brazilian") return "tensile stress 2F/(πDt)";
  if (column == "lab.strain" && test == "brazilian") return "platen displacement / D";
  if (column == "strength" && test == "brazilian") return "Brazilian tensile strength";
  if (column == "strength" && test == "uniaxial") return "uniaxial compressive strength";
  if (const auto* q = find(column)) return std::string(q->name);
  return words(column);
}

std::string quantity_si_unit(const std::string& column) {
  const auto* q = find(column);
  return q ? std::string(q->si) : "";
}

DisplayAxis display_axis(const std::string& column, std::span<const double> values,
                         const std::string& test) {
  DisplayAxis a{quantity_name(column, test), "", 1.0};
  const auto* q = find(column);
  if (!q) return a;
  double largest = 0;
  for (double v : values)
    if (std::isfinite(v)) largest = std::max(largest, std::abs(v));
  switch (q->scale) {
    case Scale::kNone:
      return a;
    case Scale::kPercent:
      return {a.name, "%", 100.0};
    case Scale::kMillimetre:
      if (largest > 0 && largest < 1e-5) return {a.name, "µm", 1e6};
      return {a.name, "mm", 1e3};
    case Scale::kAuto:
      break;
  }
  if (q->si == "1") return a;
  if (!(largest > 0)) return {a.name, std::string(q->si), 1.0};
  if (q->si == "N/m" || q->si == "m/s") return {a.name, std::string(q->si), 1.0};
  const auto [unit, factor] = prefixed(q->si, largest);
  return {a.name, unit, factor};
}

DisplayAxis display_axis_in(const std::string& column, std::span<const double> values,
                            const std::string& unit, const char* option, const std::string& test) {
  DisplayAxis a = display_axis(column, values, test);
  const auto* q = find(column);
  if (unit.empty() || !q || (q->si == "1" && q->scale == Scale::kNone))
    return a;  // a count keeps its numbers
  const auto f = unit_factor(column, std::string(q->si), unit, option);
  if (!f) throw PlotUnitError(f.error());
  return {a.name, unit, f.value()};
}

}  // namespace fragdem::run
