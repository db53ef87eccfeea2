// The laboratory tests a scenario's [lab] table may name, in one list.  Each test declares its
// configuration and its keys in its own header (lab_tests/), and its protocol in lab/; the
// [lab] reader, the key table, `fragdem info` and the run.json echo iterate this list
// (io/lab_catalogue.cpp).  How to add a test: docs/architecture.md.
#pragma once
#include <string_view>
#include <type_traits>
#include <variant>

#include "fragdem/core/error.hpp"
#include "fragdem/io/lab_tests/concrete.hpp"
#include "fragdem/io/lab_tests/grain_crushing.hpp"
#include "fragdem/io/lab_tests/oedometer.hpp"
#include "fragdem/io/lab_tests/triaxial.hpp"

namespace fragdem::io {

// A scenario without [lab].
struct NoLabTest {
  static constexpr std::string_view kName = "none";
};

using LabTestConfig = std::variant<NoLabTest, SingleGrainCrushTest, ShieldingTest, OedometerTest,
                                   BrazilianTest, UniaxialTest, TriaxialTest>;

// [lab]: a laboratory test that adds walls, stages, history columns and results.
struct LabConfig {
  LabTestConfig test;
  SourcePosition where;

  [[nodiscard]] bool active() const { return !std::holds_alternative<NoLabTest>(test); }
  [[nodiscard]] std::string_view name() const {
    return std::visit([](const auto& t) { return std::decay_t<decltype(t)>::kName; }, test);
  }
  // The test's configuration, if it is a `T` (or derives from one: a ShieldingTest is a
  // SingleGrainCrushTest); nullptr otherwise.
  template <class T>
  [[nodiscard]] const T* as() const {
    return std::visit(
        [](const auto& t) -> const T* {
          if constexpr (std::is_base_of_v<T, std::decay_t<decltype(t)>>)
            return &t;
          else
            return nullptr;
        },
        test);
  }
};

}  // namespace fragdem::io
