// The units run.json lists for history columns and lab results (run/run_units.cpp), against
// the quantities the names stand for: a strength is a stress, a crack map's time a time and its
// counts counts, a grading's d50 a size, a shape histogram a percentage; a wall, probe or bond
// type keeps its own rule whatever the user named it; a name no rule knows gets no unit rather than
// a wrong one.
#include <gtest/gtest.h>

#include <initializer_list>

#include "fragdem/run/run_units.hpp"

using fragdem::run::unit_of;

namespace run_units_test {

struct Case {
  const char* name;
  const char* unit;
};

void expect_units(std::initializer_list<Case> cases) {
  for (const auto& c : cases) EXPECT_EQ(unit_of(c.name), c.unit) << c.name;
}

}  // namespace run_units_test

using run_units_test::expect_units;

TEST(RunUnits, LabResultsHaveTheUnitsOfWhatTheyMeasure) {
  expect_units({
      {"strength", "Pa"},
      {"tensile_strength", "Pa"},
      {"young_modulus", "Pa"},
      {"axial_stress_top", "Pa"},
      {"peak_force", "N"},
      {"first_peak_force", "N"},
      {"displacement_at_peak", "m"},
      {"d50_final", "m"},
      {"grain_diameter", "m"},
      {"cracks_90_time", "s"},
      {"cracks_90_count", "1"},
      {"cracks_end_central_third", "1"},
      {"strain_at_peak", "1"},
      {"bonds_broken_granite", "1"},
      {"hardin_breakage", "1"},
      {"cracks_100_near_platens", "1"},
      {"modulus_points", "1"},  // a count, not a modulus
      {"fr_percent_0.4_0.5", "%"},
      {"coarse_ar_percent_1.0_1.2", "%"},
      {"marsal_breakage", "%"},  // Marsal's B_g is in percent
      {"einav_breakage", "1"},
      {"apparent_modulus", "Pa"},
      {"largest_fragment_mass_fraction", "1"},
  });
}

TEST(RunUnits, HistoryColumnsKeepTheirPresetsAndUsersNames) {
  expect_units({
      {"lab.stress", "Pa"},
      {"lab.strain", "1"},
      {"lab.platen_force", "N"},
      {"lab.platen_displacement", "m"},
      {"oedometer.radial_stress", "Pa"},
      {"oedometer.void_ratio", "1"},
      {"unbalanced_force_ratio", "1"},  // not a force for its "_force"
      {"bond_strain_energy", "J"},      // not a strain for its "strain"
      {"surface_created", "m^2"},
      {"grain_mass_lost", "kg"},
      // A wall named like a result is still a wall: forces in N, displacements in m.
      {"wall.strength_plate.fz", "N"},
      {"wall.strength_plate.uz", "m"},
      {"p3.vx", "m/s"},
      {"p3.wz", "rad/s"},
      {"particles", "1"},  // starts with p, is not a probe
      // A bond type named like a quantity still counts broken bonds.
      {"bonds_broken_high_strength", "1"},
      {"bonds_broken_low_energy", "1"},
      {"something_new", ""},
  });
}
