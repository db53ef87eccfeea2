// Engine state for checkpoints: saved and restored without recomputing anything, so that a
// resumed run continues bit-identically (same forces, same summation order).
#include <algorithm>
#include <limits>

#include "fragdem/engine/engine.hpp"

namespace fragdem::engine {

Engine::State Engine::state() const {
  return {dt_,        dt_set_,    ledger_,          diag_,
          domain_lo_, domain_hi_, scaled_inv_mass_, scaled_inv_inertia_};
}

void Engine::restore(const State& s) {
  set_pair_table();
  threads_ = effective_threads(opt_, world_.particles.size());
  rmin_ = std::numeric_limits<double>::max();
  for (double r : world_.particles.radius) rmin_ = std::min(rmin_, r);
  if (list_.skin <= 0) list_.skin = opt_.skin >= 0 ? opt_.skin : 0.2 * rmin_;
  dt_ = s.dt;
  dt_set_ = s.dt_set;
  ledger_ = s.ledger;
  diag_ = s.diagnostics;
  domain_lo_ = s.domain_lo;
  domain_hi_ = s.domain_hi;
  scaled_inv_mass_ = s.scaled_inv_mass;
  scaled_inv_inertia_ = s.scaled_inv_inertia;
  thread_force_.assign(static_cast<std::size_t>(threads_), {});
  ranges_build_ = -1;
  thread_torque_.assign(static_cast<std::size_t>(threads_), {});
  thread_dissipative_.assign(static_cast<std::size_t>(threads_), {});
  tally_.assign(static_cast<std::size_t>(threads_), ThreadTally{});
  initialised_ = true;
}

}  // namespace fragdem::engine
