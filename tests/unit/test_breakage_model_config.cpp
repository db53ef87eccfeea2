// The [breakage_mechanics] input of `fragdem breakage-model` (run/breakage_model_config.hpp):
// the examples read, every problem is reported with its line and key, overrides apply.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "fragdem/core/error.hpp"
#include "fragdem/run/breakage_model_config.hpp"

namespace fragdem::run {
namespace {

std::vector<ScenarioIssue> issues_of(const std::string& text,
                                     const std::vector<std::string>& overrides = {}) {
  try {
    (void)read_breakage_model_string(text, "bm.toml", overrides);
  } catch (const ScenarioError& e) {
    return e.issues();
  }
  return {};
}

bool has_issue(const std::vector<ScenarioIssue>& issues, const std::string& key, int line,
               const std::string& needle) {
  for (const auto& i : issues)
    if (i.key_path == key && i.where.line == line && i.message.find(needle) != std::string::npos)
      return true;
  return false;
}

TEST(BreakageMechanicsConfig, ExamplesRead) {
  const std::string dir = std::string(FRAGDEM_SOURCE_DIR) + "/examples/chapter5/breakage_model/";
  const auto iso = read_breakage_model_file(dir + "breakage_mechanics_isotropic.toml");
  EXPECT_EQ(iso.loading.path, theory::LoadingPath::kIsotropic);
  EXPECT_NEAR(iso.coupling.omega, std::numbers::pi / 6, 1e-15);
  EXPECT_DOUBLE_EQ(iso.parameters.critical_breakage_energy, 100e3);
  EXPECT_DOUBLE_EQ(iso.loading.final_strain, 0.3);
  const auto oed = read_breakage_model_file(dir + "breakage_mechanics_oedometric.toml");
  EXPECT_EQ(oed.loading.path, theory::LoadingPath::kOedometric);
  EXPECT_EQ(oed.coupling.kind, theory::CouplingKind::kProportional);
}

TEST(BreakageMechanicsConfig, ReportsEveryProblemWithLineAndKey) {
  const std::string text =
      "[breakage_mechanics]\n"             // 1
      "reference_pressure = \"100 kg\"\n"  // 2: wrong dimension
      "bulk_stiffnes = 200\n"              // 3: misspelt
      "grading_index = 1.5\n"              // 4: out of range
      "coupling = \"proportional\"\n"      // 5
      "omega = \"30 deg\"\n"               // 6: not with proportional
      "final_volumetric_strain = 0.2\n"    // 7
      "final_pressure = \"10 MPa\"\n"      // 8: both ends given
      "increments = 0\n";                  // 9
  const auto issues = issues_of(text);
  EXPECT_TRUE(has_issue(issues, "breakage_mechanics.reference_pressure", 2, "pressure"));
  EXPECT_TRUE(has_issue(issues, "breakage_mechanics.bulk_stiffnes", 3, "bulk_stiffness"));
  EXPECT_TRUE(has_issue(issues, "breakage_mechanics.grading_index", 4, "0 < theta <= 1"));
  EXPECT_TRUE(has_issue(issues, "breakage_mechanics.path", 1, "missing required key"));
  EXPECT_TRUE(has_issue(issues, "breakage_mechanics.omega", 6, "proportional"));
  EXPECT_TRUE(has_issue(issues, "breakage_mechanics.final_pressure", 8, "exactly one"));
  EXPECT_TRUE(has_issue(issues, "breakage_mechanics.increments", 9, "out of range"));
  for (const auto& i : issues) EXPECT_EQ(i.where.file, "bm.toml") << i.format();
}

TEST(BreakageMechanicsConfig, InitialPressureAboveOnsetIsReportedAtItsKey) {
  const auto issues = issues_of(
      "[breakage_mechanics]\npath = \"isotropic\"\ncoupling = \"constant\"\nomega = 0\n"
      "initial_pressure = \"20 MPa\"\nfinal_volumetric_strain = 0.1\n");
  EXPECT_TRUE(has_issue(issues, "breakage_mechanics.initial_pressure", 5, "critical breakage"));
}

TEST(BreakageMechanicsConfig, OverridesApplyAndAreChecked) {
  const std::string text =
      "[breakage_mechanics]\npath = \"oedometric\"\ncoupling = \"constant\"\n"
      "omega = \"30 deg\"\nfinal_axial_strain = 0.2\n";
  const auto c = read_breakage_model_string(
      text, "bm.toml", {"omega=60 deg", "breakage_mechanics.increments=50", "bulk_stiffness=300"});
  EXPECT_NEAR(c.coupling.omega, std::numbers::pi / 3, 1e-15);
  EXPECT_EQ(c.loading.increments, 50);
  EXPECT_DOUBLE_EQ(c.parameters.bulk_stiffness, 300);
  const auto issues = issues_of(text, {"omgea=1", "omega=\"120 deg\""});
  ASSERT_EQ(issues.size(), 2u);
  EXPECT_EQ(issues[0].where.file, "<command line>");
  EXPECT_NE(issues[0].message.find("did you mean `omega`"), std::string::npos);
  EXPECT_EQ(issues[1].where.line, 2);
  EXPECT_NE(issues[1].message.find("0 to 90 deg"), std::string::npos);
}

}  // namespace
}  // namespace fragdem::run
