// A stress-servo wall settles at target stress x loaded area: here a plane platen with an
// explicit `area` pressing a fixed sphere, built through the scenario reader and world builder.
#include <gtest/gtest.h>

#include "fragdem/engine/engine.hpp"
#include "fragdem/io/scenario_reader.hpp"
#include "fragdem/lab/world_builder.hpp"

using namespace fragdem;

TEST(Servo, StressTargetOnAPlaneUsesItsArea) {
  const char* text = R"toml(
[run]
dt = "1e-6 s"
[[material]]
name = "glass"
density = "2500 kg/m^3"
young = "1 GPa"
poisson = 0.25
restitution = 0.5
[[particle]]
material = "glass"
radius = "1 mm"
position = [0, 0, 0]
fixed = true
[[wall]]
name = "top"
shape = "plane"
point = "0 0 1.01 mm"
normal = [0, 0, -1]
material = "glass"
servo = { target_stress = "2 kPa", gain = "1 m/(s*N)", max_velocity = "0.05 m/s", area = "0.5 cm^2" }
[[stage]]
name = "press"
until = { steps = 20000 }
)toml";
  const auto s = io::read_scenario_string(text, "servo.toml");
  auto built = lab::build_world(s);
  ASSERT_NEAR(built.world.walls[0].servo_area, 0.5e-4, 1e-12);
  engine::Engine e(built.world, built.options);
  e.initialise();
  for (int k = 0; k < 20000; ++k) e.step(false);
  const double target = 2e3 * 0.5e-4;                      // 0.1 N
  const double measured = built.world.walls[0].force.z();  // the sphere pushes the platen up
  EXPECT_NEAR(measured, target, 0.01 * target);
}

TEST(Servo, StressTargetOnAPlaneWithoutAreaIsAnError) {
  const char* text = R"toml(
[[material]]
name = "glass"
density = 2500
young = 1e9
[[wall]]
name = "top"
shape = "plane"
point = [0, 0, 0]
normal = [0, 0, -1]
material = "glass"
servo = { target_stress = "2 kPa", gain = 1e-3, max_velocity = 0.05 }
[[stage]]
name = "press"
until = { steps = 10 }
)toml";
  const auto s = io::read_scenario_string(text, "servo.toml");
  try {
    lab::build_world(s);
    FAIL() << "a stress servo on a plane without area was accepted";
  } catch (const ScenarioError& err) {
    EXPECT_NE(std::string(err.what()).find("needs `area`"), std::string::npos) << err.what();
    EXPECT_NE(std::string(err.what()).find("servo.toml:6:1: error: wall.top.servo"),
              std::string::npos)
        << err.what();
  }
}
