// [lab] test = "single_grain_crush" | "shielding": a grain, the first hcp_cluster generator's,
// crushed between two platens (seed sec. 3.3), optionally shielded by small walls that touch it
// first (seed sec. 3.4, table 3.2).  The protocol: lab/protocols/crush_lab.hpp.
#pragma once
#include <optional>
#include <string>
#include <string_view>

#include "fragdem/io/lab_tests/platen_loading.hpp"

namespace fragdem::io {

struct SingleGrainCrushTest : PlatenLoading, FragmentationStop {
  static constexpr std::string_view kName = "single_grain_crush";
  static constexpr std::string_view kSummary =
      "the first hcp_cluster generator's grain crushed between two platens (seed sec. 3.3)";
  double split_fraction = 0.1;  // ... or the largest piece lost this fraction of the mass
  double kappa = 0.9;           // sigma = kappa F / d^2 (seed eq. 3.1)

  static const LabKeys<SingleGrainCrushTest>& keys();
  static void check(const TableReader& t, ReadContext& c, SingleGrainCrushTest& test);
};

struct ShieldingTest : SingleGrainCrushTest {
  static constexpr std::string_view kName = "shielding";
  static constexpr std::string_view kSummary =
      "single_grain_crush with shielding walls touching the grain first (seed sec. 3.4)";
  std::string shield_layout;                // "N1xN2" of seed table 3.2, or "random"
  int shield_count = 0;                     // walls (N1 x N2 for symmetric layouts)
  int shield_n1 = 0, shield_n2 = 0;         // symmetric layouts: walls per circle, circles
  double shield_radius = 0.05e-3;           // [m]
  std::string shield_material;              // default: platen material
  std::optional<double> shield_velocity;    // [m/s]; default: platen velocity
  std::optional<double> shield_max_travel;  // [m]; default: half a ball radius

  static const LabKeys<ShieldingTest>& keys();
  static void check(const TableReader& t, ReadContext& c, ShieldingTest& test);
};

}  // namespace fragdem::io
