// The laboratory presets of seed ch. 3, `[lab] test = "single_grain_crush" | "shielding"`.
// A preset expands into what a user could have written by hand: two disk platens touching the
// grain (seed sec. 3.2.2), optionally shielding disks tangent to it (sec. 3.3.1, table 3.2), and
// the stages that drive them; after the run it turns the loading curve and the fragments into
// results (first peak force, strength sigma = kappa F / d^2 of seed eq. 3.1, fragment count).
//
// Stages, run before any [[stage]] of the file:
//   settle (if settle_steps > 0)   nothing moves; gravity acts
//   shield (shielding only)        shielding walls approach the grain centre at shield_velocity
//                                  until the first bond breaks (seed sec. 3.3.1 step 3) or they
//                                  moved shield_max_travel
//   crush                          shields stop; platens approach at platen_velocity until the
//                                  first fragmentation plus post_peak_displacement
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "fragdem/core/error.hpp"
#include "fragdem/io/scenario.hpp"
#include "fragdem/lab/protocol.hpp"
#include "fragdem/lab/stage.hpp"
#include "fragdem/world/world.hpp"

namespace fragdem::lab {

// The grain of a lab test: the first hcp_cluster generator.
struct GrainInfo {
  int generator = -1;   // index in scenario.generators; -1: none
  double diameter = 0;  // D [m]
  Vec3 center = Vec3::Zero();
  double solid_fraction = 1;  // solid volume of the intact grain / (pi D^3 / 6)
};
GrainInfo grain_info(const io::Scenario& s, const world::World& w);

// Adds the platens and shielding walls to the World (called by build_world).
void add_lab_walls(const io::Scenario& s, world::World& w, std::vector<ScenarioIssue>& issues);

// The preset's stages, to run before the file's own.
std::vector<io::StageConfig> lab_stages(const io::Scenario& s, const world::World& w);

Results lab_results(const io::Scenario& s, const world::World& w,
                    const FragmentationMonitor& crush);

// Extra history columns of a lab run and their values now.
std::vector<std::string> lab_history_columns(const io::Scenario& s);
void lab_history_values(const io::Scenario& s, const world::World& w, std::vector<double>& out);

}  // namespace fragdem::lab
