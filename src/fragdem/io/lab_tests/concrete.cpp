#include "fragdem/io/lab_tests/concrete.hpp"

#include <fmt/format.h>

#include "fragdem/io/scenario_sections.hpp"

namespace fragdem::io {

using namespace dimension;
namespace {

template <class Test>
LabKeys<Test> concrete_keys() {
  LabKeys<Test> k;
  add_platen_loading_keys(k, "the specimen's material");
  add_fragmentation_keys(k, "0", "2 % of the loaded length");
  k.push_back(quantity_key<Test>(
      "wall_friction", &Test::wall_friction, kDimensionless, interval::kNonNegative,
      "Friction coefficient between the specimen and the platens (a large value makes the "
      "seed's fixed ends).",
      "mixing rule"));
  return k;
}

// The test loads the first bonded_specimen generator's specimen, of the shape it needs.
void require_specimen(const TableReader& t, ReadContext& c, std::string_view test,
                      SpecimenShape shape) {
  for (const auto& g : c.scenario.generators)
    if (const auto* b = std::get_if<BondedSpecimenGenerator>(&g)) {
      if (b->shape != shape)
        c.issues.add(b->where, "generate.shape",
                     fmt::format("lab test \"{}\" needs shape = \"{}\"", test,
                                 shape == SpecimenShape::kDisc ? "disc" : "cylinder"));
      return;
    }
  c.issues.add(t.where(), "lab.test",
               fmt::format("lab test \"{}\" loads a bonded specimen; expected a [[generate]] "
                           "entry with kind = \"bonded_specimen\"",
                           test));
}

}  // namespace

const LabKeys<BrazilianTest>& BrazilianTest::keys() {
  static const auto k = concrete_keys<BrazilianTest>();
  return k;
}

void BrazilianTest::check(const TableReader& t, ReadContext& c, BrazilianTest& /*test*/) {
  require_specimen(t, c, kName, SpecimenShape::kDisc);
}

const LabKeys<UniaxialTest>& UniaxialTest::keys() {
  static const auto k = concrete_keys<UniaxialTest>();
  return k;
}

void UniaxialTest::check(const TableReader& t, ReadContext& c, UniaxialTest& /*test*/) {
  require_specimen(t, c, kName, SpecimenShape::kCylinder);
}

}  // namespace fragdem::io
