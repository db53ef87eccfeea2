// Turns a validated Scenario into a World and the Engine's options.  Validation already
// happened in the reader; what is checked here needs the assembled World (generated
// particles, servo areas) and is reported the same way, as ScenarioIssues.
#pragma once
#include "fragdem/engine/engine.hpp"
#include "fragdem/io/scenario.hpp"
#include "fragdem/lab/bonded_specimen.hpp"
#include "fragdem/world/world.hpp"

namespace fragdem::lab {

struct BuiltWorld {
  world::World world;
  engine::EngineOptions options;
  std::vector<SpecimenReport> specimens;  // one per bonded_specimen generator, for run.json
};

// threads_override > 0 replaces run.threads (the --threads flag).  run_genesis = false (for
// `fragdem check`, and for `fragdem resume`, whose checkpoint holds the specimen) checks a
// bonded_specimen's bond type but does not make the specimen, whose genesis runs a simulation
// of its own (minutes at the seed's size).
BuiltWorld build_world(const io::Scenario& scenario, int threads_override = 0,
                       bool run_genesis = true);

// Effective thread count: 0 = all cores.
int resolve_threads(int requested);

}  // namespace fragdem::lab
