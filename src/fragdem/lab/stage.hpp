// Stages and stop rules (SCENARIO.md [[stage]]): what a stage changes when it starts (`set`)
// and when it is over (`until`).  A stop rule reports its progress as a fraction in [0, 1]
// so the progress bar and the stop test share one definition.
#pragma once
#include <vector>

#include "fragdem/engine/engine.hpp"
#include "fragdem/io/scenario.hpp"
#include "fragdem/world/world.hpp"

namespace fragdem::lab {

// The state at the start of a stage that its stop rule is measured from.
struct StageOrigin {
  long long step = 0;
  double time = 0;               // [s]
  std::vector<Vec3> wall_points; // [m]
  double gap = 0;                // axial_strain: initial wall gap [m]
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
double stop_progress(const io::StopRule& rule, const StageOrigin& origin, const world::World& world,
                     const engine::Engine& engine);


// Applies one `set` action at a stage start (keys validated by the reader).
void apply_set(const io::SetAction& action, world::World& world, engine::Engine& engine);

}  // namespace fragdem::lab
