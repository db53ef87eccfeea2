#include "fragdem/lab/grain_breakage.hpp"

#include <fmt/format.h>

#include <numbers>
#include <stdexcept>

#include "fragdem/core/random.hpp"
#include "fragdem/engine/contact_snapshot.hpp"
#include "fragdem/lab/bond_factory.hpp"
#include "fragdem/measure/grain_stress.hpp"

namespace fragdem::lab {

GrainBreakage::GrainBreakage(GrainBreakageSettings settings, BondMaker bond_maker,
                             std::int32_t first_cluster)
    : settings_(std::move(settings)),
      bond_maker_(std::move(bond_maker)),
      next_cluster_(first_cluster) {
  settings_.strength.validate();
  if (settings_.check_every < 1)
    throw std::invalid_argument("grain breakage: check_every must be >= 1");
  if (settings_.max_generations < 1)
    throw std::invalid_argument("grain breakage: max_generations must be >= 1");
  options_.fragments = &breakage::fragment_template(settings_.fragments);
  options_.mass_rule = settings_.mass_rule;
  if (options_.fragments->bonded && !bond_maker_)
    throw std::invalid_argument("grain breakage: the template " + options_.fragments->name +
                                " is bonded and needs a fragment bond type");
  for (int m : settings_.materials) {
    if (m < 0) throw std::invalid_argument("grain breakage: negative material index");
    if (static_cast<std::size_t>(m) >= material_breakable_.size())
      material_breakable_.resize(static_cast<std::size_t>(m) + 1, 0);
    material_breakable_[static_cast<std::size_t>(m)] = 1;
  }
}

double GrainBreakage::strength_of(std::uint32_t id, double diameter) const {
  return breakage::strength_for(settings_.strength, diameter, settings_.seed, id);
}

void GrainBreakage::before_step(engine::Engine& engine) {
  if (check_step(engine.world().step + 1)) engine.request_contact_forces();
}

std::size_t GrainBreakage::replace_broken(engine::Engine& engine) {
  auto& world = engine.world();
  if (!check_step(world.step) || !engine.contact_forces_current()) return 0;
  const auto& p = world.particles;
  const std::size_t n = p.size();
  std::vector<std::uint8_t> candidate(n, 0);
  bool any = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (p.fixed[i] || 2 * p.radius[i] < settings_.min_diameter) continue;
    if (p.generation[i] >= settings_.max_generations - 1) continue;
    const auto m = static_cast<std::size_t>(p.material[i]);
    if (!settings_.materials.empty() &&
        (m >= material_breakable_.size() || !material_breakable_[m]))
      continue;
    candidate[i] = 1;
    any = true;
  }
  if (!any) return 0;
  const auto contacts = engine::gather_particle_contacts(engine, candidate);

  std::vector<breakage::ReplacementRequest> requests;
  for (std::size_t i = 0; i < n; ++i) {
    if (!candidate[i]) continue;
    const auto c = contacts.of(i);
    if (c.empty()) continue;
    const double r = p.radius[i];
    const double d = 2 * r;
    const double volume = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    const auto stress = measure::grain_stress(p.x[i], volume, c);
    const double s = breakage::criterion_stress(settings_.criterion, stress, d);
    const double strength = strength_of(p.id[i], d);
    if (s < strength) continue;
    breakage::ReplacementRequest rq;
    rq.id = p.id[i];
    rq.plane = breakage::breakage_plane(settings_.plane, p.x[i], c, stress);
    rq.stress = s;
    rq.strength = strength;
    requests.push_back(std::move(rq));
  }
  if (requests.empty()) return 0;
  // Neighbours for the overlap report: the grain's Verlet partners (stable ids).
  {
    std::vector<std::int32_t> request_of(n, -1);
    for (std::size_t q = 0; q < requests.size(); ++q)
      request_of[p.slot_of(requests[q].id)] = static_cast<std::int32_t>(q);
    const auto& pl = engine.neighbors().pairs;
    for (std::size_t i = 0; i + 1 < pl.offset.size(); ++i)
      for (std::uint32_t k = pl.offset[i]; k < pl.offset[i + 1]; ++k) {
        const std::uint32_t j = pl.partner[k];
        if (request_of[i] >= 0)
          requests[static_cast<std::size_t>(request_of[i])].neighbours.push_back(p.id[j]);
        if (request_of[j] >= 0)
          requests[static_cast<std::size_t>(request_of[j])].neighbours.push_back(p.id[i]);
      }
  }
  for (const auto& rq : requests) {
    if (bond_maker_) options_.make_bond = bond_maker_(rq.id);
    std::vector<breakage::ReplacementEvent> done;
    const double change = engine.change_particles([&](world::World& w) {
      done = breakage::replace_grains(w, std::span(&rq, 1), options_, next_cluster_);
    });
    for (auto& ev : done) {
      ev.energy_change = change;
      events_.push_back(ev);
    }
  }
  return requests.size();
}

void GrainBreakage::restore(std::vector<breakage::ReplacementEvent> events,
                            std::int32_t next_cluster) {
  events_ = std::move(events);
  next_cluster_ = next_cluster;
}

std::vector<std::string> grain_breakage_history_columns() {
  return {"grains_broken", "grain_mass_lost", "replacement_energy", "surface_created",
          "breakage_surface_energy"};
}

double surface_created(const GrainBreakage& gb, const world::World& world) {
  double s = 0;
  for (const auto& e : gb.events()) s += 0.5 * std::numbers::pi * e.diameter * e.diameter;
  for (const auto& b : world.bond_breaks) s += 2.0 * b.area;
  return s;
}

void grain_breakage_history_values(const GrainBreakage& gb, const world::World& world,
                                   double surface_energy, std::vector<double>& out) {
  double lost = 0, energy = 0;
  for (const auto& e : gb.events()) {
    lost += e.mass_lost;
    energy -= e.energy_change;
  }
  out.push_back(static_cast<double>(gb.events().size()));
  out.push_back(lost);
  out.push_back(energy);
  const double surface = surface_created(gb, world);
  out.push_back(surface);
  out.push_back(surface_energy * surface);
}

std::string grain_breaks_csv(const std::vector<breakage::ReplacementEvent>& events) {
  std::string s =
      "time,step,id,x,y,z,diameter,generation,stress,strength,nx,ny,nz,plane_degenerate,mass_"
      "before,mass_after,"
      "mass_lost,first_new_id,new_spheres,new_bonds,bonds_removed,neighbour_overlaps,max_overlap_"
      "ratio,"
      "energy_change\n";
  for (const auto& e : events)
    s += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
                     e.time, e.step, e.id, e.position.x(), e.position.y(), e.position.z(),
                     e.diameter, e.generation, e.stress, e.strength, e.normal.x(), e.normal.y(),
                     e.normal.z(), e.plane_degenerate ? 1 : 0, e.mass_before, e.mass_after,
                     e.mass_lost, e.first_new_id, e.new_spheres, e.new_bonds, e.bonds_removed,
                     e.neighbour_overlaps, e.max_overlap_ratio, e.energy_change);
  return s;
}

std::vector<std::pair<std::string, double>> grain_breakage_results(const GrainBreakage& gb,
                                                                   const world::World& world) {
  double lost = 0, energy = 0, before = 0;
  std::size_t originals = 0;
  for (const auto& e : gb.events()) {
    lost += e.mass_lost;
    energy -= e.energy_change;
    if (e.generation == 0) ++originals;
  }
  double mass = 0;
  for (double m : world.particles.mass) mass += m;
  before = mass + lost;
  return {{"grains_broken", static_cast<double>(gb.events().size())},
          {"original_grains_broken", static_cast<double>(originals)},
          {"mass_lost", lost},
          {"mass_lost_fraction", before > 0 ? lost / before : 0.0},
          {"replacement_energy", energy},
          {"surface_created", surface_created(gb, world)}};
}

std::unique_ptr<GrainBreakage> grain_breakage_from_scenario(const io::Scenario& scenario,
                                                            const world::World& world) {
  const auto& b = scenario.breakage;
  if (!b.enabled) return nullptr;
  // The reader checked every name against the choices of scenario_keys.cpp.
  GrainBreakageSettings s;
  s.criterion = *breakage::parse_criterion(b.criterion);
  s.strength.kind = *breakage::parse_strength_kind(b.strength);
  s.strength.sigma0 = b.sigma0;
  s.strength.weibull_modulus = b.weibull_modulus;
  s.check_every = b.check_every;
  s.min_diameter = b.min_diameter;
  s.max_generations = b.max_generations;
  s.plane = breakage::parse_plane_rule(b.plane);
  s.fragments = *breakage::parse_template_kind(b.fragments);
  s.mass_rule = b.mass == "conserve" ? breakage::MassRule::kConserve : breakage::MassRule::kLose;
  s.seed = scenario.run.seed;
  for (const auto& name : b.materials) s.materials.push_back(world.material_index(name));
  std::vector<std::uint8_t> breakable(world.materials.size(), s.materials.empty() ? 1 : 0);
  for (int m : s.materials) breakable[static_cast<std::size_t>(m)] = 1;
  // d0: the mean diameter of the spheres that may break (seed sec. 4.5.1: "d0 = mean size").
  if (b.reference_diameter) {
    s.strength.reference_diameter = *b.reference_diameter;
  } else {
    double sum = 0;
    std::size_t count = 0;
    const auto& p = world.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (!p.fixed[i] && breakable[static_cast<std::size_t>(p.material[i])] &&
          2 * p.radius[i] >= s.min_diameter) {
        sum += 2 * p.radius[i];
        ++count;
      }
    s.strength.reference_diameter = count > 0 ? sum / static_cast<double>(count) : 1.0;
  }
  BondMaker maker;
  if (!b.fragment_bond.empty()) {
    int index = 0;
    for (std::size_t k = 0; k < scenario.bond_types.size(); ++k)
      if (scenario.bond_types[k].name == b.fragment_bond) index = static_cast<int>(k);
    const io::BondTypeConfig type = scenario.bond_types[static_cast<std::size_t>(index)];
    const std::uint64_t seed = scenario.run.seed;
    maker = [type, index, seed](std::uint32_t grain_id) {
      auto factory = std::make_shared<BondFactory>(
          type, index, mix_seed(seed ^ hash_name("fragment bonds")) ^ grain_id);
      return std::function<world::BondParams(double, double)>(
          [factory](double ra, double rb) { return factory->make(ra, rb); });
    };
  }
  std::int32_t first_cluster = 0;
  for (auto c : world.particles.cluster) first_cluster = std::max(first_cluster, c + 1);
  return std::make_unique<GrainBreakage>(std::move(s), std::move(maker), first_cluster);
}

}  // namespace fragdem::lab
