// The figures each laboratory preset's community draws, from a run folder (history.csv,
// run.json, psd/):
//   single_grain_crush, shielding: platen force and broken bonds against the platen
//       displacement, the first peak marked (seed fig. 3.6);
//   oedometer: axial stress against axial strain, void ratio against log axial stress, the PSD
//       curves at the snapshot strains (seed fig. 4.13), and Hardin's Br, Einav's B and Lade's
//       B10 against the axial stress at each snapshot (seed sec. 4.5.2);
//   brazilian: the tensile stress 2F/(pi D t) against the platen displacement, the BTS marked;
//   uniaxial: axial stress against axial strain, the UCS marked, with the secant modulus E50
//       (to half the peak) drawn through the origin.
// Every axis is labelled with its quantity and unit (plot_quantities.hpp).
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fragdem/run/plot.hpp"
#include "fragdem/run/plot_render.hpp"
#include "fragdem/run/sweep_csv.hpp"

namespace fragdem::run {

// nullopt when the run is not a preset's (no lab.test); the figures otherwise, possibly none.
std::optional<std::vector<Figure>> lab_figures(const std::filesystem::path& dir,
                                               const CsvTable& history,
                                               const nlohmann::json& run_json,
                                               const PlotRequest& request);

}  // namespace fragdem::run
