// Turns a validated Scenario into a World and the Engine's options.  Validation already
// happened in the reader; what is checked here needs the assembled World (generated
// particles, servo areas) and is reported the same way, as ScenarioIssues.
#pragma once
#include "fragdem/engine/engine.hpp"
#include "fragdem/io/scenario.hpp"
#include "fragdem/world/world.hpp"

namespace fragdem::lab {

struct BuiltWorld {
  world::World world;
  engine::EngineOptions options;
};

// threads_override > 0 replaces run.threads (the --threads flag).
BuiltWorld build_world(const io::Scenario& scenario, int threads_override = 0);

// Effective thread count: 0 = all cores.
int resolve_threads(int requested);

}  // namespace fragdem::lab
