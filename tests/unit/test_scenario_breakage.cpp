// The [breakage] section: valid input reads to SI values; every mistake is reported with its key
// path; and every name the key list offers (and the reference page documents) is one the
// breakage module accepts, so the two lists cannot drift apart.
#include <gtest/gtest.h>

#include "fragdem/breakage/criteria.hpp"
#include "fragdem/breakage/fragment_templates.hpp"
#include "fragdem/breakage/plane_rules.hpp"
#include "fragdem/breakage/strength.hpp"
#include "fragdem/io/scenario_keys.hpp"
#include "fragdem/io/scenario_reader.hpp"
#include "support/scenario_issues.hpp"

namespace fragdem::io {
namespace {

using test_support::issue_lines;

const std::string kBreakageBase = R"toml(
[[material]]
name = "zeolite"
density = "2180 kg/m^3"
young = "5.5 GPa"
poisson = 0.25
[[bond_type]]
name = "fragment"
young = "5.5 GPa"
shear_modulus = "2.2 GPa"
tensile_strength = "3.3 MPa"
radius_multiplier = 1.25
[[stage]]
name = "run"
until = { steps = 10 }
)toml";

const KeySpec& key(const std::string& path) {
  for (const auto& k : scenario_keys())
    if (k.path == path) return k;
  throw std::runtime_error("no key " + path);
}

}  // namespace

TEST(ScenarioBreakage, SeedTableReadsToSiValues) {
  const auto s = read_scenario_string(kBreakageBase + R"toml(
[breakage]
sigma0 = "12 MPa"
weibull_modulus = 3
min_diameter = "0.2 mm"
check_every = 10
max_generations = 4
fragment_bond = "fragment"
materials = ["zeolite"]
)toml",
                                      "t.toml");
  const auto& b = s.breakage;
  EXPECT_TRUE(b.enabled);
  EXPECT_DOUBLE_EQ(b.sigma0, 12e6);
  EXPECT_DOUBLE_EQ(b.weibull_modulus, 3.0);
  EXPECT_DOUBLE_EQ(b.min_diameter, 2e-4);
  EXPECT_EQ(b.check_every, 10);
  EXPECT_EQ(b.criterion, "max_contact_force");  // the seed's defaults
  EXPECT_EQ(b.plane, "seed");
  EXPECT_EQ(b.fragments, "hybrid17");
  EXPECT_EQ(b.mass, "lose");
  EXPECT_FALSE(b.reference_diameter.has_value());
  ASSERT_EQ(b.materials.size(), 1u);
  EXPECT_FALSE(read_scenario_string(kBreakageBase, "t.toml").breakage.enabled);
}

TEST(ScenarioBreakage, MistakesAreReportedWithTheirKeys) {
  const std::string bad = issue_lines(kBreakageBase + R"toml(
[breakage]
criterion = "max_force"
check_every = 0
fragments = "hybrid17"
materials = ["sand"]
)toml");
  EXPECT_NE(bad.find("breakage.sigma0"), std::string::npos) << bad;         // required
  EXPECT_NE(bad.find("breakage.criterion"), std::string::npos) << bad;      // not a choice
  EXPECT_NE(bad.find("breakage.check_every"), std::string::npos) << bad;    // >= 1
  EXPECT_NE(bad.find("breakage.fragment_bond"), std::string::npos) << bad;  // bonded template
  EXPECT_NE(bad.find("breakage.materials"), std::string::npos) << bad;      // unknown material
  const std::string bond =
      issue_lines(kBreakageBase + "[breakage]\nsigma0 = \"12 MPa\"\nfragment_bond = \"glue\"\n");
  EXPECT_NE(bond.find("breakage.fragment_bond"), std::string::npos) << bond;
  EXPECT_EQ(
      issue_lines(kBreakageBase + "[breakage]\nsigma0 = \"12 MPa\"\nfragments = \"ciantia14\"\n"),
      "(valid)")
      << "an unbonded template needs no fragment bond";
}

TEST(ScenarioBreakage, EveryDocumentedNameIsAcceptedByTheBreakageModule) {
  for (const auto& c : key("breakage.criterion").choices)
    EXPECT_TRUE(breakage::parse_criterion(c)) << c;
  for (const auto& c : key("breakage.strength").choices)
    EXPECT_TRUE(breakage::parse_strength_kind(c)) << c;
  for (const auto& c : key("breakage.fragments").choices)
    EXPECT_TRUE(breakage::parse_template_kind(c)) << c;
  for (const auto& c : key("breakage.plane").choices)
    EXPECT_NO_THROW(breakage::parse_plane_rule(c)) << c;
  // ... and the other way round: nothing the module offers is missing from the page.
  EXPECT_EQ(key("breakage.plane").choices.size(), breakage::kPlaneRuleCount);
  EXPECT_EQ(key("breakage.fragments").choices.size(), 4u);
  EXPECT_EQ(key("breakage.criterion").choices.size(), 5u);
}

}  // namespace fragdem::io
