#include <fmt/format.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "fragdem/io/scenario_json.hpp"
#include "fragdem/io/scenario_reader.hpp"
#include "support/scenario_issues.hpp"

namespace fragdem::io {
namespace {

using test_support::at;
using test_support::dump;
using test_support::expect_issue;
using test_support::issues_of;
using test_support::kScenarioFile;

// A valid scenario that tests extend with the section under test.
const std::string kBase = R"toml(
[[material]]
name = "glass"
density = "2500 kg/m^3"
young = "48 GPa"
poisson = 0.2

[[stage]]
name = "settle"
until = { steps = 10 }
)toml";

TEST(ScenarioReader, ValidScenarioParsesToSiValues) {
  const std::string text = R"toml(
[run]
name = "impact"
seed = 7
gravity = "0 0 -9.81 m/s^2"
dt = "1e-8 s"
dt_safety = 0.3
threads = 2
density_scaling = true
max_overlap_ratio = "20 %"
overlap_tolerance = 0.02

[[material]]
name = "glass"
density = "2500 kg/m^3"
law = "hertz-mindlin"
young = "48 GPa"
poisson = 0.2
friction = 0.35
restitution = 0.9
local_damping = 0.1

[[material]]
name = "steel"
density = 7800
law = "linear"
kn = "1e5 N/m"
ks = "80 N/m"

[[interaction]]
materials = ["glass", "steel"]
friction = 0.2
restitution = 0.8
kn = "2e5 N/m"
ks = "1e5 N/m"
rolling_friction = 0.15

[[particle]]
material = "glass"
radius = "1.36 mm"
position = [0, 0, 0.01]
velocity = "0 0 -0.1 m/s"
angular_velocity = "0 0 180 deg/s"
fixed = true

[[generate]]
kind = "lattice"
material = "steel"
radius = "1 mm"
spacing = "2.2 mm"
count = [20, 20, 50]
origin = "1 2 3 cm"
jitter = 0.05
velocity = [0, 0, 1]

[[wall]]
name = "bottom"
shape = "plane"
point = [0, 0, 0]
normal = [0, 0, 2]
material = "steel"

[[wall]]
name = "top"
shape = "disk"
center = "0 0 10 cm"
normal = [0, 0, -1]
radius = "2 cm"
material = "steel"
velocity = "0 0 -5e-7 mm/s"
servo = { target_stress = "1 MPa", gain = "1e-3 m/(s*N)", max_velocity = "0.1 m/s" }

[[wall]]
name = "cell"
shape = "cylinder"
center = [0, 0, 0]
axis = [0, 0, 1]
radius = "3 cm"
height = "12 cm"
material = "steel"

[[stage]]
name = "impact"
until = { time = "2e-4 s" }
set = { "wall.top.velocity" = "0 0 -0.1 m/s", "run.gravity" = "0 0 -9.81 m/s^2", "run.dt" = "2e-8 s" }

[[stage]]
name = "press"
until = { wall_displacement = { wall = "top", value = "0.5 mm" } }
set = { "wall.top.servo.target_force" = "10 kN", "material.glass.friction" = 0.4, "material.steel.local_damping" = "5 %" }

[[stage]]
name = "strain"
until = { axial_strain = 0.15 }
set = { "wall.top.servo" = false, "wall.top.servo.target_stress" = "2 MPa" }

[[stage]]
name = "strain2"
until = { axial_strain = { value = "10 %", wall = "bottom", base_wall = "top" } }

[[stage]]
name = "rest"
until = { equilibrium = 1e-4 }

[[stage]]
until = { steps = 1e4 }

[output]
history_every = 5
probes = [0, 3]
snapshot_every = "1e-5 s"
checkpoint_every = 1000
)toml";
  const Scenario s = read_scenario_string(text, kScenarioFile);
  EXPECT_EQ(s.file, kScenarioFile);
  EXPECT_EQ(s.source_text, text);
  EXPECT_EQ(s.run.name, "impact");
  EXPECT_EQ(s.run.seed, 7u);
  EXPECT_DOUBLE_EQ(s.run.gravity.z(), -9.81);
  ASSERT_TRUE(s.run.dt.has_value());
  EXPECT_DOUBLE_EQ(*s.run.dt, 1e-8);
  EXPECT_DOUBLE_EQ(s.run.dt_safety, 0.3);
  EXPECT_EQ(s.run.threads, 2);
  EXPECT_TRUE(s.run.density_scaling);
  EXPECT_DOUBLE_EQ(s.run.max_overlap_ratio, 0.2);
  EXPECT_DOUBLE_EQ(s.run.overlap_tolerance, 0.02);

  ASSERT_EQ(s.materials.size(), 2u);
  EXPECT_EQ(s.materials[0].name, "glass");
  EXPECT_DOUBLE_EQ(s.materials[0].density, 2500);
  EXPECT_EQ(s.materials[0].law, LawKind::kHertzMindlin);
  EXPECT_DOUBLE_EQ(s.materials[0].young, 48e9);
  EXPECT_TRUE(std::isnan(s.materials[0].shear_modulus));
  EXPECT_DOUBLE_EQ(s.materials[0].poisson, 0.2);
  EXPECT_DOUBLE_EQ(s.materials[0].friction, 0.35);
  EXPECT_DOUBLE_EQ(s.materials[0].restitution, 0.9);
  EXPECT_DOUBLE_EQ(s.materials[0].local_damping, 0.1);
  EXPECT_EQ(s.materials[0].where.line, 13);
  EXPECT_EQ(s.materials[1].law, LawKind::kLinear);
  EXPECT_DOUBLE_EQ(s.materials[1].kn, 1e5);
  EXPECT_DOUBLE_EQ(s.materials[1].ks, 80);
  EXPECT_DOUBLE_EQ(s.materials[1].friction, 0.5);  // default

  ASSERT_EQ(s.interactions.size(), 1u);
  EXPECT_EQ(s.interactions[0].material_a, "glass");
  EXPECT_EQ(s.interactions[0].material_b, "steel");
  EXPECT_DOUBLE_EQ(*s.interactions[0].friction, 0.2);
  EXPECT_DOUBLE_EQ(*s.interactions[0].kn, 2e5);
  EXPECT_DOUBLE_EQ(*s.interactions[0].rolling_friction, 0.15);
  EXPECT_FALSE(s.interactions[0].rolling_damping);

  ASSERT_EQ(s.particles.size(), 1u);
  EXPECT_DOUBLE_EQ(s.particles[0].radius, 1.36e-3);
  EXPECT_DOUBLE_EQ(s.particles[0].position.z(), 0.01);
  EXPECT_DOUBLE_EQ(s.particles[0].velocity.z(), -0.1);
  EXPECT_DOUBLE_EQ(s.particles[0].angular_velocity.z(), M_PI);
  EXPECT_TRUE(s.particles[0].fixed);

  ASSERT_EQ(s.generators.size(), 1u);
  const auto& lattice = std::get<LatticeGenerator>(s.generators[0]);
  EXPECT_EQ(lattice.material, "steel");
  EXPECT_DOUBLE_EQ(lattice.radius, 1e-3);
  EXPECT_DOUBLE_EQ(lattice.spacing, 2.2e-3);
  EXPECT_EQ(lattice.count, (std::array<int, 3>{20, 20, 50}));
  EXPECT_DOUBLE_EQ(lattice.origin.y(), 0.02);
  EXPECT_DOUBLE_EQ(lattice.jitter, 0.05);
  EXPECT_DOUBLE_EQ(lattice.velocity.z(), 1);

  ASSERT_EQ(s.walls.size(), 3u);
  EXPECT_EQ(s.walls[0].shape, WallShape::kPlane);
  EXPECT_DOUBLE_EQ(s.walls[0].normal.z(), 1.0);  // normalised
  EXPECT_EQ(s.walls[1].shape, WallShape::kDisk);
  EXPECT_DOUBLE_EQ(s.walls[1].point.z(), 0.1);
  EXPECT_DOUBLE_EQ(s.walls[1].radius, 0.02);
  EXPECT_DOUBLE_EQ(s.walls[1].velocity.z(), -5e-10);
  ASSERT_TRUE(s.walls[1].servo.has_value());
  EXPECT_DOUBLE_EQ(*s.walls[1].servo->target_stress, 1e6);
  EXPECT_FALSE(s.walls[1].servo->target_force.has_value());
  EXPECT_DOUBLE_EQ(s.walls[1].servo->gain, 1e-3);
  EXPECT_DOUBLE_EQ(s.walls[1].servo->max_velocity, 0.1);
  EXPECT_EQ(s.walls[2].shape, WallShape::kCylinder);
  EXPECT_DOUBLE_EQ(s.walls[2].height, 0.12);
  EXPECT_DOUBLE_EQ(s.walls[2].normal.z(), 1.0);

  ASSERT_EQ(s.stages.size(), 6u);
  EXPECT_EQ(s.stages[0].until.kind, StopKind::kTime);
  EXPECT_DOUBLE_EQ(s.stages[0].until.value, 2e-4);
  ASSERT_EQ(s.stages[0].set.size(), 3u);
  for (const auto& a : s.stages[0].set) {
    if (a.key == "wall.top.velocity")
      EXPECT_DOUBLE_EQ(std::get<Vec3>(a.value).z(), -0.1);
    else if (a.key == "run.gravity")
      EXPECT_DOUBLE_EQ(std::get<Vec3>(a.value).z(), -9.81);
    else if (a.key == "run.dt")
      EXPECT_DOUBLE_EQ(std::get<double>(a.value), 2e-8);
    else
      ADD_FAILURE() << a.key;
  }
  EXPECT_EQ(s.stages[1].until.kind, StopKind::kWallDisplacement);
  EXPECT_EQ(s.stages[1].until.wall, "top");
  EXPECT_DOUBLE_EQ(s.stages[1].until.value, 5e-4);
  ASSERT_EQ(s.stages[1].set.size(), 3u);
  EXPECT_EQ(s.stages[2].until.kind, StopKind::kAxialStrain);
  EXPECT_DOUBLE_EQ(s.stages[2].until.value, 0.15);
  EXPECT_EQ(s.stages[2].until.wall, "top");
  EXPECT_EQ(s.stages[2].until.base_wall, "bottom");
  bool disabled = false;
  for (const auto& a : s.stages[2].set)
    if (a.key == "wall.top.servo") disabled = !std::get<bool>(a.value);
  EXPECT_TRUE(disabled);
  EXPECT_EQ(s.stages[3].until.wall, "bottom");
  EXPECT_EQ(s.stages[3].until.base_wall, "top");
  EXPECT_DOUBLE_EQ(s.stages[3].until.value, 0.1);
  EXPECT_EQ(s.stages[4].until.kind, StopKind::kEquilibrium);
  EXPECT_DOUBLE_EQ(s.stages[4].until.value, 1e-4);
  EXPECT_EQ(s.stages[5].name, "stage-6");
  EXPECT_EQ(s.stages[5].until.kind, StopKind::kSteps);
  EXPECT_DOUBLE_EQ(s.stages[5].until.value, 1e4);

  EXPECT_EQ(s.output.history_every, 5);
  EXPECT_EQ(s.output.probes, (std::vector<int>{0, 3}));
  EXPECT_DOUBLE_EQ(*s.output.snapshot_every_time, 1e-5);
  EXPECT_FALSE(s.output.snapshot_every_steps.has_value());
  EXPECT_EQ(*s.output.checkpoint_every_steps, 1000);
}

TEST(ScenarioReader, DefaultsWhenOptionalKeysAreAbsent) {
  const Scenario s = read_scenario_string(kBase, kScenarioFile);
  EXPECT_EQ(s.run.seed, 1u);
  EXPECT_FALSE(s.run.dt.has_value());
  EXPECT_DOUBLE_EQ(s.run.dt_safety, 0.2);
  EXPECT_DOUBLE_EQ(s.run.overlap_tolerance, 0.01);
  EXPECT_DOUBLE_EQ(s.run.max_overlap_ratio, 0.5);
  EXPECT_EQ(s.output.history_every, 10);
  EXPECT_EQ(s.stages[0].name, "settle");
  EXPECT_EQ(s.stages[0].until.kind, StopKind::kSteps);
  const Scenario a = read_scenario_string(kBase + "[run]\ndt = \"auto\"\n", kScenarioFile);
  EXPECT_FALSE(a.run.dt.has_value());
}

// Guards and checkpoints in the units a user types; a ratio key takes a percentage.
TEST(ScenarioReader, GuardsCheckpointsAndRatiosInTheUnitsPeopleType) {
  const Scenario s = read_scenario_string(
      kBase +
          "[run]\nmax_wall_time = \"2 h\"\nmax_steps = 5000\n[output]\ncheckpoint_interval = \"15 "
          "min\"\n"
          "[[material]]\nname = \"steel\"\ndensity = \"7800 kg/m^3\"\nyoung = \"29e6 psi\"\n",
      kScenarioFile);
  EXPECT_DOUBLE_EQ(*s.run.max_wall_time, 7200);
  EXPECT_EQ(*s.run.max_steps, 5000);
  EXPECT_DOUBLE_EQ(s.output.checkpoint_interval, 900);
  EXPECT_NEAR(s.materials[1].young, 29e6 * 6894.757293168361, 1);  // 200 GPa
  EXPECT_DOUBLE_EQ(read_scenario_string(kBase, kScenarioFile).output.checkpoint_interval,
                   600);  // 10 min
  EXPECT_DOUBLE_EQ(
      read_scenario_string(kBase + "[run]\noverlap_tolerance = \"2 %\"\n", kScenarioFile)
          .run.overlap_tolerance,
      0.02);
}

TEST(ScenarioReader, SyntaxErrorHasTomlPosition) {
  const std::string text = "[run]\nseed = 1\nname = \"unterminated\n";
  const auto issues = issues_of(text);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].where.file, kScenarioFile);
  EXPECT_EQ(issues[0].where.line, 3);
  EXPECT_GT(issues[0].where.column, 0);
  EXPECT_NE(issues[0].message.find("TOML syntax error"), std::string::npos);
  EXPECT_NE(issues[0].message.find("expected valid TOML"), std::string::npos);
}

TEST(ScenarioReader, UnknownKeysSuggestTheNearMiss) {
  const std::string text = kBase + R"toml(
[runn]
seed = 1

[[wall]]
name = "floor"
shape = "disk"
center = [0, 0, 0]
normal = [0, 0, 1]
radius = 1
material = "glass"
servo = { target_force = 1, gian = 1, max_velocity = 1 }
)toml" + "[[material]]\nname = \"b\"\ndensity = 1\nyoungs = 1\nshear_modulus = 1\n";
  const auto issues = issues_of(text);
  expect_issue(issues, at(text, "runn"), "runn", "unknown key `runn`; did you mean `run`?");
  expect_issue(issues, at(text, "gian"), "wall[0].servo.gian", "did you mean `gain`?");
  expect_issue(issues, at(text, "youngs"), "material[1].youngs", "did you mean `young`?");
  // gain is still required: the typo leaves it missing.
  expect_issue(issues, at(text, "{ target_force"), "wall[0].servo.gain",
               "missing required key `gain`");
}

TEST(ScenarioReader, UnknownKeyFarFromAnyListsTheValidKeys) {
  const std::string text = kBase + "[output]\nzzz = 1\n";
  expect_issue(issues_of(text), at(text, "zzz"), "output.zzz",
               "expected one of: history_every, probes, snapshot_every, checkpoint_every");
}

TEST(ScenarioReader, WrongTypesAreReported) {
  const std::string text = kBase + R"toml(
[run]
seed = "abc"
density_scaling = 1

[[particle]]
material = "glass"
radius = true
position = [1, 2]
fixed = "yes"
)toml";
  const auto issues = issues_of(text);
  expect_issue(issues, at(text, "\"abc\""), "run.seed",
               "expected an integer, got a string \"abc\"");
  expect_issue(issues, at(text, "1\n\n[[particle"), "run.density_scaling", "expected a boolean");
  expect_issue(issues, at(text, "true"), "particle[0].radius",
               "expected a length (a number in m, or a string like \"1.36 mm\"), got a boolean");
  expect_issue(issues, at(text, "[1, 2]"), "particle[0].position", "expected a vector of length");
  expect_issue(issues, at(text, "\"yes\""), "particle[0].fixed",
               "expected a boolean (true or false)");
}

TEST(ScenarioReader, PlainTableWhereEntriesBelong) {
  const std::string text = kBase + "[particle]\nmaterial = \"glass\"\n";
  expect_issue(issues_of(text), at(text, "[particle]"), "particle",
               "write [[particle]] instead of [particle]");
}

TEST(ScenarioReader, MissingRequiredKeys) {
  const std::string text = R"toml(
[[material]]
name = "glass"
young = 1e9

[[particle]]
material = "glass"
position = [0, 0, 0]
)toml";
  const auto issues = issues_of(text);
  expect_issue(issues, at(text, "[[material]]"), "material[0].density",
               "missing required key `density`; expected a density");
  expect_issue(issues, at(text, "[[particle]]"), "particle[0].radius",
               "missing required key `radius`; expected a length");
  expect_issue(issues, "test.toml:1:1", "stage", "missing required key `stage`");
}

TEST(ScenarioReader, EmptyStageList) {
  const std::string text = "stage = []\n[[material]]\nname = \"g\"\ndensity = 1\nyoung = 1\n";
  expect_issue(issues_of(text), at(text, "[]"), "stage",
               "no stages; expected at least one [[stage]]");
}

TEST(ScenarioReader, IncompatibleUnitNamesBothDimensions) {
  const std::string text =
      kBase + "[[particle]]\nmaterial = \"glass\"\nradius = \"3 MPa\"\nposition = [0, 0, 0]\n";
  expect_issue(issues_of(text), at(text, "\"3 MPa\""), "particle[0].radius",
               "expected a length (e.g. \"1.36 mm\"), got a pressure \"3 MPa\"");
}

TEST(ScenarioReader, OutOfRangeValues) {
  const std::string text = R"toml(
[run]
dt_safety = 1.5

[[material]]
name = "a"
density = 0
young = "48 GPa"
poisson = 0.5
friction = -0.1
restitution = 0
local_damping = 1

[[material]]
name = "b"
density = "-1 kg/m^3"
young = 1e9
poisson = -1

[[particle]]
material = "a"
radius = "-1 mm"
position = [0, 0, 0]

[[particle]]
material = "a"
radius = 0
position = [1, 0, 0]

[[stage]]
until = { steps = 0 }
)toml";
  const auto issues = issues_of(text);
  expect_issue(issues, at(text, "1.5"), "run.dt_safety",
               "out of range: expected a value in (0, 1], got 1.5");
  expect_issue(issues, at(text, "0\nyoung"), "material[0].density", "expected a value > 0, got 0");
  expect_issue(issues, at(text, "0.5\nfriction"), "material[0].poisson",
               "expected a value in (-1, 0.5)");
  expect_issue(issues, at(text, "-0.1"), "material[0].friction", "expected a value >= 0, got -0.1");
  expect_issue(issues, at(text, "0\nlocal"), "material[0].restitution",
               "expected a value in (0, 1]");
  expect_issue(issues, at(text, "1\n\n[[material]]"), "material[0].local_damping",
               "expected a value in [0, 1)");
  expect_issue(issues, at(text, "\"-1 kg/m^3\""), "material[1].density",
               "expected a value > 0, got \"-1 kg/m^3\"");
  expect_issue(issues, at(text, "-1\n"), "material[1].poisson",
               "expected a value in (-1, 0.5), got -1");
  expect_issue(issues, at(text, "\"-1 mm\""), "particle[0].radius",
               "expected a value > 0, got \"-1 mm\" (= -0.001 m)");
  expect_issue(issues, at(text, "0\nposition = [1"), "particle[1].radius",
               "expected a value > 0, got 0");
  expect_issue(issues, at(text, "0 }"), "stage[0].until.steps", "expected a value >= 1, got 0");
}

TEST(ScenarioReader, LawParametersAreRequiredPerLaw) {
  const std::string text = R"toml(
[[material]]
name = "a"
density = 1
poisson = 0.3

[[material]]
name = "b"
density = 1
law = "linear"
ks = 10

[[material]]
name = "c"
density = 1
law = "hertz_mindlin"

[[stage]]
until = { steps = 1 }
)toml";
  const auto issues = issues_of(text);
  expect_issue(issues, at(text, "[[material]]"), "material[0].young",
               "law \"hertz-mindlin\" needs `young` or `shear_modulus`");
  expect_issue(issues, at(text, "[[material]]", 1), "material[1].kn", "law \"linear\" needs `kn`");
  expect_issue(issues, at(text, "\"hertz_mindlin\""), "material[2].law",
               "did you mean \"hertz-mindlin\"?");
  EXPECT_EQ(issues.size(), 3u) << dump(issues);  // no knock-on error for the misspelt law
}

TEST(ScenarioReader, ShearModulusAloneIsEnough) {
  const std::string text = R"toml(
[[material]]
name = "a"
density = 1
shear_modulus = "20 GPa"
[[stage]]
until = { steps = 1 }
)toml";
  EXPECT_DOUBLE_EQ(read_scenario_string(text, kScenarioFile).materials[0].shear_modulus, 20e9);
}

TEST(ScenarioReader, UnknownMaterialReferences) {
  const std::string text = kBase + R"toml(
[[particle]]
material = "glas"
radius = 1
position = [0, 0, 0]

[[interaction]]
materials = ["glass", "rubber"]
)toml";
  const auto issues = issues_of(text);
  expect_issue(issues, at(text, "\"glas\""), "particle[0].material",
               "no material named \"glas\"; expected one of the defined materials: glass; did you "
               "mean `glass`?");
  expect_issue(issues, at(text, "[\"glass\", \"rubber\"]"), "interaction[0].materials",
               "no material named \"rubber\"; expected one of the defined materials: glass");
}

TEST(ScenarioReader, DuplicateNames) {
  const std::string text = kBase + R"toml(
[[material]]
name = "glass"
density = 1
young = 1

[[wall]]
name = "w"
shape = "plane"
point = [0, 0, 0]
normal = [0, 0, 1]
material = "glass"

[[wall]]
name = "w"
shape = "plane"
point = [0, 0, 1]
normal = [0, 0, -1]
material = "glass"

[[stage]]
name = "settle"
until = { steps = 1 }

[[interaction]]
materials = ["glass", "glass"]
[[interaction]]
materials = ["glass", "glass"]
)toml";
  const auto issues = issues_of(text);
  expect_issue(issues, at(text, "\"glass\"", 1), "material[1].name",
               "duplicate material name \"glass\"; first defined at " + at(text, "\"glass\""));
  expect_issue(issues, at(text, "\"w\"", 1), "wall[1].name", "duplicate wall name \"w\"");
  expect_issue(issues, at(text, "\"settle\"", 1), "stage[1].name",
               "duplicate stage name \"settle\"");
  expect_issue(issues, at(text, "[\"glass\", \"glass\"]", 1), "interaction[1].materials",
               "duplicate interaction");
}

TEST(ScenarioReader, ZeroLengthNormalAndAxis) {
  const std::string text = kBase + R"toml(
[[wall]]
name = "floor"
shape = "plane"
point = [0, 0, 0]
normal = [0, 0, 0]
material = "glass"

[[wall]]
name = "cell"
shape = "cylinder"
center = [0, 0, 0]
axis = "0 0 0"
radius = 1
height = 1
material = "glass"
)toml";
  const auto issues = issues_of(text);
  expect_issue(issues, at(text, "[0, 0, 0]\nmaterial"), "wall[0].normal",
               "zero-length normal; expected a non-zero direction");
  expect_issue(issues, at(text, "\"0 0 0\""), "wall[1].axis", "zero-length axis");
}

TEST(ScenarioReader, ShapeSpecificKeys) {
  const std::string text = kBase + R"toml(
[[wall]]
name = "floor"
shape = "plane"
point = [0, 0, 0]
normal = [0, 0, 1]
height = 1
material = "glass"

[[wall]]
name = "cell"
shape = "cylinder"
center = [0, 0, 0]
material = "glass"
servo = { target_force = 1, gain = 1, max_velocity = 1 }

[[wall]]
name = "lid"
shape = "disk"
point = [0, 0, 0]
center = [0, 0, 0]
normal = [0, 0, 1]
radius = 1
material = "glass"
)toml";
  const auto issues = issues_of(text);
  expect_issue(issues, at(text, "height"), "wall[0].height",
               "does not apply to \"plane\"; it is used with \"cylinder\"");
  expect_issue(issues, at(text, "servo"), "wall[1].servo", "does not apply to \"cylinder\"");
  expect_issue(issues, at(text, "[[wall]]", 1), "wall[1].axis", "missing required key `axis`");
  expect_issue(issues, at(text, "[[wall]]", 1), "wall[1].radius", "missing required key `radius`");
  expect_issue(issues, at(text, "[[wall]]", 1), "wall[1].height", "missing required key `height`");
  expect_issue(issues, at(text, "[0, 0, 0]", 3), "wall[2].center",
               "both `center` and `point` given");
}

TEST(ScenarioReader, ServoNeedsExactlyOneTarget) {
  const std::string text = kBase + R"toml(
[[wall]]
name = "a"
shape = "plane"
point = [0, 0, 0]
normal = [0, 0, 1]
material = "glass"
servo = { target_force = "1 N", target_stress = "1 kPa", gain = 1, max_velocity = "1 MPa" }

[[wall]]
name = "b"
shape = "plane"
point = [0, 0, 0]
normal = [0, 0, 1]
material = "glass"
servo = { gain = 1, max_velocity = 1 }
)toml";
  const auto issues = issues_of(text);
  expect_issue(issues, at(text, "\"1 kPa\""), "wall[0].servo.target_stress",
               "expected exactly one");
  expect_issue(issues, at(text, "\"1 MPa\""), "wall[0].servo.max_velocity",
               "expected a velocity (e.g. \"0.1 m/s\"), got a pressure");
  expect_issue(issues, at(text, "{ gain"), "wall[1].servo",
               "no target; expected exactly one of `target_force`");
}

TEST(ScenarioReader, BadUntilTables) {
  const std::string text = R"toml(
[[material]]
name = "g"
density = 1
young = 1

[[wall]]
name = "top"
shape = "plane"
point = [0, 0, 1]
normal = [0, 0, -1]
material = "g"

[[stage]]
until = {}
[[stage]]
until = { time = "1 s", steps = 3 }
[[stage]]
until = 5
[[stage]]
until = { tme = "1 s" }
[[stage]]
until = { axial_strain = 0.1 }
[[stage]]
until = { wall_displacement = { wall = "tpo", value = "0 mm" } }
[[stage]]
until = { time = "1 m" }
[[stage]]
name = "no-until"
)toml";
  const auto issues = issues_of(text);
  expect_issue(issues, at(text, "{}"), "stage[0].until",
               "empty stop rule; expected one of time, steps, wall_displacement");
  expect_issue(issues, at(text, "{ time = \"1 s\", steps"), "stage[1].until",
               "2 stop rules given (time, steps); expected exactly one");
  expect_issue(issues, at(text, "5"), "stage[2].until", "expected a table, got an integer 5");
  expect_issue(issues, at(text, "tme"), "stage[3].until.tme", "did you mean `time`?");
  expect_issue(
      issues, at(text, "0.1"), "stage[4].until.axial_strain",
      "no wall named \"bottom\"; expected one of the defined walls: top (the default base wall");
  expect_issue(issues, at(text, "\"tpo\""), "stage[5].until.wall_displacement.wall",
               "did you mean `top`?");
  expect_issue(issues, at(text, "\"0 mm\""), "stage[5].until.wall_displacement.value",
               "zero displacement");
  expect_issue(issues, at(text, "\"1 m\""), "stage[6].until.time",
               "expected a time (e.g. \"1e-8 s\"), got a length \"1 m\"");
  expect_issue(issues, at(text, "[[stage]]", 7), "stage[7].until", "missing required key `until`");
}

TEST(ScenarioReader, SetKeysAreValidatedAgainstNames) {
  const std::string text = R"toml(
[[material]]
name = "glass"
density = 1
young = 1

[[wall]]
name = "top"
shape = "plane"
point = [0, 0, 1]
normal = [0, 0, -1]
material = "glass"

[[stage]]
until = { steps = 1 }
set = { "wall.top.velocty" = "0 0 1 m/s", "wall.lid.velocity" = "0 0 1 m/s", "run.gravity" = "0 0 -9.81 m/s", "wall.top.servo" = true, "wall.top.servo.target_force" = "1 N", "material.glass.friction" = "30 deg", "foo.bar" = 1 }
[[stage]]
until = { steps = 1 }
set = { material.glas.local_damping = 0.1 }
)toml";
  const auto issues = issues_of(text);
  const std::string set0 = "stage[0].set.";
  expect_issue(issues, at(text, "\"0 0 1 m/s\""), set0 + "\"wall.top.velocty\"",
               "unknown `set` key \"wall.top.velocty\"; did you mean `wall.top.velocity`?");
  expect_issue(issues, at(text, "\"0 0 1 m/s\"", 1), set0 + "\"wall.lid.velocity\"",
               "no wall named \"lid\"");
  expect_issue(issues, at(text, "\"0 0 -9.81 m/s\""), set0 + "\"run.gravity\"", "got a velocity");
  expect_issue(issues, at(text, "true"), set0 + "\"wall.top.servo\"",
               "expected false (disable the servo)");
  expect_issue(issues, at(text, "\"1 N\""), set0 + "\"wall.top.servo.target_force\"",
               "wall `top` has no servo");
  expect_issue(issues, at(text, "\"30 deg\""), set0 + "\"material.glass.friction\"",
               "got an angle");
  expect_issue(issues, at(text, "1 }\n[[stage]]"), set0 + "\"foo.bar\"",
               "expected one of: run.gravity run.dt wall.<name>.velocity");
  // Unquoted dotted keys make nested tables; they are read as the same set keys.
  expect_issue(issues, at(text, "0.1 }"), "stage[1].set.\"material.glas.local_damping\"",
               "no material named \"glas\"; expected one of the defined materials: glass; did you "
               "mean `glass`?");
}

TEST(ScenarioReader, ExplicitParticlesMustNotOverlap) {
  const std::string text = kBase + R"toml(
[run]
overlap_tolerance = 0.1

[[particle]]
material = "glass"
radius = 1
position = [0, 0, 0]

[[particle]]
material = "glass"
radius = 1
position = [1.95, 0, 0]

[[particle]]
material = "glass"
radius = 0.5
position = [0, 1.0, 0]

[[particle]]
material = "glass"
radius = 1
position = [10, 0, 0]

[[particle]]
material = "glass"
radius = 1
position = [11.95, 0, 0]
)toml";
  const auto issues = issues_of(text);
  ASSERT_EQ(issues.size(), 1u) << dump(issues);  // 0.05 of r is within the 0.1 tolerance
  expect_issue(
      issues, at(text, "[[particle]]", 2), "particle[2]",
      "overlaps particle[0] (line 15) by 0.5 m = 100 % of the smaller radius; expected at most "
      "run.overlap_tolerance = 10 %");
}

TEST(ScenarioReader, OverlapCheckScalesToManyParticles) {
  // 20000 touching spheres on a lattice plus one planted overlap (1e5 take ~1.3 s, mostly TOML
  // parsing).
  std::string text = "particle = [\n";
  const int n = 20000, side = 28;
  for (int i = 0; i < n; ++i)
    text += fmt::format("{{material=\"glass\",radius=0.5,position=[{},{},{}]}},\n", i % side,
                        (i / side) % side, i / (side * side));
  text += "{material=\"glass\",radius=0.5,position=[3.5,0,0]}]\n" + kBase;
  const auto start = std::chrono::steady_clock::now();
  const auto issues = issues_of(text);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(issues.size(), 2u) << dump(issues);
  EXPECT_EQ(issues[0].key_path, fmt::format("particle[{}]", n));
  EXPECT_NE(issues[0].message.find("overlaps particle[3]"), std::string::npos);
  EXPECT_NE(issues[1].message.find("overlaps particle[4]"), std::string::npos);
  EXPECT_LT(seconds, 10.0);  // all-pairs work would be 2e8 distance checks
}

TEST(ScenarioReader, ExplicitParticleOutsideCylinder) {
  const std::string text = kBase + R"toml(
[[wall]]
name = "cell"
shape = "cylinder"
center = [0, 0, 0]
axis = [0, 0, 1]
radius = "10 mm"
height = "20 mm"
material = "glass"

[[particle]]
material = "glass"
radius = "2 mm"
position = "9 0 5 mm"

[[particle]]
material = "glass"
radius = "2 mm"
position = "9 0 50 mm"

[[particle]]
material = "glass"
radius = "2 mm"
position = "0 7.9 5 mm"
)toml";
  const auto issues = issues_of(text);
  ASSERT_EQ(issues.size(), 1u) << dump(issues);  // above its height, or inside: fine
  expect_issue(
      issues, at(text, "[[particle]]"), "particle[0]",
      "lies outside cylinder wall \"cell\" (line 12): radial distance 0.009 m + radius 0.002 m > "
      "cylinder radius 0.01 m");
}

TEST(ScenarioReader, GeneratorsLatticeAndFile) {
  const auto dir = std::filesystem::temp_directory_path() / "fragdem_reader_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "grains.xyzr") << "0 0 0 0 0.001\n";
  const std::string text = kBase + R"toml(
[[generate]]
kind = "file"
material = "glass"
path = "grains.xyzr"
spacing = 1
spasing = 1

[[generate]]
kind = "file"
material = "glass"
path = "missing.xyzr"

[[generate]]
kind = "lattice"
material = "glass"
radius = "1 mm"
spacing = "1.5 mm"
count = [2, 0, 2]

[[generate]]
kind = "grid"
)toml";
  const std::string file = (dir / "scenario.toml").string();
  std::vector<ScenarioIssue> issues;
  try {
    read_scenario_string(text, file);
  } catch (const ScenarioError& e) {
    issues = e.issues();
  }
  const auto pos = [&](const std::string& needle, int nth = 0) {
    return file + at(text, needle, nth).substr(std::string(kScenarioFile).size());
  };
  expect_issue(issues, pos("spacing"), "generate[0].spacing",
               "does not apply to \"file\"; it is used with \"lattice\"");
  expect_issue(issues, pos("\"missing.xyzr\""), "generate[1].path", "cannot read \"missing.xyzr\"");
  expect_issue(issues, pos("0, 2]"), "generate[2].count[1]", "expected a value >= 1, got 0");
  expect_issue(issues, pos("\"1.5 mm\""), "generate[2].spacing", "expected spacing >= 2 * radius");
  expect_issue(issues, pos("\"grid\""), "generate[3].kind",
               "expected one of \"lattice\", \"file\"");
  expect_issue(issues, pos("spasing"), "generate[0].spasing",
               "did you mean `spacing`?");  // found by fuzzing
  for (const auto& i : issues) EXPECT_NE(i.key_path, "generate[0].path") << i.format();

  const Scenario ok = read_scenario_string(
      kBase + "[[generate]]\nkind = \"file\"\nmaterial = \"glass\"\npath = \"grains.xyzr\"\n",
      file);
  ASSERT_EQ(ok.generators.size(), 1u);
  EXPECT_EQ(std::get<XyzrFileGenerator>(ok.generators[0]).path, (dir / "grains.xyzr").string());
  std::filesystem::remove_all(dir);
}

TEST(ScenarioReader, OutputKeys) {
  const std::string particle =
      "[[particle]]\nmaterial = \"glass\"\nradius = 1\nposition = [0, 0, 0]\n";
  const std::string text =
      kBase + particle + "[output]\nprobes = [0, 1]\nsnapshot_every = 0.5\nhistory_every = 0\n";
  const auto issues = issues_of(text);
  expect_issue(issues, at(text, "1]"), "output.probes[1]",
               "probe 1 is out of range: expected a particle index from 0 to 0");
  expect_issue(issues, at(text, "0.5"), "output.snapshot_every",
               "expected an integer number of steps or a time string");
  expect_issue(issues, at(text, "0\n"), "output.history_every", "expected a value >= 1, got 0");
  EXPECT_EQ(issues.size(), 3u) << dump(issues);

  // Steps or a time; probes are not checked against a count that generators would change.
  const std::string lattice =
      "[[generate]]\nkind = \"lattice\"\nmaterial = \"glass\"\nradius = 1\nspacing = 2\ncount = "
      "[2, 2, 2]\n";
  const Scenario s = read_scenario_string(
      kBase + particle + lattice + "[output]\nprobes = [0, 8]\nsnapshot_every = 100\n",
      kScenarioFile);
  EXPECT_EQ(s.output.probes, (std::vector<int>{0, 8}));
  EXPECT_EQ(*s.output.snapshot_every_steps, 100);
  EXPECT_FALSE(s.output.snapshot_every_time.has_value());
}

TEST(ScenarioReader, EveryProblemIsReportedAtOnce) {
  const std::string text = R"toml(
[run]
seed = -1
[[material]]
name = "g"
density = "1 m"
young = 1
[[stage]]
until = { steps = 1 }
[output]
history_every = "often"
)toml";
  const auto issues = issues_of(text);
  EXPECT_EQ(issues.size(), 3u) << dump(issues);
  try {
    read_scenario_string(text, kScenarioFile);
  } catch (const ScenarioError& e) {
    const std::string what = e.what();
    EXPECT_NE(
        what.find("test.toml:3:8: error: run.seed: out of range: expected a value >= 0, got -1"),
        std::string::npos)
        << what;
    EXPECT_NE(what.find("test.toml:6:11: error: material[0].density: expected a density"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("test.toml:11:17: error: output.history_every: expected an integer"),
              std::string::npos)
        << what;
  }
}

TEST(ScenarioReader, OverridesApplyBeforeValidation) {
  const std::string text = kBase + R"toml(
[[material]]
name = "steel"
density = 7800
young = "200 GPa"

[[wall]]
name = "top"
shape = "plane"
point = [0, 0, 1]
normal = [0, 0, -1]
material = "steel"
)toml";
  const Scenario s = read_scenario_string(
      text, kScenarioFile,
      {"run.seed=3", "material.glass.young=\"70 GPa\"", "material[1].friction=0.3",
       "wall.top.velocity=0 0 -1 m/s", "output.history_every=5",
       "stage[0].set.wall.top.velocity=0 0 -2 mm/s", "stage.settle.until={ time = \"1 s\" }"});
  EXPECT_EQ(s.run.seed, 3u);
  EXPECT_DOUBLE_EQ(s.materials[0].young, 70e9);
  EXPECT_DOUBLE_EQ(s.materials[1].friction, 0.3);
  EXPECT_DOUBLE_EQ(s.walls[0].velocity.z(), -1.0);
  EXPECT_EQ(s.output.history_every, 5);
  ASSERT_EQ(s.stages[0].set.size(), 1u);
  EXPECT_EQ(s.stages[0].set[0].key, "wall.top.velocity");
  EXPECT_DOUBLE_EQ(std::get<Vec3>(s.stages[0].set[0].value).z(), -2e-3);
  EXPECT_EQ(s.stages[0].until.kind, StopKind::kTime);
}

TEST(ScenarioReader, BadOverridesAreReportedOnTheCommandLine) {
  const auto issues =
      issues_of(kBase, {"run.sed=3", "material.glas.young=1", "material[4].young=1", "novalue",
                        "material.glass.young=\"3 mm\"", "run.seed.x=1"});
  expect_issue(issues, "<command line>:1:5", "run.sed", "unknown key `sed`; did you mean `seed`?");
  expect_issue(issues, "<command line>:2:10", "material.glas.young",
               "no material named `glas`; did you mean `glass`?");
  expect_issue(issues, "<command line>:3:1", "material[4].young",
               "index 4 is out of range: the scenario has 1 [[material]] entries");
  expect_issue(issues, "<command line>:4:1", "novalue", "expected `key=value`");
  expect_issue(issues, "<command line>:5:22", "material[0].young",
               "expected a pressure (e.g. \"12 MPa\"), got a length \"3 mm\"");
  expect_issue(issues, "<command line>:6:5", "run.seed.x",
               "`run.seed` is not a table; it takes a value of type integer");
}

TEST(ScenarioReader, FileErrorsAndRelativePaths) {
  try {
    read_scenario_file("/nonexistent/fragdem.toml");
    ADD_FAILURE() << "no error";
  } catch (const ScenarioError& e) {
    ASSERT_EQ(e.issues().size(), 1u);
    EXPECT_EQ(e.issues()[0].where.file, "/nonexistent/fragdem.toml");
    EXPECT_NE(e.issues()[0].message.find("cannot read the scenario file"), std::string::npos);
  }
  const auto dir = std::filesystem::temp_directory_path() / "fragdem_reader_file_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "s.toml") << kBase << "[run]\nseed = 9\n";
  const Scenario s = read_scenario_file((dir / "s.toml").string(), {"run.name=x"});
  EXPECT_EQ(s.run.seed, 9u);
  EXPECT_EQ(s.run.name, "x");
  EXPECT_EQ(s.file, (dir / "s.toml").string());
  std::filesystem::remove_all(dir);
}

TEST(ScenarioReader, JsonOfTheParsedScenarioIsSi) {
  const std::string text = kBase + R"toml(
[[wall]]
name = "top"
shape = "disk"
center = "0 0 10 cm"
normal = [0, 0, -1]
radius = "2 cm"
material = "glass"
servo = { target_force = "1 kN", gain = 1, max_velocity = 1 }
)toml";
  const auto j = scenario_to_json(read_scenario_string(text, kScenarioFile));
  EXPECT_DOUBLE_EQ(j["materials"][0]["young"].get<double>(), 48e9);
  EXPECT_EQ(j["materials"][0]["law"], "hertz-mindlin");
  EXPECT_TRUE(j["materials"][0]["kn"].is_null());
  EXPECT_EQ(j["run"]["dt"], "auto");
  EXPECT_DOUBLE_EQ(j["walls"][0]["center"][2].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(j["walls"][0]["servo"]["target_force"].get<double>(), 1e3);
  EXPECT_EQ(j["stages"][0]["until"]["steps"], 10);
  EXPECT_EQ(j["stages"][0]["name"], "settle");
}

// run.json must say which bond law ran: a softening bond type is echoed as one, with its own
// parameters (it was once echoed as a parallel bond without them).
TEST(ScenarioReader, SofteningBondTypeIsEchoedWithItsParameters) {
  const std::string text = kBase + R"toml(
[[bond_type]]
name = "mortar"
model = "softening"
young = "36.8 GPa"
tensile_strength = "3.85 MPa"
fracture_energy = "80 N/m"
stiffness_ratio = 6.0
strength_ratio = 20.0
shear_softening = "energy"
contact_shear = "off"
)toml";
  const auto j = scenario_to_json(read_scenario_string(text, kScenarioFile));
  const auto& b = j["bond_types"][0];
  EXPECT_EQ(b["model"], "softening");
  EXPECT_DOUBLE_EQ(b["fracture_energy"].get<double>(), 80.0);
  EXPECT_DOUBLE_EQ(b["stiffness_ratio"].get<double>(), 6.0);
  EXPECT_DOUBLE_EQ(b["strength_ratio"].get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(b["tensile_strength"].get<double>(), 3.85e6);
  EXPECT_EQ(b["shear_softening"], "energy");
  EXPECT_EQ(b["contact_shear"], "off");
  EXPECT_TRUE(b["ultimate_opening"].is_null());
}

}  // namespace
}  // namespace fragdem::io

namespace fragdem::io {
namespace {

// toml++ 3.3 has undefined behaviour on U+00A1..U+0499 where it tests for whitespace; such
// characters outside strings are invalid TOML and are reported before toml++ sees them.
TEST(ScenarioReader, NonAsciiOutsideStringsIsASyntaxError) {
  const std::string text = kBase + "[run]\ngravity = 5\xC2\xB5m\n";
  const auto issues = issues_of(text);
  ASSERT_EQ(issues.size(), 1u) << dump(issues);
  expect_issue(issues, "test.toml:12:12", "",
               "TOML syntax error: character U+00B5 outside a string or comment");
  // ... but inside strings, comments and line-continued multi-line strings they are fine.
  const std::string ok =
      kBase + "# \xCE\xBC comment\n[run]\nname = \"\"\"a\\\n  \xCE\xBC \\\"\"\"\"\"\n";
  EXPECT_EQ(read_scenario_string(ok, kScenarioFile).run.name, "a\xCE\xBC \"\"");
  const auto escaped = issues_of(kBase + "[run]\nname = \"\\\xCE\xBC\"\n");
  ASSERT_EQ(escaped.size(), 1u);
  EXPECT_NE(escaped[0].message.find("after a backslash"), std::string::npos);
}

}  // namespace
}  // namespace fragdem::io

TEST(ScenarioReader, OedometerPsdStrainsAreQuantities) {
  // lab.psd_strains is declared as a list of dimensionless quantities: "4.4 %" is 0.044.
  const std::string file = std::string(FRAGDEM_SOURCE_DIR) + "/examples/chapter4/oedometer.toml";
  const auto s = fragdem::io::read_scenario_file(file, {"lab.psd_strains=[0, \"4.4 %\", 0.1]"});
  const auto* oedometer = s.lab.as<fragdem::io::OedometerTest>();
  ASSERT_NE(oedometer, nullptr);
  ASSERT_EQ(oedometer->psd_strains.size(), 3u);
  EXPECT_DOUBLE_EQ(oedometer->psd_strains[1], 0.044);
  EXPECT_THROW(fragdem::io::read_scenario_file(file, {"lab.psd_strains=[0.1, \"4.4 %\"]"}),
               fragdem::ScenarioError);
}
