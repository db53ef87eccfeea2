// Stages and stop rules (SCENARIO.md [[stage]]): what a stage changes when it starts (`set`)
// and when it is over (`until`).  A stop rule reports its progress as a fraction in [0, 1]
// so the progress bar and the stop test share one definition.
#pragma once
#include <string>
#include <vector>

#include "fragdem/engine/engine.hpp"
#include "fragdem/io/scenario.hpp"
#include "fragdem/world/world.hpp"

namespace fragdem::lab {

// The loading curve of a fragmentation stage: force F (mean compressive force on the two
// walls) against the approach u of the walls since the stage start.  The first fragmentation
// is the first time F falls below (1 - drop) x the running peak of F, or the grain splits: its
// largest bonded piece holds less than (1 - split) of the mass of the bonded balls (counted
// every 50 steps once bonds have broken).  The peak then is the "first peak" of seed sec.
// 3.2.2 (force, approach and broken bonds at the running maximum of F before that moment).
struct FragmentationMonitor {
  double peak_force = 0;            // running maximum of F until fragmentation [N]
  double peak_displacement = 0;     // u at that maximum [m]
  long long peak_bonds_broken = 0;  // bonds broken (since the run start) at that maximum
  double peak_time = 0;             // [s]
  bool fragmented = false;
  double fragmentation_displacement = 0;  // u when the drop was seen [m]
  double force = 0, displacement = 0;     // the latest values
  long long checked_breaks = 0;           // bond breaks when the fragments were last counted
  long long checked_step = -1000000;
  double largest_fraction = 1;  // largest bonded piece / grain mass, last count
  int trigger = 0;              // 1: force drop, 2: split
};

// The state at the start of a stage that its stop rule is measured from.
struct StageOrigin {
  long long step = 0;
  double time = 0;                // [s]
  std::vector<Vec3> wall_points;  // [m]
  double gap = 0;                 // axial_strain, fragmentation: initial wall gap [m]
  long long bonds_broken = 0;     // bonds broken before the stage
  FragmentationMonitor monitor;   // fragmentation: updated as the stage runs
};

StageOrigin stage_origin(const io::StopRule& rule, const world::World& world);

// Fraction of the stop rule reached, in [0, 1]; the stage ends at 1.
//   time              : (t - t0) / value            (the stage's own duration)
//   steps             : (n - n0) / value
//   wall_displacement : |x_wall - x_wall,0| / value
//   axial_strain      : (1 - gap / gap0) / value,   gap = |(x_wall - x_base) . n_wall|
//   equilibrium       : value / unbalanced-force ratio once the stage has run 10 steps
//                       (ratio = mean |resultant| / mean |contact force|; infinite when
//                       particles feel a force but touch nothing)
//   bonds_broken      : bonds broken since the stage start / value
//   fragmentation     : 0 until the drop; then (u - u_drop) / then; 1 at max_displacement
// The fragmentation rule updates origin.monitor, so call this once per step.
double stop_progress(const io::StopRule& rule, StageOrigin& origin, const world::World& world,
                     const engine::Engine& engine);

// What the progress line shows for a stage: how far its stop rule is, as a fraction that
// measures something a user can read (stop_progress() is the stop test itself), and what the
// fraction is made of.
//   fragmentation : the half before the drop is the larger of the load's fall from its running
//                   peak over `drop` and the travel over max_displacement; the half after it,
//                   the travel past the drop over `then`; detail: F/Fpeak and the travel
//   equilibrium   : the unbalanced-force ratio on a log scale, from its first value in the stage
//                   to the target
//   others        : stop_progress()
struct ProgressView {
  double fraction = -1;  // [0, 1], < 0 when unknown
  std::string detail;
};
// `first_ratio`: the equilibrium ratio when first seen in the stage, kept by the caller
// (0 = not yet seen).
ProgressView progress_view(const io::StopRule& rule, const StageOrigin& origin,
                           const world::World& world, const engine::Engine& engine,
                           double stop_fraction, double& first_ratio);

// The mean compressive force on two facing walls [N] and their approach since their start
// positions [m], along the first wall's normal.
double loading_force(const world::World& world, int wall, int base_wall);
double wall_approach(const world::World& world, int wall, int base_wall);

class Protocol;

// Applies one `set` action at a stage start (keys validated by the reader); a "lab." action
// goes to the test's protocol.
void apply_set(const io::SetAction& action, world::World& world, engine::Engine& engine,
               const Protocol& protocol);

}  // namespace fragdem::lab
