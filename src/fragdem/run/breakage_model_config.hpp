// The input of `fragdem breakage-model FILE`: one [breakage_mechanics] table with the model's
// parameters (theory/breakage_mechanics.hpp), the loading path and its end, the coupling.
//   path = "isotropic" | "oedometric"
//   coupling = "constant" (with omega = "30 deg") | "proportional" (omega = (pi/2) B, seed eq. 5.9)
//   final_volumetric_strain (isotropic, strain control) | final_pressure (isotropic, pressure
//   control) | final_axial_strain (oedometric): exactly one, the one the path takes
//   increments (default 1000)
// Quantities are numbers in SI or strings with units ("100 kPa", "100 kJ/m^3", "30 deg").
// Every problem is collected and thrown together as a ScenarioError whose issues name file,
// line, column and key, in the format of the scenario reader; `--set key=value` overrides
// (key `breakage_mechanics.KEY` or `KEY`) are applied first and reported at "<command line>".
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "fragdem/theory/breakage_loading_path.hpp"
#include "fragdem/theory/breakage_mechanics.hpp"

namespace fragdem::run {

struct BreakageModelConfig {
  theory::BreakageParameters parameters;
  theory::Coupling coupling;
  theory::LoadingRequest loading;
  std::string path_name = "isotropic";  // as written in the file
  std::string coupling_name = "constant";
};

// Throws ScenarioError listing every problem found.
BreakageModelConfig read_breakage_model_string(std::string_view toml_text,
                                               const std::string& file_name,
                                               const std::vector<std::string>& overrides = {});
BreakageModelConfig read_breakage_model_file(const std::string& path,
                                             const std::vector<std::string>& overrides = {});

}  // namespace fragdem::run
