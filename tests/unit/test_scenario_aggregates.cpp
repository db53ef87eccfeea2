// [generate.aggregates] of a bonded_specimen (concrete, seed sec. 6.3.3): what the reader takes
// from a valid table, and the FILE:LINE, key and expectation it reports for each mistake.
#include <gtest/gtest.h>

#include <string>

#include "support/mortar_specimen.hpp"
#include "support/scenario_issues.hpp"

using namespace fragdem;
using namespace fragdem::test_support;

// A named namespace, not an anonymous one: the unity build puts several test files into one
// translation unit, where their helpers would clash.
namespace scenario_aggregates_test {

std::string base(const std::string& aggregates) {
  return mortar_cylinder_text("", std::string("[generate.aggregates]\ntemplates = \"") +
                                      FRAGDEM_SOURCE_DIR + "/examples/chapter6/aggregates\"\n" +
                                      aggregates);
}

const std::string kGood =
    "sieve = [\"4.75 mm\", \"6.3 mm\", 9.5e-3]\npercent_passing = [0, 40, 100]\nbond = "
    "\"granite\"\n";

TEST(ScenarioAggregates, ReadsTheGradingInSIAndTheDefaults) {
  const auto s = io::read_scenario_string(
      base(kGood + "itz_contact_ratio = 0.6\nseed = 7\nvoid_clearance = \"4.5 mm\"\n"),
      kScenarioFile);
  const auto& g = std::get<io::BondedSpecimenGenerator>(s.generators.at(0));
  ASSERT_TRUE(g.aggregates.has_value());
  const auto& a = *g.aggregates;
  ASSERT_EQ(a.grading.sieve.size(), 3u);
  EXPECT_DOUBLE_EQ(a.grading.sieve[0], 4.75e-3);
  EXPECT_DOUBLE_EQ(a.grading.sieve[1], 6.3e-3);
  EXPECT_DOUBLE_EQ(a.grading.sieve[2], 9.5e-3);
  EXPECT_EQ(a.grading.percent_passing, (std::vector<double>{0, 40, 100}));
  EXPECT_DOUBLE_EQ(a.itz_contact_ratio, 0.6);
  EXPECT_DOUBLE_EQ(a.fraction, 0.45);    // seed sec. 6.5.2
  EXPECT_DOUBLE_EQ(a.void_ratio, 0.04);  // seed step 6
  EXPECT_DOUBLE_EQ(a.void_clearance, 4.5e-3);
  EXPECT_EQ(a.bond, "granite");
  EXPECT_TRUE(a.interface_bond.empty());
  EXPECT_EQ(a.seed, 7u);
  EXPECT_EQ(a.placement.boundary, genesis::AggregateBoundary::kCut);
}

TEST(ScenarioAggregates, EachMistakeIsReportedAtItsLineAndKey) {
  const std::string p = "generate[0].aggregates.";
  {
    const std::string t =
        base("sieve = [\"4.75 mm\", \"6 kg\"]\npercent_passing = [0, 100]\nbond = \"granite\"\n");
    expect_issue(issues_of(t), at(t, "\"6 kg\""), p + "sieve[1]", "length");
  }
  {
    const std::string t = base(
        "sieve = [\"4.75 mm\", \"9.5 mm\"]\npercent_passing = [0, 40, 100]\nbond = \"granite\"\n");
    expect_issue(issues_of(t), at(t, "[0, 40, 100]"), p + "percent_passing",
                 "3 values for 2 sieves");
  }
  {
    const std::string t =
        base("sieve = [\"9.5 mm\", \"4.75 mm\"]\npercent_passing = [0, 100]\nbond = \"granite\"\n");
    expect_issue(issues_of(t), at(t, "[\"9.5 mm\""), p + "sieve", "expected sieves increasing");
  }
  {
    const std::string t =
        base("sieve = [\"4.75 mm\", \"9.5 mm\"]\npercent_passing = [0, 90]\nbond = \"granite\"\n");
    expect_issue(issues_of(t), at(t, "[\"4.75 mm\""), p + "sieve", "100");
  }
  {
    const std::string t = base(kGood + "interface_bond = \"nope\"\n");
    expect_issue(issues_of(t), at(t, "\"nope\""), p + "interface_bond", "nope");
  }
  {
    std::string t = base(kGood);
    const std::string dir = "/examples/chapter6/aggregates";
    t.replace(t.find(dir), dir.size(), "/examples/chapter6/no_such_dir");
    expect_issue(issues_of(t), at(t, "\"" FRAGDEM_SOURCE_DIR), p + "templates", "no folder");
  }
  {
    const std::string t = base(kGood + "itz_contact_ratio = 1.2\n");
    expect_issue(issues_of(t), at(t, "1.2"), p + "itz_contact_ratio", "[0, 1]");
  }
  {
    const std::string t = base(kGood + "void_clearance = \"-2 mm\"\n");
    expect_issue(issues_of(t), at(t, "\"-2 mm\""), p + "void_clearance", ">= 0");
  }
  {
    const std::string t = base("percent_passing = [0, 100]\nbond = \"granite\"\n");
    expect_issue(issues_of(t), at(t, "[generate.aggregates]", 0), p + "sieve",
                 "missing required key");
  }
}

}  // namespace scenario_aggregates_test
