// What the platen tests share: two platens along z, one or both moving, and the stop at the
// first fragmentation.  A test's configuration derives from these and declares their keys
// with the helpers below, so that a shared key is described once.
#pragma once
#include <optional>
#include <string>
#include <string_view>

#include "fragdem/io/lab_key.hpp"

namespace fragdem::io {

// The platens' material and speed.
struct Platens {
  std::string platen_material;  // default: the specimen's material
  double platen_velocity = 0;   // approach speed of each moving platen [m/s]
};

template <class Test>
void add_platen_keys(LabKeys<Test>& k, std::string_view material_default) {
  k.push_back(material_key<Test>("platen_material", &Test::platen_material,
                                 "Material of the platens.", material_default));
  k.push_back(required_quantity<Test>("platen_velocity", &Test::platen_velocity,
                                      dimension::kVelocity, interval::kPositive,
                                      "Approach speed of each moving platen."));
}

// Platens that may settle the specimen under gravity first, and may hold the bottom one.
struct PlatenLoading : Platens {
  bool bottom_fixed = false;  // true: only the top platen moves
  int settle_steps = 0;       // steps under gravity before loading
};

template <class Test>
void add_platen_loading_keys(LabKeys<Test>& k, std::string_view material_default) {
  add_platen_keys(k, material_default);
  k.push_back(switch_key<Test>("bottom_fixed", &Test::bottom_fixed, "Only the top platen moves."));
  k.push_back(count_key<Test>("settle_steps", &Test::settle_steps, interval::kNonNegative,
                              "Steps under gravity before loading."));
}

// The loading stops after the first fragmentation (a stop rule "fragmentation").
struct FragmentationStop {
  double force_drop = 0.3;  // first fragmentation: force below (1 - drop) x peak
  std::optional<double> post_peak_displacement;  // [m]
  std::optional<double> max_displacement;        // [m]
};

template <class Test>
void add_fragmentation_keys(LabKeys<Test>& k, std::string_view post_peak_default,
                            std::string_view max_default) {
  k.push_back(quantity_key<Test>(
      "force_drop", &Test::force_drop, dimension::kDimensionless, interval::kUnitOpen,
      "First fragmentation: the platen force falls below (1 - drop) x its running peak."));
  k.push_back(quantity_key<Test>("post_peak_displacement", &Test::post_peak_displacement,
                                 dimension::kLength, interval::kPositive,
                                 "Further platen approach after the first fragmentation.",
                                 post_peak_default));
  k.push_back(quantity_key<Test>("max_displacement", &Test::max_displacement, dimension::kLength,
                                 interval::kPositive,
                                 "Stop loading here if no fragmentation was seen.", max_default));
}

}  // namespace fragdem::io
