#include "fragdem/io/scenario_json.hpp"

#include <fmt/format.h>

#include <cmath>

#include "fragdem/contact/contact_model.hpp"
#include "fragdem/core/digest.hpp"
#include "fragdem/io/lab_catalogue.hpp"

namespace fragdem::io {
namespace {

using nlohmann::json;

json vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

template <class T>
json optional(const std::optional<T>& v) {
  return v ? json(*v) : json(nullptr);
}

const char* law_name(LawKind law) { return law == LawKind::kLinear ? "linear" : "hertz-mindlin"; }

const char* shape_name(WallShape s) {
  switch (s) {
    case WallShape::kPlane:
      return "plane";
    case WallShape::kDisk:
      return "disk";
    case WallShape::kCylinder:
      return "cylinder";
  }
  return "plane";
}

json run_json(const RunConfig& r) {
  return {{"name", r.name},
          {"seed", r.seed},
          {"gravity", vec(r.gravity)},
          {"dt", r.dt ? json(*r.dt) : json("auto")},
          {"dt_safety", r.dt_safety},
          {"threads", r.threads},
          {"density_scaling", r.density_scaling},
          {"exact_dissipation", r.exact_dissipation},
          {"max_overlap_ratio", r.max_overlap_ratio},
          {"overlap_tolerance", r.overlap_tolerance},
          {"max_wall_time", optional(r.max_wall_time)},
          {"max_steps", optional(r.max_steps)}};
}

json material_json(const MaterialConfig& m) {
  json j = {{"name", m.name}, {"law", law_name(m.law)}};
  for (const auto& p : contact::material_params()) {
    const double v = m.*p.field;
    j[std::string(p.key)] = std::isnan(v) ? json(nullptr) : json(v);  // NaN: not given
  }
  return j;
}

json interaction_json(const InteractionConfig& x) {
  json j = {{"materials", {x.material_a, x.material_b}},
            {"friction", optional(x.friction)},
            {"restitution", optional(x.restitution)},
            {"kn", optional(x.kn)},
            {"ks", optional(x.ks)}};
  // Only when given: the scenario identity of a file without them stays the same.
  if (x.rolling_friction) j["rolling_friction"] = *x.rolling_friction;
  if (x.rolling_damping) j["rolling_damping"] = *x.rolling_damping;
  return j;
}

json particle_json(const ParticleConfig& p) {
  return {{"material", p.material},
          {"radius", p.radius},
          {"position", vec(p.position)},
          {"velocity", vec(p.velocity)},
          {"angular_velocity", vec(p.angular_velocity)},
          {"fixed", p.fixed}};
}

json region_json(const genesis::FillRegion& region) {
  if (const auto* c = std::get_if<genesis::FillCylinder>(&region))
    return {{"region", "cylinder"},
            {"center", vec(c->base_centre)},
            {"radius", c->radius},
            {"height", c->height}};
  const auto& b = std::get<genesis::FillBox>(region);
  return {{"region", "box"}, {"min", vec(b.lo)}, {"max", vec(b.hi)}};
}

json sizes_json(const RandomFillGenerator& f) {
  if (const auto* n = std::get_if<genesis::NormalSizes>(&f.sizes.kind))
    return {{"sizes", "normal"},
            {"mean_diameter", n->mean},
            {"sd_diameter", n->sd},
            {"min_diameter", f.sizes.min_diameter()},
            {"max_diameter", f.sizes.max_diameter()},
            {"uniformity", optional(f.uniformity)},
            {"d50", optional(f.d50)}};
  if (const auto* u = std::get_if<genesis::UniformSizes>(&f.sizes.kind))
    return {{"sizes", "uniform"}, {"min_diameter", u->min}, {"max_diameter", u->max}};
  const auto& t = std::get<genesis::TabulatedSizes>(f.sizes.kind);
  return {{"sizes", "table"},
          {"psd_file", f.psd_file},
          {"diameter", t.diameter},
          {"percent_passing", t.percent_passing}};
}

json random_fill_json(const RandomFillGenerator& f) {
  json j = {{"kind", "random_fill"}, {"material", f.material}};
  j.update(region_json(f.region));
  j.update(sizes_json(f));
  if (const auto* n = std::get_if<genesis::GrainCount>(&f.target))
    j["count"] = n->count;
  else
    j["solid_fraction"] = std::get<genesis::SolidFraction>(f.target).fraction;
  j["min_gap"] = f.options.min_gap;
  j["max_attempts"] = f.options.max_attempts;
  j["velocity"] = vec(f.velocity);
  return j;
}

json aggregates_json(const AggregatesConfig& a) {
  const auto& p = a.placement;
  json j = {
      {"templates", a.templates},
      {"sieve", a.grading.sieve},
      {"percent_passing", a.grading.percent_passing},
      {"size_measure",
       p.size_measure == genesis::SizeMeasure::kSieve ? "sieve" : "equivalent_diameter"},
      {"fraction", a.fraction},
      {"tolerance", a.tolerance},
      {"itz_contact_ratio", a.itz_contact_ratio},
      {"void_ratio", a.void_ratio},
      {"void_basis", a.void_basis == genesis::VoidBasis::kSpecimenVolume ? "specimen" : "balls"},
      {"void_clearance", a.void_clearance},
      {"material", a.material},
      {"bond", a.bond},
      {"interface_bond", a.interface_bond},
      {"boundary", p.boundary == genesis::AggregateBoundary::kCut ? "cut" : "inside"},
      {"gap", p.gap},
      {"max_attempts", p.max_attempts}};
  j["seed"] = a.seed ? json(*a.seed) : json(nullptr);
  return j;
}

json generator_json(const GeneratorConfig& g) {
  if (const auto* f = std::get_if<RandomFillGenerator>(&g)) return random_fill_json(*f);
  if (const auto* l = std::get_if<LatticeGenerator>(&g))
    return {{"kind", "lattice"},     {"material", l->material},     {"radius", l->radius},
            {"spacing", l->spacing}, {"count", l->count},           {"origin", vec(l->origin)},
            {"jitter", l->jitter},   {"velocity", vec(l->velocity)}};
  if (const auto* h = std::get_if<HcpClusterGenerator>(&g))
    return {
        {"kind", "hcp_cluster"},       {"material", h->material},  {"radius", h->radius},
        {"diameter", h->diameter},     {"center", vec(h->center)}, {"layer_angle", h->layer_angle},
        {"flatten", h->flatten},       {"porosity", h->porosity},  {"flaw_count", h->flaw_count},
        {"flaw_size", h->flaw_size},   {"bond", h->bond},          {"bond_gap", h->bond_gap},
        {"velocity", vec(h->velocity)}};
  if (const auto* b = std::get_if<BondedSpecimenGenerator>(&g)) {
    json j = {{"kind", "bonded_specimen"},
              {"material", b->material},
              {"shape", b->shape == SpecimenShape::kDisc ? "disc" : "cylinder"},
              {"diameter", b->diameter},
              {"length", b->length},
              {"flat_angle", b->flat_angle},
              {"center", vec(b->center)},
              {"min_radius", b->min_radius},
              {"radius_ratio", b->radius_ratio},
              {"porosity", b->porosity},
              {"genesis_stress", b->genesis_stress},
              {"material_density", optional(b->material_density)},
              {"bond", b->bond},
              {"bond_gap", b->bond_gap},
              {"relax_ratio", b->relax_ratio},
              {"genesis_cache", b->genesis_cache},
              {"genesis_threads", b->genesis_threads}};
    if (b->aggregates) j["aggregates"] = aggregates_json(*b->aggregates);
    return j;
  }
  const auto& f = std::get<XyzrFileGenerator>(g);
  return {
      {"kind", "file"}, {"material", f.material}, {"path", f.path}, {"velocity", vec(f.velocity)}};
}

json wall_json(const WallConfig& w) {
  json j = {{"name", w.name},
            {"shape", shape_name(w.shape)},
            {"material", w.material},
            {"velocity", vec(w.velocity)}};
  // The same names as the file: cylinders have center/axis, planes point/normal.
  if (w.shape == WallShape::kPlane) {
    j["point"] = vec(w.point);
    j["normal"] = vec(w.normal);
  } else {
    j["center"] = vec(w.point);
    j[w.shape == WallShape::kCylinder ? "axis" : "normal"] = vec(w.normal);
    j["radius"] = w.radius;
  }
  if (w.shape == WallShape::kCylinder) j["height"] = w.height;
  if (w.servo)
    j["servo"] = {{"target_force", optional(w.servo->target_force)},
                  {"target_stress", optional(w.servo->target_stress)},
                  {"gain", w.servo->gain},
                  {"max_velocity", w.servo->max_velocity}};
  else
    j["servo"] = nullptr;
  return j;
}

json until_json(const StopRule& u) {
  switch (u.kind) {
    case StopKind::kTime:
      return {{"time", u.value}};
    case StopKind::kSteps:
      return {{"steps", static_cast<std::int64_t>(u.value)}};
    case StopKind::kWallDisplacement:
      return {{"wall_displacement", {{"wall", u.wall}, {"value", u.value}}}};
    case StopKind::kAxialStrain:
      return {{"axial_strain", {{"value", u.value}, {"wall", u.wall}, {"base_wall", u.base_wall}}}};
    case StopKind::kEquilibrium:
      return {{"equilibrium", u.value}};
    case StopKind::kBondsBroken:
      return {{"bonds_broken", static_cast<std::int64_t>(u.value)}};
    case StopKind::kFragmentation:
      return {{"fragmentation",
               {{"wall", u.wall},
                {"base_wall", u.base_wall},
                {"drop", u.drop},
                {"split", u.split},
                {"then", u.then},
                {"max_displacement", u.max_displacement}}}};
  }
  return nullptr;
}

json stage_json(const StageConfig& s) {
  json set = json::object();
  for (const auto& a : s.set)
    set[a.key] = std::visit(
        [](const auto& v) -> json {
          if constexpr (std::is_same_v<std::decay_t<decltype(v)>, Vec3>)
            return vec(v);
          else
            return json(v);
        },
        a.value);
  return {{"name", s.name}, {"until", until_json(s.until)}, {"set", set}};
}

json output_json(const OutputConfig& o) {
  return {{"history_every", o.history_every},
          {"probes", o.probes},
          {"snapshot_every_steps", optional(o.snapshot_every_steps)},
          {"snapshot_every_time", optional(o.snapshot_every_time)},
          {"checkpoint_every_steps", optional(o.checkpoint_every_steps)},
          {"checkpoint_interval", o.checkpoint_interval},
          {"fragments_every_steps", optional(o.fragments_every_steps)}};
}

json bond_type_json(const BondTypeConfig& b) {
  const char* dist[] = {"constant", "normal", "weibull"};
  const char* shear[] = {"shape", "energy", "brittle"};
  json j = {{"name", b.name},
            {"young", optional(b.young)},
            {"tensile_strength", b.tensile_strength},
            {"shear_strength", optional(b.shear_strength)},
            {"strength_distribution", dist[static_cast<int>(b.distribution)]},
            {"strength_cv", b.strength_cv},
            {"weibull_modulus", b.weibull_modulus}};
  if (b.model == world::BondModel::kSoftening) {
    j["model"] = "softening";
    j["strength_ratio"] = optional(b.strength_ratio);
    j["stiffness_ratio"] = b.stiffness_ratio;
    j["fracture_energy"] = optional(b.fracture_energy);
    j["ultimate_opening"] = optional(b.ultimate_opening);
    j["shear_softening"] = shear[static_cast<int>(b.shear_softening)];
    j["contact_shear"] = b.contact_shear ? "parallel" : "off";
  } else {
    j["model"] = "parallel";
    j["radius_multiplier"] = b.radius_multiplier;
    j["normal_stiffness"] = optional(b.kn);
    j["shear_stiffness"] = optional(b.ks);
    j["shear_modulus"] = optional(b.shear_modulus);
  }
  return j;
}

json breakage_json(const BreakageConfig& b) {
  if (!b.enabled) return nullptr;
  return {{"criterion", b.criterion},
          {"strength", b.strength},
          {"sigma0", b.sigma0},
          {"weibull_modulus", b.weibull_modulus},
          {"reference_diameter", optional(b.reference_diameter)},
          {"check_every", b.check_every},
          {"min_diameter", b.min_diameter},
          {"max_generations", b.max_generations},
          {"plane", b.plane},
          {"fragments", b.fragments},
          {"mass", b.mass},
          {"surface_energy", b.surface_energy},
          {"fragment_bond", b.fragment_bond},
          {"materials", b.materials}};
}

json bond_json(const BondConfig& b) { return {{"particles", {b.a, b.b}}, {"type", b.type}}; }

template <class T, class F>
json list(const std::vector<T>& items, F to_json) {
  json a = json::array();
  for (const auto& i : items) a.push_back(to_json(i));
  return a;
}

}  // namespace

json scenario_to_json(const Scenario& s) {
  return {{"file", s.file},
          {"units", "SI"},
          {"run", run_json(s.run)},
          {"materials", list(s.materials, material_json)},
          {"interactions", list(s.interactions, interaction_json)},
          {"particles", list(s.particles, particle_json)},
          {"generators", list(s.generators, generator_json)},
          {"walls", list(s.walls, wall_json)},
          {"stages", list(s.stages, stage_json)},
          {"output", output_json(s.output)},
          {"bond_types", list(s.bond_types, bond_type_json)},
          {"bonds", list(s.bonds, bond_json)},
          {"lab", lab_json(s.lab)},
          {"breakage", breakage_json(s.breakage)}};
}

std::string scenario_identity(const Scenario& s) {
  json j = scenario_to_json(s);
  j.erase("file");
  for (const char* k : {"threads", "max_wall_time", "max_steps"}) j["run"].erase(k);
  for (const char* k : {"checkpoint_every_steps", "checkpoint_interval"}) j["output"].erase(k);
  // A material parameter at its declared default is left out, so that a model added later,
  // whose parameters default to "off", does not change the identity of existing scenarios.
  const world::Material defaults;
  for (auto& m : j["materials"])
    for (const auto& p : contact::material_params())
      if (const double d = defaults.*p.field;
          m.contains(std::string(p.key)) && !std::isnan(d) && m[std::string(p.key)] == json(d))
        m.erase(std::string(p.key));
  return digest_hex(j.dump());
}

}  // namespace fragdem::io
