// Critical time step of explicit DEM integration.
//   Hertz-Mindlin: the Rayleigh-wave time  t_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766)
//                  (Li, Xu & Thornton 2005, Powder Technol. 160:219; used by LIGGGHTS/EDEM)
//   linear:        t = sqrt(m / k_n) per particle (the single-spring bound 2 sqrt(m/k) with a
//                  factor 2 to spare for several contacts; PFC manual convention)
//   rolling:       the law's bound times the rolling model's ratio (<= 1), where a rolling
//                  spring makes the spin faster than the normal oscillation
// The minimum over particles and their possible partners (all materials present, walls).
#pragma once
#include "fragdem/contact/pair_table.hpp"
#include "fragdem/world/world.hpp"

namespace fragdem::engine {

double critical_step(const world::World& world, const contact::PairTable& table);

}  // namespace fragdem::engine
