#include "fragdem/io/lab_tests/oedometer.hpp"

#include <fmt/format.h>

#include "fragdem/io/scenario_sections.hpp"

namespace fragdem::io {

using namespace dimension;

const LabKeys<OedometerTest>& OedometerTest::keys() {
  using T = OedometerTest;
  static const auto k = [] {
    LabKeys<T> k;
    add_platen_keys(k, "the grain's material");
    k.push_back(required_quantity<T>("cell_diameter", &T::cell_diameter, kLength,
                                     interval::kPositive,
                                     "Inner diameter of the cylindrical cell (seed: 15 mm)."));
    k.push_back(required_quantity<T>(
        "cell_height", &T::cell_height, kLength, interval::kPositive,
        "Height of the cell; the grains must lie inside it (seed fill region: 30 mm)."));
    k.push_back(material_key<T>("cell_material", &T::cell_material,
                                "Material of the cell wall and platens.", "platen_material"));
    k.push_back(quantity_key<T>("axial_strain", &T::axial_strain, kDimensionless,
                                interval::kUnitOpen,
                                "Compress to this axial strain (seed: 15.48 %)."));
    k.push_back(
        quantity_key<T>("sample_height", &T::sample_height, kLength, interval::kPositive,
                        "After deposition, grains centred above it are removed (seed: 12.25 mm)."));
    k.push_back(
        quantity_key<T>("deposit_ratio", &T::deposit_ratio, kDimensionless, interval::kPositive,
                        "Deposition ends when the unbalanced-force ratio falls below it.", "1e-3"));
    k.push_back(quantity_key<T>(
        "deposit_friction", &T::deposit_friction, kDimensionless, interval::kNonNegative,
        "Friction of the grain materials (all but cell_material) during the deposit, restored "
        "for the compression: lower gives a denser specimen.",
        "the materials'"));
    k.push_back(quantity_key<T>(
        "compress_dt", &T::compress_dt, kTime, interval::kPositive,
        "Time step of the compression stage.  With run.density_scaling the balls of fragment "
        "clusters then get the inertia this step needs (docs/user-guide.md).",
        "the run's step"));
    k.push_back(quantity_key<T>(
        "wall_friction", &T::wall_friction, kDimensionless, interval::kNonNegative,
        "Friction coefficient between the grains and the cell and platens.", "mixing rule"));
    k.push_back(quantities_key<T>(
        "psd_strains", &T::psd_strains, kDimensionless,
        "Axial strains at which psd/psd_<k>.csv is written (seed: 0, 4.40, 7.12, 11.28, "
        "15.48 %)."));
    return k;
  }();
  return k;
}

void OedometerTest::check(const TableReader& t, ReadContext& c, OedometerTest& test) {
  if (test.cell_material.empty()) test.cell_material = test.platen_material;
  if (test.cell_material.empty())
    c.issues.add(t.where(), "lab.cell_material",
                 "the oedometer needs a material for its cell and platens: "
                 "cell_material (or platen_material) = the name of a [[material]]");
  if (test.sample_height && test.cell_height > 0 && *test.sample_height >= test.cell_height)
    t.report("sample_height", fmt::format("{} m is not below cell_height = {} m",
                                          *test.sample_height, test.cell_height));
  bool increasing = true;
  double last = -1;
  for (double v : test.psd_strains) {
    increasing = increasing && v >= 0 && v < 1 && v > last;
    last = v;
  }
  if (!increasing) {
    t.report(
        "psd_strains",
        "expected increasing axial strains in [0, 1), like [0, 0.044, 0.0712, 0.1128, 0.1548]");
    test.psd_strains.clear();
  }
}

}  // namespace fragdem::io
