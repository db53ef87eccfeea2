// Grain breakage by replacement during a run (seed sec. 4.4-4.5): every `check_every` steps the
// contacts of each breakable sphere give its stress (measure/grain_stress.hpp, seed eq. 2.16);
// a sphere whose criterion stress (breakage/criteria.hpp) reaches its strength
// (breakage/strength.hpp) is replaced by its fragments (breakage/replacement.hpp) on the plane
// its rule gives (breakage/plane_rules.hpp).
//
// Breakable: not fixed, of a breakable material, diameter >= min_diameter (seed: 0.2 mm, the
// XCT resolution), and generation < max_generations - 1, i.e. particles of at most
// max_generations generations exist, the original grains counted as the first (seed: four).
// Balls of bonded fragments are breakable like free grains: their bonds count among their
// contacts (engine/contact_snapshot.hpp), and a ball that splits takes its bonds with it.
//
// Each grain is replaced in its own Engine::change_particles edit, so the energy change booked
// for it (the "energy jump" of the issue) is its own; all grains found in one check are
// evaluated on the same state first, then replaced one after the other.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "fragdem/breakage/criteria.hpp"
#include "fragdem/breakage/fragment_templates.hpp"
#include "fragdem/breakage/plane_rules.hpp"
#include "fragdem/breakage/replacement.hpp"
#include "fragdem/breakage/strength.hpp"
#include "fragdem/engine/engine.hpp"
#include "fragdem/io/scenario.hpp"
#include "fragdem/lab/step_hook.hpp"

namespace fragdem::lab {

struct GrainBreakageSettings {
  breakage::CriterionKind criterion = breakage::CriterionKind::kMaxContactForce;
  breakage::StrengthLaw strength;
  int check_every = 10;     // steps (seed sec. 4.5.1: 10)
  double min_diameter = 0;  // [m] (seed: 0.2 mm)
  int max_generations = 4;  // (seed: 4)
  breakage::PlaneRule plane = breakage::PlaneRule::kSeed;
  breakage::TemplateKind fragments = breakage::TemplateKind::kHybrid17;
  breakage::MassRule mass_rule = breakage::MassRule::kLose;
  std::vector<int> materials;  // breakable material indices; empty: all
  std::uint64_t seed = 1;      // strengths: strength_for(law, d, seed, id)
};

// Properties of the fragment bonds of one replacement event: bond_maker(grain id) returns the
// function giving the parallel-bond properties for two fragment balls of radii (R_a, R_b).
// Per event, so that scattered bond strengths follow from (seed, grain id) alone and a resumed
// run draws the same ones.
using BondMaker = std::function<std::function<world::BondParams(double, double)>(std::uint32_t)>;

class GrainBreakage final : public StepHook {
 public:
  // bond_maker: for bonded templates (may be empty otherwise).  first_cluster: the first
  // cluster id not used by the World.
  GrainBreakage(GrainBreakageSettings settings, BondMaker bond_maker, std::int32_t first_cluster);

  // Before each step: asks the Engine to record contact forces when the coming step is a
  // check step.
  void before_step(engine::Engine& engine) override;
  // After each step: on a check step, finds the grains that break and replaces them.
  void after_step(engine::Engine& engine) override { replaced_ += replace_broken(engine); }
  // On a check step, finds the grains that break and replaces them; returns how many.
  std::size_t replace_broken(engine::Engine& engine);
  [[nodiscard]] std::size_t replaced() const { return replaced_; }

  [[nodiscard]] const std::vector<breakage::ReplacementEvent>& events() const { return events_; }
  [[nodiscard]] const GrainBreakageSettings& settings() const { return settings_; }
  [[nodiscard]] double strength_of(std::uint32_t id, double diameter) const;
  [[nodiscard]] std::int32_t next_cluster() const { return next_cluster_; }
  // Checkpoint restore.
  void restore(std::vector<breakage::ReplacementEvent> events, std::int32_t next_cluster);

 private:
  [[nodiscard]] bool check_step(long long step) const { return step % settings_.check_every == 0; }
  GrainBreakageSettings settings_;
  BondMaker bond_maker_;
  breakage::ReplacementOptions options_;
  std::vector<std::uint8_t> material_breakable_;
  std::int32_t next_cluster_ = 0;
  std::vector<breakage::ReplacementEvent> events_;
  std::size_t replaced_ = 0;  // by after_step, in this process
};

// Outputs (SCENARIO.md): history.csv columns, the grain-breakage log grain_breaks.csv (one row
// per replaced grain), and run.json `breakage` figures.
std::vector<std::string> grain_breakage_history_columns();
// surface_created [m^2]: the faces the cracks opened so far, seed sec. 5.3 "new surface":
// each split opens its plane through the grain centre (seed rule), two discs of the grain's
// diameter d, pi d^2 / 2; each broken bond two faces of its section, 2 pi R_b^2.  Times the
// surface energy Gamma: breakage_surface_energy [J], the seed's breakage energy Gamma dS.
void grain_breakage_history_values(const GrainBreakage& gb, const world::World& world,
                                   double surface_energy, std::vector<double>& out);
// The crack surface defined above [m^2].
double surface_created(const GrainBreakage& gb, const world::World& world);
std::string grain_breaks_csv(const std::vector<breakage::ReplacementEvent>& events);
// (name, value) pairs: grains_broken, original_grains_broken, mass_lost, replacement_energy, ...
std::vector<std::pair<std::string, double>> grain_breakage_results(const GrainBreakage& gb,
                                                                   const world::World& world);

// The breakage of a scenario's [breakage] section (nullptr without one), for the World as built:
// names resolved to indices, d0 defaulted to the mean diameter of the breakable spheres.
std::unique_ptr<GrainBreakage> grain_breakage_from_scenario(const io::Scenario& scenario,
                                                            const world::World& world);

}  // namespace fragdem::lab
