// The scenario text of a bonded mortar specimen (seed table 6.2's mortar, with a granite bond
// type for concrete keys): `geometry` and `extra_generator_keys` go into its [[generate]]
// table, `after` follows it.  mortar_cylinder_text is the reduced 30 x 60 mm cylinder of
// R_min = 1 mm balls of the reader tests, which run no genesis.
#pragma once
#include <string>

namespace fragdem::test_support {

inline std::string mortar_specimen_text(const std::string& geometry,
                                        const std::string& extra_generator_keys,
                                        const std::string& after = "") {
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
genesis_stress = "0.6 MPa"
)" + geometry +
         extra_generator_keys + after;
}

inline std::string mortar_cylinder_text(const std::string& extra_generator_keys,
                                        const std::string& after = "") {
  return mortar_specimen_text("diameter = \"30 mm\"\nlength = \"60 mm\"\nmin_radius = \"1 mm\"\n",
                              extra_generator_keys, after);
}

}  // namespace fragdem::test_support
