#include "fragdem/run/run_units.hpp"

namespace fragdem::run {

static bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

static std::string unit_of(const std::string& c) {
  if (c == "time" || c == "dt") return "s";
  if (c == "step" || c == "particles" || c == "contacts" || c == "bonds" || c == "bonds_broken" ||
      c == "unbalanced_force_ratio" || c == "lab.broken_bonds" || c == "scaled_mass_ratio")
    return "1";
  if (c == "lab.platen_force") return "N";
  if (c == "lab.platen_displacement") return "m";
  if (c == "surface_created") return "m^2";
  if (c.find("energy") != std::string::npos || ends_with(c, "_dissipated") || ends_with(c, "_work") ||
      c.rfind("kinetic_", 0) == 0)
    return "J";
  if (c.rfind("wall.", 0) == 0) return ends_with(c, ".fx") || ends_with(c, ".fy") || ends_with(c, ".fz") ? "N" : "m";
  if (c.size() > 1 && c[0] == 'p') {
    const auto dot = c.rfind('.');
    const std::string f = c.substr(dot + 1);
    if (f == "x" || f == "y" || f == "z") return "m";
    if (f[0] == 'v') return "m/s";
    if (f[0] == 'w') return "rad/s";
    if (f[0] == 'f') return "N";
  }
  return "";
}

nlohmann::json history_units(const std::vector<std::string>& columns) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& c : columns) j[c] = unit_of(c);
  return j;
}

}  // namespace fragdem::run
