// [lab] test = "brazilian" | "uniaxial" (seed sec. 6.2): the first bonded_specimen generator's
// disc split, or cylinder compressed, between two platens.  The protocol:
// lab/protocols/concrete_lab.hpp.
#pragma once
#include <optional>
#include <string_view>

#include "fragdem/io/lab_tests/platen_loading.hpp"

namespace fragdem::io {

struct ConcreteTest : PlatenLoading, FragmentationStop {
  std::optional<double> wall_friction;  // specimen-platen friction (default: the mixing rule)
};

struct BrazilianTest : ConcreteTest {
  static constexpr std::string_view kName = "brazilian";
  static constexpr std::string_view kSummary =
      "a bonded_specimen disc split between two platens: tensile strength (seed sec. 6.2)";
  static const LabKeys<BrazilianTest>& keys();
  static void check(const TableReader& t, ReadContext& c, BrazilianTest& test);
};

struct UniaxialTest : ConcreteTest {
  static constexpr std::string_view kName = "uniaxial";
  static constexpr std::string_view kSummary =
      "a bonded_specimen cylinder compressed between two platens: strength and modulus (seed "
      "sec. 6.2)";
  static const LabKeys<UniaxialTest>& keys();
  static void check(const TableReader& t, ReadContext& c, UniaxialTest& test);
};

}  // namespace fragdem::io
