#include "fragdem/lab/concrete_aggregates.hpp"

#include <cmath>
#include <numbers>

namespace fragdem::lab {

namespace {

// The specimen's frame, centred and with its axis along z.
Vec3 to_region_frame(const io::BondedSpecimenGenerator& g, const Vec3& x) {
  const Vec3 d = x - g.center;
  return g.shape == io::SpecimenShape::kDisc ? Vec3(d.z(), d.x(), d.y()) : d;
}

}  // namespace

int aggregate_material(const io::BondedSpecimenGenerator& g, const world::World& w) {
  const bool own = g.aggregates && !g.aggregates->material.empty();
  return w.material_index(own ? g.aggregates->material : g.material);
}

ConcreteLayout lay_out_concrete(const BondedSpecimen& specimen,
                                const io::BondedSpecimenGenerator& g,
                                std::span<const genesis::AggregateTemplate> templates,
                                std::uint64_t seed) {
  const io::AggregatesConfig& a = *g.aggregates;
  genesis::ConcreteOptions o;
  o.region = genesis::FillCylinder{Vec3(0, 0, -0.5 * g.length), 0.5 * g.diameter, g.length};
  o.grading = a.grading;
  o.placement = a.placement;
  o.target_fraction = a.fraction;
  o.tolerance = a.tolerance;
  o.itz_contact_ratio = a.itz_contact_ratio;
  o.void_ratio = a.void_ratio;
  o.void_basis = a.void_basis;
  if (a.void_clearance > 0) {
    o.void_spared.resize(specimen.centres.size());
    for (std::size_t i = 0; i < specimen.centres.size(); ++i)
      o.void_spared[i] = surface_distance(g, specimen.centres[i] - g.center) < a.void_clearance;
  }
  std::vector<Vec3> centres;
  centres.reserve(specimen.centres.size());
  for (const auto& x : specimen.centres) centres.push_back(to_region_frame(g, x));

  ConcreteLayout out;
  out.concrete = genesis::make_concrete(centres, specimen.radii, specimen.bonds.id_a,
                                        specimen.bonds.id_b, templates, o, seed);
  const auto& c = out.concrete;
  const auto& labels = c.fit.labels;
  auto add = [&](std::string name, double v) { out.report.emplace_back(std::move(name), v); };
  const double volume = genesis::region_volume(o.region);
  add("aggregates", static_cast<double>(c.fit.aggregates.count()));
  add("aggregates_given_up", static_cast<double>(c.fit.aggregates.failed));
  add("aggregate_fraction_target", a.fraction);
  add("aggregate_fraction", labels.volume_fraction());
  add("aggregate_count_fraction", labels.count_fraction());
  add("aggregate_placed_volume_fraction", c.fit.aggregates.placed_volume / volume);
  add("aggregate_eta", c.fit.steps.back().eta);
  add("aggregate_eta_iterations", static_cast<double>(c.fit.steps.size()));
  add("aggregate_balls", static_cast<double>(labels.aggregate_spheres));
  add("aggregate_contested_balls", static_cast<double>(labels.contested));
  add("bonds_mortar_zone", static_cast<double>(c.itz.mortar));
  add("bonds_aggregate_zone", static_cast<double>(c.itz.aggregate));
  add("bonds_interface_zone", static_cast<double>(c.itz.interface));
  add("bonds_interface_kept", static_cast<double>(c.itz.interface_kept));
  add("itz_contact_ratio", c.itz.interface > 0 ? static_cast<double>(c.itz.interface_kept) /
                                                     static_cast<double>(c.itz.interface)
                                               : 0.0);
  add("void_balls", static_cast<double>(c.voids.deleted.size()));
  add("void_ratio", c.voids.deleted_volume / volume);
  add("void_ratio_of_balls", c.voids.deleted_volume / labels.sphere_volume);
  add("void_clearance", a.void_clearance);
  add("void_spared_balls", static_cast<double>(c.spared_mortar));
  double solid = 0;
  for (std::size_t i = 0; i < specimen.radii.size(); ++i)
    if (!c.voids.is_deleted[i])
      solid += 4.0 / 3.0 * std::numbers::pi * std::pow(specimen.radii[i], 3);
  add("porosity_with_voids", 1.0 - solid / volume);
  return out;
}

}  // namespace fragdem::lab
