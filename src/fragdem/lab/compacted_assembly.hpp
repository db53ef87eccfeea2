// A dense, isotropically stressed assembly of spheres in a box, ready for bonding: steps 1-3 of
// the Potyondy & Cundall (2004, Int. J. Rock Mech. Min. Sci. 41:1329, sec. 3) material genesis,
// as the seed uses it for mortar (sec. 6.3.2; R_max / R_min = 1.66, 35 % porosity, isotropic
// stress 1 % of the UCS).  The caller then bonds the contacts, removes the walls and relaxes.
//
//   1. Particles: N = (1 - n0) V_box / <4/3 pi R^3> spheres, R uniform by number in
//      [R_min, ratio R_min].  They are placed without overlap at a reduced size
//      (genesis::random_fill, solid fraction 0.30) and grown: random sequential addition jams
//      near 38 % solid, far below the 62-65 % of a compacted assembly, and spheres placed at
//      full size "with overlaps" as in PFC would start the dynamics with overlaps of the order
//      of the radius, which the engine rejects (run.max_overlap_ratio).
//   2. Isotropic stress sigma0 by uniform radius scaling, the six box walls fixed, the
//      particles frictionless (P&C) and locally damped.  Each cycle predicts the scale factor
//      1 + eps from the stress error and the affine stiffness of the contacts,
//        d sigma / d eps = (1 / 3V) sum_c k_c l_c^2,   k_c = F_n / delta (secant, any law),
//      with l_c = R_i + R_j for a pair and R_i for a wall contact (the overlap of each contact
//      grows by eps l_c when centres stay put), times an adaptive gain, then relaxes.  This
//      runs with the stiffness scaled down so that sigma0 needs overlaps of 2e-3 R (a mortar
//      contact needs ~2e-5 R; the jammed structure is practically the same, and the steps are
//      10 times longer and far fewer are needed).  Then the six walls are servo-controlled to
//      sigma0 each (stress = normal force / current face area), and the stiffness is raised to
//      the caller's in steps of x3 under the servo: the walls back off and the contacts keep
//      their forces with smaller overlaps (a radius shrink would open the weaker contacts).
//   3. Floaters, spheres with fewer than 3 contacts (wall contacts count).  At the soft
//      stiffness, before the stiffening, each is moved to the centre of the largest sphere that
//      fits in its cage (max-min distance to the neighbouring surfaces and walls) and given
//      that radius plus a small overlap, capped to the size band [s R_min, s ratio R_min]; the
//      assembly is then settled under the servo.  Growing is what P&C and the seed do; done at
//      the soft stiffness a round costs a few servo cycles (at the true stiffness, as first
//      written, the rounds cost 90 % of the steps and stalled at 1-4 % floaters).  The
//      stiffening opens the contacts that carried almost no force, and what remains after it
//      (measured: 9 % of 1,000 spheres in a 10-diameter box, 7 % of 4,000, most of them in
//      the layers along the walls that the specimen cut removes; inside, ~2-3 %, the rattler
//      fraction of a jammed frictionless packing) is removed together with any sphere that
//      the removal leaves with fewer than 3 contacts: the result is the 3-core of the contact
//      graph, so no floater is left, at the price of a porosity about 1 % higher inside.
//      The count is returned in `removed_floaters`.
// Lives in lab/ because it drives an Engine (genesis/ may depend on core only).
// Reproducible: a seed gives the same assembly for a given thread count (the engine is
// deterministic per thread count).
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "fragdem/core/vec3.hpp"
#include "fragdem/world/material.hpp"

namespace fragdem::lab {

// What a progress callback sees, once per check (every few tens of steps).
enum class CompactionStage { kRadiusScaling, kServo, kFloaters };
struct CompactionProgress {
  CompactionStage stage = CompactionStage::kRadiusScaling;
  long long steps = 0;
  double mean_stress = 0;       // mean wall stress [Pa]
  double worst_wall_error = 0;  // max |sigma_wall - sigma0| / sigma0
  double unbalanced_ratio = 0;
  double radius_scale = 0;
  std::size_t floaters = 0;  // last count (stage 3)
};

struct CompactionSpec {
  Vec3 box_lo = Vec3::Zero();  // vessel corner [m]
  Vec3 box_hi = Vec3::Zero();  // opposite corner [m], > box_lo on every axis
  double r_min = 0;            // R_min [m] > 0, before the uniform scale
  double radius_ratio = 1.66;  // R_max / R_min [-] >= 1
  double porosity = 0.35;      // n0 [-] in (0.2, 0.7): sets the particle count
  double target_stress = 0;    // sigma0 [Pa] > 0 (seed: 1 % of the UCS)
  // Contact law and density (linear, linear from moduli, or Hertz-Mindlin).  Friction is set to 0
  // and local damping to `local_damping` during genesis; walls use the same material.
  world::Material material;
  std::uint64_t seed = 1;

  double local_damping = 0.7;  // alpha [-] in [0, 1) (PFC's default)
  // |sigma_wall - sigma0| / sigma0 on every wall at the final settle (the mean of 3 servo
  // cycles), (0, 0.5).  The walls of a marginal frictionless packing wander by 1-3 % and one of
  // them often stays ~3 % off: 0.02 made the final settle run out its cycles in a box of 4,000
  // balls; issue 6 asks for 5 %.
  double stress_tolerance = 0.04;
  // Mean |F_unbalanced| / mean |F_contact| at the final settle, (0, 1).  Spheres with one or
  // two contacts are never balanced, so before the last floater growth it cannot go much
  // below ~0.05; a smaller value is used as 0.05.
  double unbalanced_tolerance = 0.05;
  std::size_t max_floaters = 0;  // floaters the growth rounds may leave for removal
  int threads = 1;
  long long max_steps = 2'000'000;  // budget of engine steps (all stages together)
  std::function<void(const CompactionProgress&)> progress;  // optional
};

struct CompactedAssembly {
  std::vector<Vec3> centres;   // [m]
  std::vector<double> radii;   // [m]
  Vec3 box_lo = Vec3::Zero();  // final wall planes [m] (the walls move under the servo)
  Vec3 box_hi = Vec3::Zero();
  // Normal stress on each wall [Pa], compression positive: x_lo, x_hi, y_lo, y_hi, z_lo, z_hi.
  std::array<double, 6> wall_stress{};
  double mean_stress = 0;   // mean of the six [Pa]
  double porosity = 0;      // 1 - V_solid / V_box [-]
  double coordination = 0;  // 2 N_pairs / N, sphere-sphere contacts only [-]
  std::size_t wall_contacts = 0;
  std::size_t floaters = 0;  // spheres with fewer than 3 contacts (wall contacts counted)
  std::size_t removed_floaters = 0;
  double unbalanced_ratio = 0;  // of the last step
  // Uniform radius scale s: every radius is s x its drawn value (floaters more).
  double radius_scale = 0;
  double r_min = 0, r_max = 0;  // scaled size band: s R_min and s ratio R_min [m]
  std::size_t placed = 0;       // particles drawn (N)
  long long steps = 0;          // engine steps, all stages
  long long servo_steps = 0;    // of which under wall servo control
  int scaling_cycles = 0;       // radius-scaling cycles (stage 2)
  int floater_rounds = 0;       // growth rounds (stage 3)
  bool converged = false;       // all stop rules met within max_steps
};

// Throws ScenarioError (core/error.hpp) listing every invalid field of `spec`.
void validate(const CompactionSpec& spec);

// Runs the three stages.  Throws ScenarioError for an invalid spec (before any work), and
// InstabilityError if the dynamics fail.  When max_steps runs out the state reached is
// returned with converged = false.
CompactedAssembly compacted_assembly(const CompactionSpec& spec);

}  // namespace fragdem::lab
