// Replacement of broken grains by their fragments (seed sec. 4.4): the World edit that runs
// between two steps, inside Engine::change_particles (engine.hpp), which books the energy
// change of the edit in the ledger.
//
// For each grain to split (a sphere of radius R, centre x, velocity v, spin w, generation g):
//   1. the fragment template (fragment_templates.hpp) is placed in the grain's breakage plane
//      (plane_rules.hpp): local z along the plane normal, local x along the plane's axis;
//   2. every fragment sphere k at c_k inherits the grain's rigid-body motion,
//        v_k = v + w x (c_k - x),   w_k = w,
//      its material, and generation g + 1 (issue 4: "fragments inherit the mother's velocity and
//      generation + 1");
//   3. its density is the grain's (mass_rule "lose": the volume 1 - volume_ratio is lost, as
//      fines below the model's resolution, Ciantia et al. 2015), or the grain's divided by the
//      template's volume_ratio (mass_rule "conserve": the mass and the centre of mass are kept,
//      the fragments are denser than the grain);
//   4. for a bonded template each fragment becomes one bonded cluster: parallel bonds on the
//      template's touching pairs, with properties from `make_bond(R_a, R_b)`; the cluster id is
//      new, so fragments are told apart in outputs;
//   5. the grain and its own bonds (when the grain was itself a ball of a bonded fragment) are
//      removed.
// Overlaps of the new spheres with the grain's former neighbours are measured and reported
// (the template keeps the fragments clear of each other, not of the neighbours, which were
// pressing into the grain).
#pragma once
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "fragdem/breakage/fragment_templates.hpp"
#include "fragdem/breakage/plane_rules.hpp"
#include "fragdem/world/world.hpp"

namespace fragdem::breakage {

enum class MassRule { kLose, kConserve };

struct ReplacementRequest {
  std::uint32_t id = 0;  // stable id of the grain
  BreakagePlane plane;
  double stress = 0;                      // criterion stress when it broke [Pa]
  double strength = 0;                    // the grain's strength [Pa]
  std::vector<std::uint32_t> neighbours;  // stable ids of particles near the grain (overlap report)
};

struct ReplacementOptions {
  const FragmentTemplate* fragments = nullptr;
  MassRule mass_rule = MassRule::kLose;
  // Properties of one new bond between fragment balls of radii R_a, R_b (bonded templates).
  std::function<world::BondParams(double, double)> make_bond;
};

// What one replacement did (the grain-breakage log, grain_breaks.csv).
struct ReplacementEvent {
  double time = 0;  // [s]
  long long step = 0;
  std::uint32_t id = 0;             // the grain's stable id
  Vec3 position = Vec3::Zero();     // its centre [m]
  double diameter = 0;              // [m]
  int generation = 0;               // the grain's generation (its fragments have generation + 1)
  double stress = 0, strength = 0;  // [Pa]
  Vec3 normal = Vec3::Zero();       // breakage plane normal
  bool plane_degenerate = false;
  double mass_before = 0;          // the grain [kg]
  double mass_after = 0;           // its fragments [kg]
  double mass_lost = 0;            // mass_before - mass_after [kg]
  std::uint32_t first_new_id = 0;  // fragment spheres have ids first_new_id .. + new_spheres - 1
  std::uint32_t new_spheres = 0;
  std::uint32_t new_bonds = 0;
  std::uint32_t bonds_removed = 0;       // the grain's own bonds (grain inside a bonded fragment)
  std::uint32_t neighbour_overlaps = 0;  // new sphere - neighbour pairs that overlap
  double max_overlap_ratio = 0;          // largest overlap / smaller radius among them
  double energy_change = 0;  // filled by the caller: E_after - E_before of its batch [J]
};

// Replaces the grains (all in one edit: slots are renumbered once).  `next_cluster` is the first
// free cluster id and is advanced.  Throws std::invalid_argument for an unknown id, a fixed
// particle, or options without a template (or without make_bond for a bonded template).
std::vector<ReplacementEvent> replace_grains(world::World& world,
                                             std::span<const ReplacementRequest> requests,
                                             const ReplacementOptions& options,
                                             std::int32_t& next_cluster);

}  // namespace fragdem::breakage
