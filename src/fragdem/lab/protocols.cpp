// The registration table of the laboratory tests: `[lab] test` -> its Protocol.
#include <stdexcept>

#include "fragdem/lab/protocol.hpp"

namespace fragdem::lab {

// Each test's protocol, defined in its own file.
const Protocol& grain_crushing_protocol();  // crush_lab.cpp
const Protocol& oedometer_protocol();       // oedometer_protocol.cpp
const Protocol& concrete_protocol();        // concrete_protocol.cpp

namespace {

// A scenario without [lab]: no walls, stages, columns or results of a test.
class NoTest final : public Protocol {};

struct Entry {
  io::LabTest test;
  const Protocol& (*protocol)();
};

const Protocol& no_test() {
  static const NoTest p;
  return p;
}

constexpr Entry kProtocols[] = {
    {io::LabTest::kNone, no_test},
    {io::LabTest::kSingleGrainCrush, grain_crushing_protocol},
    {io::LabTest::kShielding, grain_crushing_protocol},
    {io::LabTest::kOedometer, oedometer_protocol},
    {io::LabTest::kBrazilian, concrete_protocol},
    {io::LabTest::kUniaxial, concrete_protocol},
};

}  // namespace

const Protocol& protocol_for(const io::Scenario& s) {
  for (const auto& e : kProtocols)
    if (e.test == s.lab.test) return e.protocol();
  throw std::logic_error("a [lab] test without a protocol");
}

}  // namespace fragdem::lab
