// The scenario text of a reduced mortar cylinder (seed table 6.2's mortar, a 30 x 60 mm
// bonded_specimen of R_min = 1 mm balls), for the reader tests of specimen and concrete keys:
// `extra_generator_keys` go into its [[generate]] table, `after` follows it.  Nothing here
// runs a genesis.
#pragma once
#include <string>

namespace fragdem::test_support {

inline std::string mortar_cylinder_text(const std::string& extra_generator_keys, const std::string& after = "") {
  return R"(
[[stage]]
name = "none"
until = { steps = 1 }
[[material]]
name = "mortar"
law = "linear"
young = "36.8 GPa"
density = "2400 kg/m^3"
[[bond_type]]
name = "mortar"
model = "softening"
young = "36.8 GPa"
tensile_strength = "3.85 MPa"
fracture_energy = "80 N/m"
[[bond_type]]
name = "granite"
model = "softening"
young = "36.8 GPa"
tensile_strength = "3.5 MPa"
fracture_energy = "72.7 N/m"
[[generate]]
kind = "bonded_specimen"
material = "mortar"
bond = "mortar"
diameter = "30 mm"
length = "60 mm"
min_radius = "1 mm"
genesis_stress = "0.6 MPa"
)" + extra_generator_keys + after;
}

}  // namespace fragdem::test_support
