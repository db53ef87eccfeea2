// The energy ledger: every term of the work-energy balance of the particle system, in J.
//   residual = boundary_work + gravity_work + mass_scaling + spring_stiffening + initial
//              - (kinetic + strain + bond_strain + friction + rolling + viscous + local
//                 + bond_breakage + replacement - viscous_in_flight - local_in_flight)
// Work terms and dissipation are cumulative since the start of the run; kinetic and strain
// are the current values.  A small residual is the evidence that the terms are complete.
#pragma once

namespace fragdem::engine {

struct EnergyLedger {
  double kinetic_translational = 0;  // sum m v^2 / 2
  double kinetic_rotational = 0;     // sum I w^2 / 2
  double strain = 0;       // stored in contacts now (normal, tangential and rolling springs)
  double bond_strain = 0;  // stored in intact bonds now
  // Released by bonds when they failed, and dissipated by the damage of softening bonds as
  // they soften (bond/softening_bond.hpp): a softening bond pulled to failure books G_f A0.
  double bond_breakage = 0;
  double friction = 0;       // dissipated by Coulomb slip
  double rolling = 0;        // dissipated by the rolling model's limit (rolling slip)
  double viscous = 0;        // dissipated by normal and tangential dashpots
  double local_damping = 0;  // dissipated by Cundall's local non-viscous damping
  double boundary_work = 0;  // done by walls and imposed-velocity particles
  double gravity_work = 0;   // done by gravity on free particles
  // Removed by replacement breakage (seed ch. 4): the kinetic + stored energy of the system just
  // before the grains were replaced minus just after, summed over events.  Positive when the
  // replaced grains' contact energy and the lost mass's kinetic energy exceed the energy of the
  // new fragments' overlaps; negative when the insertion adds energy (an "energy jump").
  double replacement = 0;
  // Kinetic energy gained when density scaling changes a particle's fictitious mass or inertia
  // between two steps: (m_new - m_old) |v|^2 / 2 + (I_new - I_old) |w|^2 / 2 at the half-step
  // velocity, the one both masses act on.  Not physical: it measures what the fictitious
  // inertia does to the balance, and is zero without density scaling.
  double mass_scaling = 0;
  // Energy the total-form tangential springs gain when their stiffness changes with the
  // overlap at a fixed spring length: |s|^2 dk_t / 2 (Hertz-Mindlin k_t = 8 G* sqrt(R* delta);
  // zero for the linear law), and the same for a rolling spring whose stiffness follows S_n.  A
  // known property of the model, not an error: the stored energy k_t |s|^2 / 2 is not path
  // independent (docs/model-reference.md, energy ledger).
  double spring_stiffening = 0;
  // Parts of `viscous` and `local_damping` already booked (dt F(n+1) . v(n+1)) whose second
  // half-kick, at the start of the next step, has not yet taken them out of the kinetic
  // energy.  Not cumulative: the values of the last force evaluation (engine.cpp, above
  // pair_forces).
  double viscous_in_flight = 0, local_in_flight = 0;
  double initial = 0;  // kinetic + strain at the start

  [[nodiscard]] double kinetic() const { return kinetic_translational + kinetic_rotational; }
  [[nodiscard]] double damping() const { return viscous + local_damping; }
  [[nodiscard]] double stored() const { return strain + bond_strain; }
  [[nodiscard]] double dissipated() const {
    return friction + rolling + viscous + local_damping + bond_breakage + replacement;
  }
  [[nodiscard]] double residual() const {
    return boundary_work + gravity_work + mass_scaling + spring_stiffening + initial -
           (kinetic() + stored() + dissipated() - viscous_in_flight - local_in_flight);
  }
};

}  // namespace fragdem::engine
