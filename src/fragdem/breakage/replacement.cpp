#include "fragdem/breakage/replacement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace fragdem::breakage {

namespace {
constexpr std::uint32_t kGone = std::numeric_limits<std::uint32_t>::max();
double sphere_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }
}  // namespace

std::vector<ReplacementEvent> replace_grains(world::World& world,
                                             std::span<const ReplacementRequest> requests,
                                             const ReplacementOptions& options,
                                             std::int32_t& next_cluster) {
  if (options.fragments == nullptr)
    throw std::invalid_argument("replace_grains: no fragment template");
  const FragmentTemplate& tmpl = *options.fragments;
  if (tmpl.bonded && !options.make_bond)
    throw std::invalid_argument("replace_grains: a bonded template needs make_bond");
  auto& p = world.particles;
  std::vector<ReplacementEvent> events;
  events.reserve(requests.size());

  // The new spheres, built from the grains as they stand (before any slot changes).
  struct NewSphere {
    world::ParticleInit init;
    std::int32_t cluster;
    int generation;
    std::size_t event;
  };
  std::vector<NewSphere> created;
  std::vector<std::uint8_t> remove_flag(p.size(), 0);
  std::vector<const ReplacementRequest*> request_of;  // per event
  for (const auto& rq : requests) {
    const std::uint32_t s = rq.id < p.next_id() ? p.slot_of(rq.id) : kGone;
    if (s == kGone)
      throw std::invalid_argument("replace_grains: no particle with id " + std::to_string(rq.id));
    if (p.fixed[s])
      throw std::invalid_argument("replace_grains: particle " + std::to_string(rq.id) +
                                  " is fixed");
    if (remove_flag[s]) continue;  // asked twice in one batch
    remove_flag[s] = 1;
    const double R = p.radius[s];
    const double density = p.mass[s] / sphere_volume(R);
    const double frag_density =
        options.mass_rule == MassRule::kConserve ? density / tmpl.volume_ratio : density;
    ReplacementEvent ev;
    ev.time = world.time;
    ev.step = world.step;
    ev.id = rq.id;
    ev.position = p.x[s];
    ev.diameter = 2 * R;
    ev.generation = p.generation[s];
    ev.stress = rq.stress;
    ev.strength = rq.strength;
    ev.normal = rq.plane.normal;
    ev.plane_degenerate = rq.plane.degenerate;
    ev.mass_before = p.mass[s];
    const auto placed = place_template(tmpl, p.x[s], R, rq.plane.normal, rq.plane.axis);
    // One cluster id per bonded fragment (template fragment index -> new id).
    int max_fragment = 0;
    for (const auto& ps : placed) max_fragment = std::max(max_fragment, ps.fragment);
    std::vector<std::int32_t> cluster_of(static_cast<std::size_t>(max_fragment) + 1, -1);
    if (tmpl.bonded)
      for (auto& c : cluster_of) c = next_cluster++;
    for (const auto& ps : placed) {
      NewSphere ns;
      ns.init.radius = ps.radius;
      ns.init.position = ps.centre;
      ns.init.velocity = p.v[s] + p.w[s].cross(ps.centre - p.x[s]);
      ns.init.angular_velocity = p.w[s];
      ns.init.material = p.material[s];
      ns.init.density = frag_density;
      ns.cluster = cluster_of[static_cast<std::size_t>(ps.fragment)];
      ns.generation = p.generation[s] + 1;
      ns.event = events.size();
      ev.mass_after += frag_density * sphere_volume(ps.radius);
      created.push_back(ns);
    }
    ev.mass_lost = ev.mass_before - ev.mass_after;
    ev.new_spheres = static_cast<std::uint32_t>(placed.size());
    events.push_back(ev);
    request_of.push_back(&rq);
  }

  // The grains' own bonds go with them.
  if (!world.bonds.empty()) {
    std::vector<std::uint8_t> bond_flag(world.bonds.size(), 0);
    bool any = false;
    for (std::size_t k = 0; k < world.bonds.size(); ++k) {
      const std::uint32_t a = p.slot_of(world.bonds.id_a[k]), b = p.slot_of(world.bonds.id_b[k]);
      if (remove_flag[a] || remove_flag[b]) {
        bond_flag[k] = 1;
        any = true;
        const std::uint32_t gone_id = remove_flag[a] ? world.bonds.id_a[k] : world.bonds.id_b[k];
        for (auto& ev : events)
          if (ev.id == gone_id) ++ev.bonds_removed;
      }
    }
    if (any) world.bonds.remove(bond_flag);
  }
  p.remove(remove_flag);

  // Insert the fragments; the template's bond pairs index the spheres of one placement.
  std::size_t k = 0;
  for (std::size_t e = 0; e < events.size(); ++e) {
    auto& ev = events[e];
    const std::size_t first = k;
    for (; k < created.size() && created[k].event == e; ++k) {
      const std::uint32_t id = p.add(created[k].init);
      const std::size_t slot = p.size() - 1;
      p.cluster[slot] = created[k].cluster;
      p.generation[slot] = created[k].generation;
      if (k == first) ev.first_new_id = id;
    }
    if (tmpl.bonded) {
      for (const auto& [a, b] : tmpl.bonds) {
        const std::uint32_t ia = ev.first_new_id + static_cast<std::uint32_t>(a);
        const std::uint32_t ib = ev.first_new_id + static_cast<std::uint32_t>(b);
        const std::uint32_t sa = p.slot_of(ia), sb = p.slot_of(ib);
        world.bonds.add(ia, ib, options.make_bond(p.radius[sa], p.radius[sb]), p.x[sb] - p.x[sa]);
        ++ev.new_bonds;
      }
    }
  }
  world.bonds.refresh_slots(p);

  // Overlaps with the former neighbours (which may themselves have been replaced: skipped).
  for (std::size_t e = 0; e < events.size(); ++e) {
    auto& ev = events[e];
    for (std::uint32_t nid : request_of[e]->neighbours) {
      if (nid >= p.next_id() || p.slot_of(nid) == kGone) continue;
      const std::uint32_t j = p.slot_of(nid);
      for (std::uint32_t q = 0; q < ev.new_spheres; ++q) {
        const std::uint32_t i = p.slot_of(ev.first_new_id + q);
        const double overlap = p.radius[i] + p.radius[j] - (p.x[j] - p.x[i]).norm();
        if (overlap <= 0) continue;
        ++ev.neighbour_overlaps;
        ev.max_overlap_ratio =
            std::max(ev.max_overlap_ratio, overlap / std::min(p.radius[i], p.radius[j]));
      }
    }
  }
  return events;
}

}  // namespace fragdem::breakage
