// [lab] test = "triaxial": a cylindrical specimen (from random_fill, or a bonded specimen)
// between two platens inside a membrane, a cylinder wall whose radius a servo moves to hold
// the confining stress.  The specimen is consolidated isotropically to sigma_3 and sheared by
// the platens at a constant axial strain rate, drained (sigma_3 held) or at constant volume.
// The protocol: lab/protocols/triaxial_protocol.cpp.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "fragdem/io/lab_key.hpp"

namespace fragdem::io {

struct TriaxialTest {
  static constexpr std::string_view kName = "triaxial";
  static constexpr std::string_view kSummary =
      "a cylindrical specimen in a servo-controlled membrane, consolidated isotropically to "
      "confining_stress, then sheared by the platens (drained or at constant volume)";
  static constexpr std::array<std::string_view, 2> kDrainage{"drained", "constant_volume"};

  std::string platen_material;                   // platens and membrane; default: the specimen's
  double confining_stress = 0;                   // sigma_3 [Pa]
  double strain_rate = 0;                        // axial strain rate of the shearing [1/s]
  double axial_strain = 0.2;                     // shear to this axial strain
  std::string drainage = "drained";              // or "constant_volume"
  std::optional<double> consolidation_friction;  // grain friction while consolidating
  double consolidation_ratio = 1e-3;             // consolidated below this unbalanced ratio ...
  double consolidation_tolerance = 0.005;        // ... with every stress this close to sigma_3
  double wall_friction = 0;                      // grains on platens and membrane

  [[nodiscard]] bool constant_volume() const { return drainage == "constant_volume"; }
  static const LabKeys<TriaxialTest>& keys();
  static void check(const TableReader& t, ReadContext& c, TriaxialTest& test);
};

}  // namespace fragdem::io
