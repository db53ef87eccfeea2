// Checkpoints: the complete state of a run (World, Engine, neighbour lists with contact
// history, and the driver's position in its stages) so that `fragdem resume DIR` continues
// bit-identically to an uninterrupted run with the same thread count.
// Layout in DIR/checkpoint/: state.bin (binary, versioned), scenario.toml (the scenario text
// the run was started from) and meta.json (file name, overrides, threads, the scenario's
// checksum, the changes made on resume).  A checkpoint is written whole into
// DIR/checkpoint.new/ and then swapped in, the previous one kept as checkpoint.old/ until the
// swap is done: a kill at any instant leaves one complete checkpoint.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fragdem/breakage/replacement.hpp"
#include "fragdem/engine/engine.hpp"
#include "fragdem/lab/bonded_specimen.hpp"
#include "fragdem/lab/protocol.hpp"
#include "fragdem/lab/stage.hpp"
#include "fragdem/world/world.hpp"

namespace fragdem::run {

// Where the driver stands: enough to re-enter the stage loop.
struct DriverState {
  int stage = 0;
  lab::StageOrigin origin;
  long long history_rows = 0;     // data rows in history.csv at the checkpoint
  long long snapshots = 0;        // snapshot files written
  double next_snapshot_time = 0;  // [s]
  std::vector<double> snapshot_times;
  std::vector<double> stage_wall_seconds;
  std::vector<long long> stage_steps;
  double wall_seconds = 0;          // run wall time before the checkpoint
  lab::FragmentationMonitor crush;  // the last finished fragmentation stage (lab results)
  std::vector<breakage::ReplacementEvent> grain_breaks;  // replacement breakage log
  std::int32_t next_cluster = 0;                         // first free cluster id for new fragments
  lab::ProtocolState protocol;                           // the test's counters (lab/protocol.hpp)
  // The bonded specimens' genesis reports (run.json): a resume takes the specimen from the
  // checkpoint and does not redo its genesis, which takes tens of minutes at the seed's size.
  std::vector<lab::SpecimenReport> specimens;
};

struct CheckpointMeta {
  std::string scenario_file;
  std::vector<std::string> overrides;  // --set of the run, then those of each resume
  int threads = 1;
  nlohmann::json changes = nlohmann::json::array();  // [{step, key, old, new}] made on resume
};

// FNV-1a of the text, as 16 hex digits: tells a hand-edited checkpoint/scenario.toml.
std::string text_checksum(const std::string& text);

void write_checkpoint(const std::string& dir, const world::World& world, engine::Engine& engine,
                      const DriverState& driver, const CheckpointMeta& meta,
                      const std::string& scenario_text);

// Removes DIR/checkpoint/ and the swap's checkpoint.new/ and checkpoint.old/.
void remove_checkpoints(const std::string& dir);

// Reads meta and scenario text only (to rebuild the configuration first).  Throws when the
// scenario text does not match the checksum written with it (edited by hand).
CheckpointMeta read_checkpoint_meta(const std::string& dir, std::string* scenario_text);

// Restores World state, Engine state and lists into an already built World/Engine.
DriverState read_checkpoint_state(const std::string& dir, world::World& world,
                                  engine::Engine& engine);

}  // namespace fragdem::run
