// [lab] test = "oedometer" (seed sec. 4.5.1): grains deposited in a cylindrical cell, trimmed
// to a sample height and compressed by the top platen.  The protocol:
// lab/protocols/oedometer_lab.hpp.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fragdem/io/lab_tests/platen_loading.hpp"

namespace fragdem::io {

struct OedometerTest : Platens {
  static constexpr std::string_view kName = "oedometer";
  static constexpr std::string_view kSummary =
      "grains deposited in a cylindrical cell and compressed by the top platen (seed sec. 4.5.1)";
  double cell_diameter = 0;      // [m] (seed: 15 mm)
  double cell_height = 0;        // [m] (seed: the 30 mm fill region)
  std::string cell_material;     // walls of the cell and the platens; default platen_material
  double axial_strain = 0.1548;  // compress to this strain (seed: 15.48 %)
  std::optional<double> sample_height;     // trim the deposit to this height [m] (seed: 12.25 mm)
  double deposit_ratio = 1e-3;             // deposition ends below this unbalanced-force ratio
  std::optional<double> compress_dt;       // [s] time step of the compression stage (default: kept)
  std::optional<double> deposit_friction;  // grain friction while depositing (default: kept)
  std::optional<double> wall_friction;     // grain-cell friction (default: the mixing rule)
  std::vector<double> psd_strains;         // PSD snapshots at these axial strains

  static const LabKeys<OedometerTest>& keys();
  static void check(const TableReader& t, ReadContext& c, OedometerTest& test);
};

}  // namespace fragdem::io
