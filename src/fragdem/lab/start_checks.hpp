// What cannot work, found before the first step (by `fragdem check` and by `fragdem run`
// alike), each reported at its place in the file:
//  - a wall that cuts through particles at the start (beyond run.overlap_tolerance of the
//    radius, the tolerance of particle overlaps): the first step would fling them off;
//  - a stop rule that can never be met: a displacement or strain rule on a wall that neither
//    moves nor has a servo in that stage, or an axial_strain rule whose wall moves away from
//    its base wall;
//  - a fixed run.dt above the critical time step (an error) or above half of it (a warning);
//  - a scenario whose particles need more memory than the machine has, estimated from the
//    generators before anything is allocated.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "fragdem/core/error.hpp"
#include "fragdem/io/scenario.hpp"
#include "fragdem/world/world.hpp"

namespace fragdem::lab {

// Walls of `world` (the scenario's, then a lab preset's) against its particles.
void check_walls_clear_of_particles(const io::Scenario& s, const world::World& world,
                                    std::vector<ScenarioIssue>& issues);

// The stop rules of `stages` (a preset's and the file's) given the walls as built.
void check_stop_rules_reachable(const std::vector<io::StageConfig>& stages,
                                const world::World& world, std::vector<ScenarioIssue>& issues);

struct TimeStepCheck {
  std::vector<ScenarioIssue> errors, warnings;
};
// A fixed run.dt against the critical step of the built world.
TimeStepCheck check_time_step(const io::Scenario& s, double dt_critical);

// Bytes a run of `particles` spheres holds (particle arrays, neighbour lists with contact
// history, cell grid, engine buffers): measured on lattices, see the model reference.
std::size_t memory_estimate(std::size_t particles);
// Particles the scenario's explicit entries and generators will make (lattice: exact;
// bonded specimen: its volume over the mean ball's; others: their count when given).
std::size_t particle_estimate(const io::Scenario& s);
// The machine's memory (MemTotal: what a run could have at best, so that a busy machine never
// refuses a run that fits), in bytes; 0 if unknown.
std::size_t machine_memory();
// An issue when the estimate exceeds the machine's memory.
void check_memory(const io::Scenario& s, std::vector<ScenarioIssue>& issues);

}  // namespace fragdem::lab
