// The glass of the small CLI scenarios (two spheres, one sphere): a [[material]] table as
// scenario text, so that tests which run a scenario through `fragdem` share one definition.
#pragma once

namespace fragdem::test_support {

inline constexpr const char* kGlassMaterial = R"([[material]]
name = "glass"
density = "2500 kg/m^3"
young = "48 GPa"
poisson = 0.2
)";

}  // namespace fragdem::test_support
