// docs/scenario-reference.md must show exactly the keys the reader accepts: the part between
// the markers is scenario_reference_markdown().  To regenerate it after changing
// io/scenario_keys.cpp, run this test with FRAGDEM_REGENERATE_DOCS=1.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "fragdem/io/scenario_keys.hpp"

namespace fragdem::io {
namespace {

constexpr const char* kBegin = "<!-- BEGIN GENERATED: scenario_reference_markdown() -->\n";
constexpr const char* kEnd = "<!-- END GENERATED -->\n";
const std::string kDocPath = std::string(FRAGDEM_SOURCE_DIR) + "/docs/scenario-reference.md";

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ScenarioReferenceDoc, MatchesTheKeyList) {
  std::string doc = read_all(kDocPath);
  ASSERT_FALSE(doc.empty()) << "cannot read " << kDocPath;
  const auto begin = doc.find(kBegin);
  const auto end = doc.find(kEnd);
  ASSERT_NE(begin, std::string::npos) << "marker missing: " << kBegin;
  ASSERT_NE(end, std::string::npos) << "marker missing: " << kEnd;
  ASSERT_LT(begin, end);
  const auto first = begin + std::string(kBegin).size();
  const std::string generated = scenario_reference_markdown();
  if (std::getenv("FRAGDEM_REGENERATE_DOCS")) {
    doc.replace(first, end - first, generated);
    std::ofstream(kDocPath, std::ios::binary) << doc;
    GTEST_SKIP() << "regenerated " << kDocPath;
  }
  EXPECT_EQ(doc.substr(first, end - first), generated)
      << kDocPath
      << " is out of date; rerun this test with FRAGDEM_REGENERATE_DOCS=1 and commit the diff";
}

TEST(ScenarioReferenceDoc, EveryKeyIsDocumented) {
  const std::string generated = scenario_reference_markdown();
  for (const auto& spec : scenario_keys()) {
    if (spec.path.find_first_of(".[") == std::string::npos) continue;  // sections are headings
    EXPECT_NE(generated.find("`" + spec.path + "`"), std::string::npos) << spec.path;
    EXPECT_FALSE(spec.description.empty()) << spec.path;
  }
  EXPECT_NE(
      generated.find("| `material[].young` | quantity | pressure [Pa], e.g. `\"12 MPa\"` | > 0 |"),
      std::string::npos)
      << generated;
}

}  // namespace
}  // namespace fragdem::io
