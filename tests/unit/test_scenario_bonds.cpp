// The scenario keys of bonded grains and lab presets: [[bond_type]], [[bond]], the hcp_cluster
// generator and [lab].  Valid input reads to SI values; each kind of mistake is reported with
// its key path and what was expected.
#include <gtest/gtest.h>

#include "fragdem/io/scenario_reader.hpp"
#include "support/scenario_issues.hpp"

namespace fragdem::io {
namespace {

using test_support::issue_lines;

const std::string kGrain = R"toml(
[[material]]
name = "ball"
law = "linear"
density = "3581 kg/m^3"
kn = "1e5 N/m"
[[bond_type]]
name = "cement"
normal_stiffness = "1.6e13 N/m^3"
tensile_strength = "130 MPa"
[[generate]]
kind = "hcp_cluster"
material = "ball"
radius = "0.014 mm"
diameter = "0.729 mm"
layer_angle = "30 deg"
flatten = "5 %"
bond = "cement"
)toml";

const std::string kLab = R"toml(
[lab]
test = "single_grain_crush"
platen_velocity = "5e-7 mm/s"
)toml";

TEST(ScenarioBonds, GrainAndLabReadToSiValues) {
  const auto s = read_scenario_string(kGrain + kLab, "t.toml");
  ASSERT_EQ(s.generators.size(), 1u);
  const auto& g = std::get<HcpClusterGenerator>(s.generators[0]);
  EXPECT_DOUBLE_EQ(g.radius, 1.4e-5);
  EXPECT_DOUBLE_EQ(g.diameter, 7.29e-4);
  EXPECT_NEAR(g.layer_angle, std::numbers::pi / 6, 1e-15);
  EXPECT_DOUBLE_EQ(g.flatten, 0.05);
  EXPECT_DOUBLE_EQ(g.bond_gap, 1e-6 * 1.4e-5);
  ASSERT_EQ(s.bond_types.size(), 1u);
  EXPECT_DOUBLE_EQ(*s.bond_types[0].kn, 1.6e13);
  EXPECT_FALSE(s.bond_types[0].ks.has_value());  // defaults to kn when bonds are made
  EXPECT_DOUBLE_EQ(s.bond_types[0].tensile_strength, 1.3e8);
  const auto* crush = s.lab.as<SingleGrainCrushTest>();
  ASSERT_NE(crush, nullptr);
  EXPECT_EQ(s.lab.name(), "single_grain_crush");
  EXPECT_DOUBLE_EQ(crush->platen_velocity, 5e-10);
  EXPECT_DOUBLE_EQ(crush->kappa, 0.9);
  EXPECT_TRUE(s.stages.empty()) << "a lab preset brings its own stages";
}

TEST(ScenarioBonds, BondStiffnessMustBeGivenOneWay) {
  std::string none = kGrain;
  none.replace(none.find("normal_stiffness = \"1.6e13 N/m^3\"\n"), 34, "");
  EXPECT_NE(
      issue_lines(none + kLab).find("bond_type[0]: no bond stiffness; expected normal_stiffness"),
      std::string::npos)
      << issue_lines(none + kLab);
  std::string both = kGrain;
  both.insert(both.find("tensile_strength"), "young = \"10 GPa\"\n");
  EXPECT_NE(issue_lines(both + kLab).find("bond_type[0].young: both normal_stiffness and young"),
            std::string::npos);
}

TEST(ScenarioBonds, WrongUnitsAndUnknownNamesAreReported) {
  std::string units = kGrain;
  units.replace(units.find("1.6e13 N/m^3"), 12, "1.6e13 N/m");
  EXPECT_NE(issue_lines(units + kLab).find("bond_type[0].normal_stiffness"), std::string::npos);
  std::string name = kGrain;
  name.replace(name.find("bond = \"cement\""), 15, "bond = \"cemnet\"");
  const auto text = issue_lines(name + kLab);
  EXPECT_NE(text.find("generate[0].bond"), std::string::npos) << text;
  EXPECT_NE(text.find("cement"), std::string::npos)
      << "a near miss names the defined type: " << text;
}

TEST(ScenarioBonds, FlawsAreOneKindAtATime) {
  std::string both = kGrain + "porosity = 0.1\nflaw_count = 10\n" + kLab;
  EXPECT_NE(issue_lines(both).find("generate[0].flaw_count: both porosity and flaw_count"),
            std::string::npos);
  std::string out_of_range = kGrain + "porosity = 1.2\n" + kLab;
  EXPECT_NE(issue_lines(out_of_range).find("generate[0].porosity"), std::string::npos);
}

TEST(ScenarioBonds, ScatteredStrengthsNeedTheirParameter) {
  std::string normal = kGrain;
  normal.insert(normal.find("[[generate]]"), "strength_distribution = \"normal\"\n");
  EXPECT_NE(issue_lines(normal + kLab).find("needs strength_cv"), std::string::npos);
  std::string weibull = kGrain;
  weibull.insert(weibull.find("[[generate]]"), "strength_distribution = \"weibull\"\n");
  EXPECT_NE(issue_lines(weibull + kLab).find("needs weibull_modulus"), std::string::npos);
}

TEST(ScenarioBonds, ExplicitBondsNameTwoExistingParticles) {
  const std::string base = R"toml(
[[material]]
name = "m"
law = "linear"
density = 2500
kn = 1e5
[[bond_type]]
name = "b"
normal_stiffness = 1e12
tensile_strength = 1e8
[[particle]]
material = "m"
radius = 0.001
position = [0, 0, 0]
[[particle]]
material = "m"
radius = 0.001
position = [0.002, 0, 0]
[[stage]]
until = { steps = 1 }
)toml";
  EXPECT_EQ(issue_lines(base + "[[bond]]\nparticles = [0, 1]\ntype = \"b\"\n"), "(valid)");
  EXPECT_NE(issue_lines(base + "[[bond]]\nparticles = [0, 2]\ntype = \"b\"\n")
                .find("particle 2 does not exist"),
            std::string::npos);
  EXPECT_NE(issue_lines(base + "[[bond]]\nparticles = [1, 1]\ntype = \"b\"\n")
                .find("two different particles"),
            std::string::npos);
  EXPECT_NE(
      issue_lines(base + "[[bond]]\nparticles = [0]\ntype = \"b\"\n").find("expected exactly two"),
      std::string::npos);
}

TEST(ScenarioBonds, LabPresetsCheckTheirInputs) {
  const std::string no_grain = R"toml(
[[material]]
name = "m"
density = 2500
young = 1e9
[lab]
test = "single_grain_crush"
platen_velocity = 0.01
)toml";
  EXPECT_NE(issue_lines(no_grain).find("expected a [[generate]] entry with kind = \"hcp_cluster\""),
            std::string::npos);
  const std::string shield = kGrain + "[lab]\ntest = \"shielding\"\nplaten_velocity = 0.01\n";
  EXPECT_NE(issue_lines(shield).find("lab.shield_layout: missing required key"), std::string::npos)
      << issue_lines(shield);
  EXPECT_NE(issue_lines(shield + "shield_layout = \"10x4\"\n").find("expected 1, 3, 5 or 7"),
            std::string::npos);
  EXPECT_NE(issue_lines(shield + "shield_layout = \"ten\"\n").find("expected \"N1xN2\""),
            std::string::npos);
  EXPECT_NE(issue_lines(shield + "shield_layout = \"random\"\n").find("needs shield_count"),
            std::string::npos);
  EXPECT_EQ(issue_lines(shield + "shield_layout = \"10x3\"\n"), "(valid)");
  // shield keys belong to the shielding test only
  EXPECT_NE(issue_lines(kGrain + kLab + "shield_layout = \"10x3\"\n").find("lab.shield_layout"),
            std::string::npos);
}

TEST(ScenarioBonds, WithoutLabAStageIsRequired) {
  EXPECT_NE(issue_lines(kGrain).find("stage: missing required key `stage`"), std::string::npos)
      << issue_lines(kGrain);
}

}  // namespace
}  // namespace fragdem::io
