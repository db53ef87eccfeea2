// The step loop: neighbour search, contact forces, body forces, integration, walls.
// The Engine knows nothing of scenario files or lab tests; protocols drive it (lab/).
//
// Integration is velocity Verlet (Swope et al. 1982), as in LAMMPS and LIGGGHTS:
//   v(n+1/2) = v(n) + dt/2 F(n)/m ;  x(n+1) = x(n) + dt v(n+1/2)
//   F(n+1) from x(n+1), v(n+1/2)  (dashpots use the half-step velocity)
//   v(n+1) = v(n+1/2) + dt/2 F(n+1)/m ;  the same for w with torque and I = 2/5 m R^2.
// Spheres have isotropic inertia, so no orientation is needed for the dynamics.
#pragma once
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "fragdem/contact/contact_model.hpp"
#include "fragdem/contact/pair_table.hpp"
#include "fragdem/engine/dissipative_forces.hpp"
#include "fragdem/engine/energy_ledger.hpp"
#include "fragdem/neighbor/verlet_list.hpp"
#include "fragdem/world/world.hpp"

namespace fragdem::engine {

struct EngineOptions {
  double dt = 0;  // [s]; <= 0: auto (dt_safety x critical step)
  double dt_safety = 0.2;
  double skin = -1;  // Verlet skin [m]; < 0: 0.2 x the smallest radius
  int threads = 1;
  // Below this many particles per thread the run uses fewer threads: fork/join and the
  // per-thread buffers cost more than they save on small systems.
  int min_particles_per_thread = 2000;
  int sort_every = 20;  // spatial sort every N neighbour rebuilds (0 = never)
  bool density_scaling = false;
  // Dashpot dissipation booked exactly for the integrator (per-particle sums, engine.cpp above
  // pair_forces); false books it at the half-step velocity, first order in dt, and saves the
  // per-contact accumulation (about 15 % of a damped granular settle).
  bool exact_dissipation = true;
  double max_overlap_ratio = 0.5;  // overlap / smaller radius beyond which the run fails
  double domain_margin = -1;       // particles farther than this outside the initial box escape [m]
};

// Per-step diagnostics that the force pass produces anyway.
struct StepDiagnostics {
  std::size_t contacts = 0;          // touching sphere-sphere and sphere-wall pairs
  double mean_contact_force = 0;     // [N]
  double mean_unbalanced_force = 0;  // mean |resultant| over free particles [N]
  double mean_weight = 0;            // mean m |g| over free particles [N]
  double max_overlap_ratio = 0;      // max delta / min(R_i, R_j)
  std::size_t bonds = 0;             // intact bonds after the step
  std::size_t bonds_broken = 0;      // bonds that failed during the step
  // Density scaling: the masses the dynamics use over the real masses, summed over the free
  // particles (1 without scaling).  Reported so that a quasi-static run shows how much
  // fictitious inertia it needed, e.g. for the small balls of fragment clusters.
  double scaled_mass_ratio = 1.0;
  // Infinite when particles feel a force (gravity) but touch nothing: far from equilibrium.
  [[nodiscard]] double unbalanced_force_ratio() const {
    if (mean_contact_force > 0) return mean_unbalanced_force / mean_contact_force;
    return mean_unbalanced_force > 0 ? std::numeric_limits<double>::infinity() : 0.0;
  }
  // The same resultant against the weight: a grain in free fall has a resultant equal to its
  // weight, however large the contact forces of the grains that are landing meanwhile.
  [[nodiscard]] double unbalanced_to_weight_ratio() const {
    return mean_weight > 0 ? mean_unbalanced_force / mean_weight : 0.0;
  }
};

// Threads actually used for a system of this size (see min_particles_per_thread).
int effective_threads(const EngineOptions& options, std::size_t particles);

class Engine {
 public:
  Engine(world::World& world, const EngineOptions& options);

  // Call once the World is complete or whenever particles/materials changed.
  void initialise();
  // One time step.  `diagnostics` = false skips what only reports need (strain energy, kinetic
  // energy, mean forces): dissipation and work are still integrated, so the ledger of the
  // next reporting step is exact.  Drivers pass true on steps they write or test.
  void step(bool diagnostics = true);
  // True when the last step computed the diagnostics (see step()).
  [[nodiscard]] bool diagnostics_current() const { return want_diagnostics_; }
  // Recomputes kinetic and strain energy of the current state without stepping (read-only
  // over the contacts), for a report after a step that skipped its diagnostics.
  void refresh_energies();

  [[nodiscard]] double dt() const { return dt_; }
  // A step set by a stage (`set run.dt`) stays in force, also across particle changes that
  // would otherwise recompute an automatic step.
  void set_dt(double dt) {
    dt_ = dt;
    dt_set_ = true;
  }
  [[nodiscard]] double critical_time_step() const;
  [[nodiscard]] const EnergyLedger& energy() const { return ledger_; }
  EnergyLedger& energy_mutable() { return ledger_; }
  [[nodiscard]] const StepDiagnostics& diagnostics() const { return diag_; }
  [[nodiscard]] const neighbor::VerletList& neighbors() const { return list_; }
  neighbor::VerletList& neighbors_mutable() { return list_; }
  [[nodiscard]] const EngineOptions& options() const { return opt_; }
  [[nodiscard]] world::World& world() { return world_; }
  [[nodiscard]] const world::World& world() const { return world_; }
  [[nodiscard]] int threads() const { return threads_; }
  // Recompute the pair table (after a `set` changed a material).
  void refresh_materials();

  // Replacement breakage (engine_topology.cpp).  `edit` removes and adds particles and bonds
  // in the World between two steps; the Engine carries the contact history of the pairs that
  // survive (keyed by stable ids), rebuilds its lists and per-particle arrays, recomputes the
  // time step when it is automatic, and books the energy change in ledger.replacement.
  // Returns the energy change E_after - E_before (kinetic + stored) [J].
  template <class Edit>
  double change_particles(Edit&& edit) {
    const auto saved = begin_particle_change();
    edit(world_);
    return end_particle_change(saved);
  }

  // The next step records the force of every contact (pairs and walls), for grain stresses
  // (measure/grain_stress.hpp) read through contact_snapshot.hpp.  Costs one store per
  // contact, on that step only; the step is a diagnostics step.
  void request_contact_forces() { record_contacts_ = true; }
  // True when the last step recorded them: pair_force()[k] is the force on partner j of list
  // entry k (zero when the pair does not touch), wall_force()[k] the force on the sphere.
  [[nodiscard]] bool contact_forces_current() const {
    return contacts_recorded_step_ == world_.step;
  }
  [[nodiscard]] const std::vector<Vec3>& pair_force() const { return pair_force_; }
  [[nodiscard]] const std::vector<Vec3>& wall_force() const { return wall_force_; }

  // Everything besides the World and the neighbour lists that a bit-identical resume needs.
  struct State {
    double dt = 0;
    bool dt_set = false;
    EnergyLedger ledger;
    StepDiagnostics diagnostics;
    Vec3 domain_lo = Vec3::Zero(), domain_hi = Vec3::Zero();
    std::vector<double> scaled_inv_mass, scaled_inv_inertia;
  };
  [[nodiscard]] State state() const;
  // Instead of initialise() when resuming: the World and the lists are restored by the caller.
  void restore(const State& s);

 private:
  struct ParticleChange {
    double energy_before = 0;
    neighbor::KeyedHistory pairs, walls;
  };
  ParticleChange begin_particle_change();
  double end_particle_change(const ParticleChange& saved);

  // Mixes the pair table from the World's materials, chooses the contact model once for it and
  // sizes the contact history to that model.
  void set_pair_table();
  void compute_forces();
  template <class Model, bool kScaled, bool kDiag>
  void pair_forces();
  template <class Model>
  void wall_forces();
  template <class Model>
  [[nodiscard]] double contact_strain() const;
  void bond_forces();  // bond_forces.cpp: dispatches on the store's model
  struct BondThreadSpan {
    std::size_t lo = 0, hi = 0, end = 0;  // the thread's bonds [lo, hi); its slot range's end
    Vec3* f_over = nullptr;               // overflow buffers, indexed by slot (>= end)
    Vec3* t_over = nullptr;
  };
  BondThreadSpan begin_bond_thread(std::size_t t);
  void parallel_bond_pass();
  void softening_bond_pass();  // softening_bond_forces.cpp
  void apply_bond_breaks();
  // Marks the pairs of the neighbour list that a softening bond with contact_shear off holds
  // (bond_shear_mask.cpp); after every list rebuild, and whenever the bonds changed.
  void refresh_bond_shear_mask();
  void clear_bond_shear_mask(std::size_t bond);
  void body_forces();
  void update_density_scaling();
  void check_stability();
  void carry_scaled_masses(const std::vector<std::uint32_t>& old_ids);  // after a particle sort
  void first_half();
  void second_half();
  void update_walls();
  void compute_kinetic();

  world::World& world_;
  EngineOptions opt_;
  contact::PairTable table_;
  // The contact model of the table, chosen when the table is built (set_pair_table).
  contact::LawModels law_;
  contact::RollingModels rolling_;
  neighbor::VerletList list_;
  EnergyLedger ledger_;
  StepDiagnostics diag_;
  double dt_ = 0;
  int threads_ = 1;
  double rmin_ = 0;
  Vec3 domain_lo_ = Vec3::Zero(), domain_hi_ = Vec3::Zero();
  bool initialised_ = false;
  bool want_diagnostics_ = true;

  // Threads own contiguous slot ranges [begin, end) of the half list, balanced by list
  // entries.  A thread adds forces straight into the particle arrays for slots it owns and
  // into a small overflow buffer for partners j >= end (j > i always), which are added
  // after the pass in thread order: race-free, deterministic, and no full-size buffers.
  struct ThreadRange {
    std::size_t begin = 0, end = 0, overflow_end = 0;
  };
  void update_thread_ranges();
  std::vector<ThreadRange> ranges_;
  long long ranges_build_ = -1;
  std::vector<std::vector<Vec3>> thread_force_, thread_torque_;  // overflow buffers
  DissipativeForces dissipative_;                      // per particle; body_forces books them
  std::vector<DissipativeForces> thread_dissipative_;  // overflow buffers
  std::vector<double> stiffness_sum_, rot_stiffness_sum_;
  std::vector<double> scaled_inv_mass_, scaled_inv_inertia_;
  struct ThreadTally {
    double strain = 0, force_sum = 0, max_ratio = 0;
    double gravity_work = 0, constraint_work = 0;           // integrator partial sums
    double local_power = 0, unbalanced = 0, free_mass = 0;  // body-force partial sums
    double stiffening = 0;                      // spring_stiffening of the ledger, this step [J]
    double dashpot_power = 0;                   // at the end-of-step velocity (body_forces)
    double in_flight = 0, local_in_flight = 0;  // the next half-kick's share (dashpots, local)
    double slip = 0;                            // dissipated by sliding this step [J]
    double rolling = 0;                         // dissipated by the rolling limit this step [J]
    double kinetic_translational = 0, kinetic_rotational = 0;
    double bond_strain = 0, bond_force_sum = 0;
    double bond_dissipated = 0;  // by softening-bond damage this step [J]
    std::size_t free_count = 0;
    std::size_t contacts = 0;
    std::uint32_t worst_i = 0, worst_j = 0;
    char pad[64];  // keep tallies of different threads on different cache lines
  };
  std::vector<ThreadTally> tally_;
  // Bonds: each thread takes the bonds whose lower slot lies in its particle range; forces
  // on upper slots beyond the range go to per-thread overflow buffers, as for contacts.
  struct BondBreakCandidate {
    std::uint32_t bond = 0;
    world::BondBreak record;
  };
  std::vector<std::vector<Vec3>> bond_force_over_, bond_torque_over_;
  std::vector<std::vector<BondBreakCandidate>> bond_breaks_;
  std::vector<std::uint8_t> bond_flag_;
  // Per pair of list_.pairs: 1 where the contact law's tangential force is off because a
  // softening bond with contact_shear = "off" holds the pair.  Empty when no bond has it off.
  std::vector<std::uint8_t> bond_shear_mask_;
  std::uint64_t bond_shear_mask_revision_ = 0;  // BondStore::revision() the mask is up to date with
  // The step over which springs are incremented and dissipation is integrated: dt in a step,
  // 0 while (re)initialising, which evaluates the forces of the state as it stands.
  double increment_dt_ = 0;
  bool dt_set_ = false;           // set_dt() was called
  bool record_contacts_ = false;  // set by request_contact_forces(), for one step
  long long contacts_recorded_step_ = -1;
  std::vector<Vec3> pair_force_, wall_force_;
};

}  // namespace fragdem::engine
