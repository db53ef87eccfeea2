// The contacts of each particle as the last step left them: point and force on the particle,
// for grain stresses (measure/grain_stress.hpp, seed eq. 2.16) and breakage criteria.
//
// Sources, all acting on the particle at a point:
//   sphere-sphere contacts  force recorded by the force pass, at the midpoint of the overlap
//                           x_i + (R_i - delta/2) n  (the same lever arm the torques use);
//   sphere-wall contacts    force recorded by the force pass, at x_i - (R_i - delta/2) n;
//   intact bonds            force from the bond's stored state (bond::force_on_b),
//                           at the bond's contact point x_a + (d + R_a - R_b)/2 n.
// Bonds are included because a bonded ball carries load through them exactly as through a
// contact (the bond and the contact act in parallel, Potyondy & Cundall 2004).
// Read-only: a measurement of the state, never a change of it.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "fragdem/engine/engine.hpp"
#include "fragdem/measure/grain_stress.hpp"

namespace fragdem::engine {

// CSR by slot: the contacts of slot i are contacts[offset[i] .. offset[i+1]).
struct ParticleContacts {
  std::vector<std::uint32_t> offset;
  std::vector<measure::GrainContact> contacts;
  [[nodiscard]] std::span<const measure::GrainContact> of(std::size_t slot) const {
    return {contacts.data() + offset[slot], contacts.data() + offset[slot + 1]};
  }
};

// include[slot] != 0 selects the particles whose contacts are gathered (empty: all).  Requires
// engine.contact_forces_current() (request_contact_forces() before the step); throws
// std::logic_error otherwise.
ParticleContacts gather_particle_contacts(const Engine& engine,
                                          std::span<const std::uint8_t> include = {});

}  // namespace fragdem::engine
