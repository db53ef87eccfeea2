// Input checks of the specimen compaction (lab/compacted_assembly.hpp): every impossible field
// is reported, together, with its key, before any work is done.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "fragdem/core/error.hpp"
#include "fragdem/lab/compacted_assembly.hpp"

namespace fragdem::lab {
namespace {

CompactionSpec good_spec() {
  CompactionSpec s;
  s.box_hi = Vec3(0.02, 0.02, 0.02);
  s.r_min = 1e-3;
  s.target_stress = 0.6e6;
  s.material.law = world::LawKind::kLinear;
  s.material.density = 2400;
  s.material.kn = 3e8;
  s.material.ks = 5e7;
  return s;
}

std::vector<std::string> keys_of(const CompactionSpec& s) {
  try {
    validate(s);
  } catch (const ScenarioError& e) {
    std::vector<std::string> keys;
    for (const auto& i : e.issues()) keys.push_back(i.key_path);
    return keys;
  }
  return {};
}

bool has(const std::vector<std::string>& keys, const std::string& k) {
  return std::find(keys.begin(), keys.end(), k) != keys.end();
}

TEST(CompactedAssemblySpec, AGoodSpecPasses) { EXPECT_NO_THROW(validate(good_spec())); }

TEST(CompactedAssemblySpec, ReportsEveryBadFieldTogether) {
  CompactionSpec s = good_spec();
  s.r_min = -1e-3;
  s.radius_ratio = 0.5;
  s.porosity = 0.9;
  s.target_stress = 0;
  s.material.density = 0;
  s.local_damping = 1.0;
  s.threads = 0;
  const auto keys = keys_of(s);
  for (const char* k : {"compaction.r_min", "compaction.radius_ratio", "compaction.porosity",
                        "compaction.target_stress", "compaction.material.density",
                        "compaction.local_damping", "compaction.threads"})
    EXPECT_TRUE(has(keys, k)) << k;
  EXPECT_THROW(compacted_assembly(s), ScenarioError);
}

TEST(CompactedAssemblySpec, RejectsAnInvertedOrTinyBox) {
  CompactionSpec s = good_spec();
  s.box_hi = Vec3(0.02, -0.01, 0.02);
  EXPECT_TRUE(has(keys_of(s), "compaction.box"));
  s.box_hi = Vec3(0.02, 0.02, 0.01);  // under 4 largest diameters (13.3 mm) along z
  EXPECT_TRUE(has(keys_of(s), "compaction.box"));
}

TEST(CompactedAssemblySpec, RejectsAStressTheStiffnessCannotCarry) {
  // 0.6 MPa on R ~ 1.3 mm spheres needs mean contact forces of ~3.5 N: with k = 1e5 N/m that
  // is an overlap of ~3 % of the radius, beyond the 2 % the stage allows.
  CompactionSpec s = good_spec();
  s.material.kn = 2e5;
  EXPECT_TRUE(has(keys_of(s), "compaction.target_stress"));
  s.material.kn = 2e7;  // ~0.3 %: fine
  EXPECT_FALSE(has(keys_of(s), "compaction.target_stress"));
}

TEST(CompactedAssemblySpec, RejectsALinearLawWithoutStiffness) {
  CompactionSpec s = good_spec();
  s.material.kn = 0;
  EXPECT_TRUE(has(keys_of(s), "compaction.material.kn"));
}

TEST(CompactedAssemblySpec, AcceptsTheLinearLawFromModuliOnlyWithAModulus) {
  CompactionSpec s = good_spec();
  s.material.kn = s.material.ks = 0;
  s.material.stiffness_from_moduli = true;  // k_n = 4 R E per ball (seed eqs. 6.6-6.7)
  EXPECT_TRUE(has(keys_of(s), "compaction.material.young"));
  s.material.young = 36.8e9;
  s.material.shear_modulus = 15.3e9;
  EXPECT_NO_THROW(validate(s));
}

}  // namespace
}  // namespace fragdem::lab
