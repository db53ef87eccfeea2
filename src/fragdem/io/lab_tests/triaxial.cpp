#include "fragdem/io/lab_tests/triaxial.hpp"

#include <fmt/format.h>

#include "fragdem/io/scenario_sections.hpp"

namespace fragdem::io {

using namespace dimension;

const LabKeys<TriaxialTest>& TriaxialTest::keys() {
  using T = TriaxialTest;
  static const auto k = [] {
    LabKeys<T> k;
    k.push_back(material_key<T>("platen_material", &T::platen_material, "Material of the platens.",
                                "the specimen's material"));
    k.push_back(required_quantity<T>("confining_stress", &T::confining_stress, kPressure,
                                     interval::kPositive,
                                     "sigma_3: the stress of the consolidation, and the radial "
                                     "stress the membrane holds while a drained test shears."));
    k.push_back(required_quantity<T>(
        "strain_rate", &T::strain_rate, kFrequency, interval::kPositive,
        "Axial strain rate of the shearing (both platens move, each at half of it times the "
        "consolidated height); quasi-static when the inertial number rate x d sqrt(rho / "
        "sigma_3) is below 1e-3."));
    k.push_back(quantity_key<T>("axial_strain", &T::axial_strain, kDimensionless,
                                interval::kUnitOpen,
                                "Shear to this axial strain (from the consolidated height)."));
    k.push_back(choice_key<T>("drainage", &T::drainage, kDrainage,
                              "drained: the membrane holds sigma_3; constant_volume: the "
                              "membrane's radius keeps the specimen's volume (an undrained "
                              "test of a saturated sand)."));
    k.push_back(quantity_key<T>(
        "consolidation_friction", &T::consolidation_friction, kDimensionless,
        interval::kNonNegative,
        "Friction of the grain materials while consolidating, restored for the shearing: 0 "
        "gives a dense specimen, a high value a loose one.",
        "the materials'"));
    k.push_back(quantity_key<T>("consolidation_ratio", &T::consolidation_ratio, kDimensionless,
                                interval::kPositive,
                                "The consolidation ends when the unbalanced-force ratio is "
                                "below it and ...",
                                "1e-3"));
    k.push_back(quantity_key<T>("consolidation_tolerance", &T::consolidation_tolerance,
                                kDimensionless, interval::kUnitOpen,
                                "... the axial and radial stresses are within this fraction of "
                                "confining_stress."));
    k.push_back(quantity_key<T>("wall_friction", &T::wall_friction, kDimensionless,
                                interval::kNonNegative,
                                "Friction coefficient between the grains and the platens and "
                                "membrane (0: smooth, the usual DEM triaxial)."));
    return k;
  }();
  return k;
}

void TriaxialTest::check(const TableReader& t, ReadContext& c, TriaxialTest& /*test*/) {
  for (const auto& g : c.scenario.generators)
    if (std::holds_alternative<RandomFillGenerator>(g) ||
        std::holds_alternative<BondedSpecimenGenerator>(g))
      return;
  c.issues.add(t.where(), "lab.test",
               "lab test \"triaxial\" confines a specimen; expected a [[generate]] entry with kind "
               "= \"random_fill\" or \"bonded_specimen\"");
}

}  // namespace fragdem::io
