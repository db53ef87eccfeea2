#include "fragdem/run/run_units.hpp"

#include <cctype>

namespace fragdem::run {

static bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}
static bool starts_with(const std::string& s, const std::string& head) {
  return s.rfind(head, 0) == 0;
}
static bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// The names are those the history writer and the lab reports give (run_driver.cpp, lab/*.cpp);
// a name matched by no rule has no known unit ("").  The rules go from the specific to the
// general: "cracks_50_time" is a time before "cracks_" makes it a count.
std::string unit_of(const std::string& raw) {
  // lab.* and oedometer.* history columns carry their preset's prefix; results do not.
  std::string c = raw;
  for (const char* prefix : {"lab.", "oedometer."})
    if (starts_with(c, prefix)) c = c.substr(std::string(prefix).size());
  // Walls and probes first: their names are the user's and may contain any word below.
  if (starts_with(raw, "wall."))
    return ends_with(c, ".fx") || ends_with(c, ".fy") || ends_with(c, ".fz") ? "N" : "m";
  if (c.size() > 1 && c[0] == 'p' && std::isdigit(static_cast<unsigned char>(c[1]))) {
    const std::string f = c.substr(c.rfind('.') + 1);
    if (f == "x" || f == "y" || f == "z") return "m";
    if (f[0] == 'v') return "m/s";
    if (f[0] == 'w') return "rad/s";
    if (f[0] == 'f') return "N";
  }
  // bonds_broken_<bond type>: the type's name is the user's too.
  if (starts_with(c, "bonds_broken_")) return "1";
  if (c == "time" || c == "dt" || ends_with(c, "_time")) return "s";
  if (contains(c, "energy") || ends_with(c, "_dissipated") || ends_with(c, "_work") ||
      starts_with(c, "kinetic_"))
    return "J";
  if (contains(c, "stress") || contains(c, "strength") || ends_with(c, "_modulus")) return "Pa";
  if (c == "platen_force" || ends_with(c, "_force")) return "N";
  if (contains(c, "displacement") || c == "grain_diameter" || c == "sample_height" ||
      contains(c, "radius_m"))
    return "m";
  // d10_initial, d50_final: characteristic sizes of a grading.
  if (c.size() > 3 && c[0] == 'd' && std::isdigit(static_cast<unsigned char>(c[1])) &&
      std::isdigit(static_cast<unsigned char>(c[2])) && c[3] == '_')
    return "m";
  if (c == "surface_created") return "m^2";
  if (c == "grain_mass_lost") return "kg";
  // Shape histograms and Marsal's B_g are in percent (measure/particle_shape.hpp,
  // measure/breakage_indices.hpp).
  if (contains(c, "_percent_") || c == "marsal_breakage") return "%";
  // Counts, ratios, fractions, flags and indices.
  for (const char* name :
       {"step", "particles", "contacts", "unbalanced_force_ratio", "scaled_mass_ratio", "failed",
        "fragmented", "fragmentation_trigger", "kappa", "lade_b10", "coordination", "strain",
        "grains_broken", "shielding_walls", "porosity", "itz_contact_ratio"})
    if (c == name) return "1";
  for (const char* part : {"bonds", "cracks_", "_count", "_points", "_fraction", "_ratio",
                           "_breakage", "_strain", "strain_", "fragments_", "shape_particles"})
    if (contains(c, part)) return "1";
  return "";
}

nlohmann::json history_units(const std::vector<std::string>& columns) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& c : columns) j[c] = unit_of(c);
  return j;
}

nlohmann::json results_units(const nlohmann::json& results) {
  nlohmann::json j = nlohmann::json::object();
  if (results.is_object())
    for (auto it = results.begin(); it != results.end(); ++it) j[it.key()] = unit_of(it.key());
  return j;
}

}  // namespace fragdem::run
