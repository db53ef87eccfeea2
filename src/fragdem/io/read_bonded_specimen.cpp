// [[generate]] kind = "bonded_specimen" (seed sec. 6.3.2): the specimen's shape and size, the
// genesis parameters and the bond installed on every contact.  The genesis itself runs when the
// world is built (lab/bonded_specimen.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <numbers>

#include "fragdem/io/scenario_sections.hpp"

namespace fragdem::io {

namespace {

// [generate.aggregates] (seed sec. 6.3.3).
AggregatesConfig read_aggregates(const TableReader& a, ReadContext& c) {
  AggregatesConfig out;
  out.where = a.where();
  if (auto v = a.string("templates")) {
    out.templates = *v;
    if (!std::filesystem::is_directory(c.base_dir / *v))
      a.report("templates",
               fmt::format("no folder \"{}\" next to the scenario; expected a folder of .xyz, .ply "
                           "or .stl aggregate shapes",
                           (c.base_dir / *v).string()));
  }
  const auto sieve = a.quantity_array("sieve");
  const auto passing = a.quantity_array("percent_passing");
  if (sieve && passing) {
    out.grading = {*sieve, *passing};
    if (sieve->size() != passing->size())
      a.report("percent_passing", fmt::format("{} values for {} sieves; expected one per sieve",
                                              passing->size(), sieve->size()));
    else
      try {
        genesis::validate_grading(out.grading);
      } catch (const std::invalid_argument& e) {
        a.report("sieve",
                 fmt::format("{}; expected sieves increasing and percent passing from 0 to 100",
                             e.what()));
      }
  }
  if (auto v = a.choice("size_measure"))
    out.placement.size_measure =
        *v == "sieve" ? genesis::SizeMeasure::kSieve : genesis::SizeMeasure::kEquivalentDiameter;
  if (auto v = a.choice("boundary"))
    out.placement.boundary =
        *v == "cut" ? genesis::AggregateBoundary::kCut : genesis::AggregateBoundary::kInside;
  if (auto v = a.quantity("gap")) out.placement.gap = *v;
  if (auto v = a.integer("max_attempts")) out.placement.max_attempts = static_cast<std::size_t>(*v);
  if (auto v = a.quantity("fraction")) out.fraction = *v;
  if (auto v = a.quantity("tolerance")) out.tolerance = *v;
  if (auto v = a.quantity("itz_contact_ratio")) out.itz_contact_ratio = *v;
  if (auto v = a.quantity("void_ratio")) out.void_ratio = *v;
  if (auto v = a.quantity("void_clearance")) out.void_clearance = *v;
  if (auto v = a.choice("void_basis"))
    out.void_basis =
        *v == "specimen" ? genesis::VoidBasis::kSpecimenVolume : genesis::VoidBasis::kSphereVolume;
  if (auto v = a.string("material")) {
    c.materials.check(a, "material", *v);
    out.material = *v;
  }
  if (auto v = a.string("bond")) {
    c.bond_types.check(a, "bond", *v);  // of the specimen's model: every bond type has one
    out.bond = *v;
  }
  if (auto v = a.string("interface_bond")) {
    c.bond_types.check(a, "interface_bond", *v);
    out.interface_bond = *v;
  }
  if (auto v = a.integer("seed")) out.seed = static_cast<std::uint64_t>(*v);
  return out;
}

}  // namespace

void read_bonded_specimen(const TableReader& r, ReadContext& c, const std::string& material) {
  BondedSpecimenGenerator g;
  g.material = material;
  g.where = r.where();
  if (auto v = r.choice("shape"))
    g.shape = *v == "disc" ? SpecimenShape::kDisc : SpecimenShape::kCylinder;
  if (auto v = r.quantity("diameter")) g.diameter = *v;
  if (auto v = r.quantity("length")) g.length = *v;
  if (auto v = r.quantity("flat_angle")) {
    g.flat_angle = *v;
    if (g.shape != SpecimenShape::kDisc && *v > 0)
      r.report("flat_angle",
               "a cylinder has no flats; expected flat_angle only with shape = \"disc\"");
  }
  if (auto v = r.vector("center")) g.center = *v;
  if (auto v = r.quantity("min_radius")) g.min_radius = *v;
  if (auto v = r.quantity("radius_ratio")) g.radius_ratio = *v;
  if (auto v = r.quantity("porosity")) g.porosity = *v;
  if (auto v = r.quantity("genesis_stress")) g.genesis_stress = *v;
  g.material_density = r.quantity("material_density");
  if (auto v = r.quantity("relax_ratio")) g.relax_ratio = *v;
  if (auto v = r.string("genesis_cache")) g.genesis_cache = *v;
  if (auto v = r.integer("genesis_threads")) {
    if (*v > 4096)
      r.report("genesis_threads",
               fmt::format("out of range: expected at most 4096 threads, got {}", *v));
    else
      g.genesis_threads = static_cast<int>(*v);
  }
  if (auto v = r.string("bond")) {
    c.bond_types.check(r, "bond", *v);
    g.bond = *v;
  }
  g.bond_gap = r.quantity("bond_gap").value_or(1e-6 * g.min_radius);
  if (r.has("aggregates"))
    if (auto a = r.subtable("aggregates")) g.aggregates = read_aggregates(*a, c);
  if (g.min_radius > 0 && g.diameter > 0 && g.diameter < 8 * g.radius_ratio * g.min_radius)
    r.report("diameter",
             fmt::format("a specimen of diameter {:.4g} m is less than four of its largest balls "
                         "({:.4g} m) across; expected a larger diameter or smaller balls",
                         g.diameter, 2 * g.radius_ratio * g.min_radius));
  if (g.min_radius > 0 && g.diameter > 0 && g.length > 0) {
    // The compacted box (the specimen plus a margin) holds about (1 - n) V / <V_ball> balls.
    const double r_mean = 0.5 * g.min_radius * (1 + g.radius_ratio);
    const double margin = 4 * g.radius_ratio * g.min_radius;
    const double box = std::pow(g.diameter + margin, 2) * (g.length + margin);
    const double balls =
        (1 - g.porosity) * box / (4.0 / 3.0 * std::numbers::pi * std::pow(r_mean, 3));
    if (balls > 2e7)
      r.report("min_radius",
               fmt::format("about {:.3g} balls; expected at most 2e7 (larger balls or a smaller "
                           "specimen)",
                           balls));
  }
  c.scenario.generators.emplace_back(std::move(g));
}

}  // namespace fragdem::io
