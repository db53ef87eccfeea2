// The registration table of the laboratory tests: each test's configuration type
// (io/lab_tests.hpp) -> its Protocol.  A test in that list without an entry here does not
// compile.
#include <variant>

#include "fragdem/lab/protocol.hpp"

namespace fragdem::lab {

// Each test's protocol, defined in its own file.
const Protocol& grain_crushing_protocol();  // crush_lab.cpp
const Protocol& oedometer_protocol();       // oedometer_protocol.cpp
const Protocol& concrete_protocol();        // concrete_protocol.cpp
const Protocol& triaxial_protocol();        // triaxial_protocol.cpp

namespace {

// A scenario without [lab]: no walls, stages, columns or results of a test.
class NoTest final : public Protocol {};

const Protocol& protocol_of(const io::NoLabTest& /*test*/) {
  static const NoTest p;
  return p;
}
const Protocol& protocol_of(const io::SingleGrainCrushTest& /*test, or shielding*/) {
  return grain_crushing_protocol();
}
const Protocol& protocol_of(const io::OedometerTest& /*test*/) { return oedometer_protocol(); }
const Protocol& protocol_of(const io::ConcreteTest& /*brazilian or uniaxial*/) {
  return concrete_protocol();
}
const Protocol& protocol_of(const io::TriaxialTest& /*test*/) { return triaxial_protocol(); }

}  // namespace

const Protocol& protocol_for(const io::Scenario& s) {
  return std::visit([](const auto& test) -> const Protocol& { return protocol_of(test); },
                    s.lab.test);
}

}  // namespace fragdem::lab
