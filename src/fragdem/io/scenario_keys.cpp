#include "fragdem/io/scenario_keys.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <unordered_map>

#include "fragdem/contact/contact_model.hpp"
#include "fragdem/contact/rolling_resistance.hpp"
#include "fragdem/io/lab_catalogue.hpp"

namespace fragdem::io {
namespace {

using namespace dimension;
using VT = ValueType;

using namespace interval;

constexpr Interval kJitter{0, 0.5, false, true};      // [0, 0.5)
constexpr Interval kFlatten{0, 0.9, false, true};     // [0, 0.9)
constexpr Dimension kStiffnessPerArea{-2, 1, -2, 0};  // N/m^3 (parallel bond)

// Short constructors keep the table below readable as a table.
KeySpec table(std::string path, std::string description, bool required = false) {
  return {std::move(path), VT::kTable, {}, kAny, required, "", {}, {}, std::move(description)};
}
KeySpec entries(std::string path, std::string description, bool required = false) {
  return {std::move(path), VT::kTableArray, {}, kAny, required, "", {}, {}, std::move(description)};
}
KeySpec text(std::string path, bool required, std::string def, std::string description) {
  return {std::move(path),       VT::kString, {}, kAny, required, std::move(def), {}, {},
          std::move(description)};
}
KeySpec choice(std::string path, bool required, std::string def, std::vector<std::string> choices,
               std::string description) {
  return {std::move(path),
          VT::kString,
          {},
          kAny,
          required,
          std::move(def),
          std::move(choices),
          {},
          std::move(description)};
}
KeySpec integer(std::string path, Interval range, std::string def, std::string description) {
  return {std::move(path),       VT::kInteger, {}, range, false, std::move(def), {}, {},
          std::move(description)};
}
KeySpec boolean(std::string path, std::string def, std::string description) {
  return {std::move(path),       VT::kBoolean, {}, kAny, false, std::move(def), {}, {},
          std::move(description)};
}
KeySpec quantity(std::string path, Dimension d, Interval range, bool required, std::string def,
                 std::string description) {
  return {std::move(path),       VT::kQuantity, d, range, required, std::move(def), {}, {},
          std::move(description)};
}
KeySpec vector(std::string path, Dimension d, bool required, std::string def,
               std::string description) {
  return {std::move(path),       VT::kVector, d, kAny, required, std::move(def), {}, {},
          std::move(description)};
}
// A model parameter's entry, from its declaration (core/param_spec.hpp).
template <class Owner>
KeySpec from_param(std::string_view prefix, const Param<Owner>& p, std::string_view suffix = "") {
  return quantity(fmt::format("{}{}{}", prefix, p.key, suffix), p.dimension, p.range, p.required,
                  default_text(p), std::string(p.description));
}
KeySpec only_for(KeySpec spec, std::vector<std::string> kinds) {
  spec.applies_to = std::move(kinds);
  return spec;
}
KeySpec of_type(KeySpec spec, ValueType type) {
  spec.type = type;
  return spec;
}

void add_run_keys(std::vector<KeySpec>& k) {
  // [run]
  k.push_back(table("run", "Global settings."));
  k.push_back(text("run.name", false, "\"fragdem\"", "Free text, echoed in outputs."));
  k.push_back(integer("run.seed", kNonNegative, "1", "Every random choice derives from it."));
  k.push_back(
      vector("run.gravity", kAcceleration, false, "[0, 0, 0]", "Gravitational acceleration."));
  k.push_back(of_type(quantity("run.dt", kTime, kPositive, false, "\"auto\"",
                               "Time step; \"auto\" = dt_safety times the critical step."),
                      VT::kTimeOrAuto));
  k.push_back(quantity("run.dt_safety", kDimensionless, kUnitOpenClosed, false, "0.2",
                       "Fraction of the critical time step used when dt = \"auto\"."));
  k.push_back(integer("run.threads", kNonNegative, "0", "Worker threads; 0 = all cores."));
  k.push_back(boolean("run.density_scaling", "false",
                      "Quasi-static fictitious mass; the dynamics are then not physical."));
  k.push_back(
      boolean("run.exact_dissipation", "true",
              "Energy ledger: dashpots booked exactly for the integrator; false: at the half-step "
              "velocity (first order in dt), about 15 % faster in damped granular flow."));
  k.push_back(quantity("run.max_overlap_ratio", kDimensionless, Interval{0, 2, true, true}, false,
                       "0.5", "Overlap / smaller radius that stops the run as unstable."));
  k.push_back(
      quantity("run.overlap_tolerance", kDimensionless, kUnitClosedOpen, false, "0.01",
               "Initial overlap of explicit particles accepted, fraction of the smaller radius."));
  k.push_back(
      quantity("run.max_wall_time", kTime, kPositive, false, "",
               "Guard: past this wall time the run ends as \"stopped\", with a checkpoint to "
               "resume from; none if absent."));
  k.push_back(
      integer("run.max_steps", kAtLeastOne, "",
              "Guard: after this many steps the run ends as \"stopped\", with a checkpoint; "
              "none if absent."));
}

void add_materials_keys(std::vector<KeySpec>& k) {
  // [[material]]
  k.push_back(entries("material", "Materials: density and contact-law parameters."));
  k.push_back(text("material[].name", true, "", "Unique name, referenced by particles and walls."));
  const auto params = contact::material_params();
  k.push_back(from_param("material[].", params.front()));  // the density
  k.push_back(choice("material[].law", false, "\"hertz-mindlin\"", {"hertz-mindlin", "linear"},
                     "Contact law."));
  for (const auto& p : params.subspan(1)) k.push_back(from_param("material[].", p));

  // [[interaction]]
  k.push_back(entries("interaction", "Overrides of the mixing rules for one pair of materials."));
  k.push_back(of_type(text("interaction[].materials", true, "", "The two material names."),
                      VT::kStringPair));
  k.push_back(quantity("interaction[].friction", kDimensionless, kNonNegative, false, "mixed",
                       "Friction coefficient of the pair."));
  k.push_back(quantity("interaction[].restitution", kDimensionless, kUnitOpenClosed, false, "mixed",
                       "Coefficient of restitution of the pair."));
  k.push_back(quantity("interaction[].kn", kStiffness, kPositive, false, "mixed",
                       "Normal stiffness of the pair (linear law)."));
  k.push_back(quantity("interaction[].ks", kStiffness, kNonNegative, false, "mixed",
                       "Tangential stiffness of the pair (linear law)."));
  for (const auto& p : contact::kRollingResistanceParams)
    k.push_back(quantity(fmt::format("interaction[].{}", p.key), p.dimension, p.range, false,
                         "mixed", fmt::format("Of the pair: {}", p.description)));
}

void add_particles_keys(std::vector<KeySpec>& k) {
  // [[particle]]
  k.push_back(entries("particle", "Explicit spheres, particle index 0, 1, ... in file order."));
  k.push_back(text("particle[].material", true, "", "Material name."));
  k.push_back(quantity("particle[].radius", kLength, kPositive, true, "", "Sphere radius."));
  k.push_back(vector("particle[].position", kLength, true, "", "Centre."));
  k.push_back(vector("particle[].velocity", kVelocity, false, "[0, 0, 0]", "Initial velocity."));
  k.push_back(vector("particle[].angular_velocity", kAngularVelocity, false, "[0, 0, 0]",
                     "Initial angular velocity."));
  k.push_back(boolean("particle[].fixed", "false", "Velocity imposed, never integrated."));
}

void add_lattice_and_grain_generators_keys(std::vector<KeySpec>& k) {
  // [[generate]]
  const std::vector<std::string> lattice{"lattice"};
  k.push_back(entries("generate", "Particle generators, appended after explicit particles."));
  const std::vector<std::string> hcp{"hcp_cluster"};
  k.push_back(choice(
      "generate[].kind", true, "",
      {"lattice", "file", "hcp_cluster", "random_fill", "bonded_specimen"},
      "\"lattice\": simple cubic lattice; \"file\": \"id x y z r\" rows in SI; "
      "\"hcp_cluster\": a crushable grain of equal balls on a hexagonal close packing; "
      "\"random_fill\": grains of a size distribution placed without overlap in a region; "
      "\"bonded_specimen\": a bonded-particle disc or cylinder by the Potyondy & Cundall genesis "
      "(seed sec. 6.3.2)."));
  k.push_back(text("generate[].material", true, "", "Material name."));
  k.push_back(
      only_for(quantity("generate[].radius", kLength, kPositive, true, "", "Sphere (ball) radius."),
               {"lattice", "hcp_cluster"}));
  k.push_back(only_for(quantity("generate[].diameter", kLength, kPositive, true, "",
                                "Grain diameter D: balls lie wholly inside this sphere."),
                       hcp));
  k.push_back(
      only_for(vector("generate[].center", kLength, false, "[0, 0, 0]", "Grain centre."), hcp));
  k.push_back(only_for(
      quantity("generate[].layer_angle", kAngle, kAny, false, "0",
               "Tilt of the HCP layers from the horizontal (seed: 0, 30, 45, 60, 90 deg)."),
      hcp));
  k.push_back(only_for(quantity("generate[].flatten", kDimensionless, kFlatten, false, "0",
                                "Fraction of D trimmed off top and bottom together (seed: 0.05)."),
                       hcp));
  k.push_back(only_for(quantity("generate[].porosity", kDimensionless, kUnitClosedOpen, false, "0",
                                "Fraction of balls removed at random (flaws of one ball)."),
                       hcp));
  k.push_back(only_for(integer("generate[].flaw_count", kNonNegative, "0",
                               "Number of flaws of `flaw_size` balls (instead of porosity)."),
                       hcp));
  k.push_back(only_for(integer("generate[].flaw_size", kAtLeastOne, "1",
                               "Balls per flaw: <= 10 a ball and touching neighbours; > 10 the "
                               "nearest balls around a centre."),
                       hcp));
  k.push_back(only_for(
      text("generate[].bond", false, "", "Bond type joining every touching pair; none if absent."),
      hcp));
  k.push_back(only_for(quantity("generate[].bond_gap", kLength, kNonNegative, false,
                                "1e-6 x radius", "Surfaces closer than this are bonded."),
                       hcp));
  k.push_back(only_for(
      quantity("generate[].spacing", kLength, kPositive, true, "", "Centre-to-centre distance."),
      lattice));
  k.push_back(only_for(
      of_type(integer("generate[].count", kAtLeastOne, "", "Spheres along x, y, z (required)."),
              VT::kIntegerTriple),
      lattice));
  k.push_back(only_for(
      vector("generate[].origin", kLength, false, "[0, 0, 0]", "Centre of the first sphere."),
      lattice));
  k.push_back(only_for(quantity("generate[].jitter", kDimensionless, kJitter, false, "0",
                                "Random offset, fraction of spacing, drawn from run.seed."),
                       lattice));
}

void add_bonded_specimen_generator_keys(std::vector<KeySpec>& k) {
  // bonded_specimen (seed sec. 6.3.2; lab/bonded_specimen.hpp).  diameter, center and porosity
  // are listed again: their meaning differs from the grain's.
  const std::vector<std::string> specimen{"bonded_specimen"};
  k.push_back(only_for(
      choice(
          "generate[].shape", false, "\"cylinder\"", {"disc", "cylinder"},
          "\"disc\": axis along y (a Brazilian disc loaded along z); \"cylinder\": axis along z."),
      specimen));
  k.push_back(only_for(quantity("generate[].diameter", kLength, kPositive, true, "",
                                "Specimen diameter D (seed: 150 mm disc, 100 mm cylinder)."),
                       specimen));
  k.push_back(only_for(quantity("generate[].length", kLength, kPositive, true, "",
                                "Disc thickness t or cylinder height L (seed: 100 mm, 200 mm)."),
                       specimen));
  k.push_back(only_for(vector("generate[].center", kLength, false, "[0, 0, 0]", "Specimen centre."),
                       specimen));
  k.push_back(only_for(
      quantity(
          "generate[].flat_angle", kAngle, Interval{0, 60 * std::numbers::pi / 180, false, false},
          false, "0",
          "Disc: each loaded end flat over the arc 2 alpha (a flattened Brazilian disc), so that "
          "the platen bears on a flat of width D sin(alpha), as ASTM C496's bearing strips "
          "(2 alpha ~ 20 deg) or the ISRM jaws (~10 deg) do, instead of on one ball; the flats "
          "are faces the compaction walls made."),
      specimen));
  k.push_back(only_for(quantity("generate[].min_radius", kLength, kPositive, true, "",
                                "Smallest ball radius R_min (seed: 1 mm)."),
                       specimen));
  k.push_back(only_for(
      quantity("generate[].radius_ratio", kDimensionless, Interval{1, kInf, true, true}, false,
               "1.66", "R_max / R_min; radii uniform between (Potyondy & Cundall 2004)."),
      specimen));
  k.push_back(only_for(quantity("generate[].porosity", kDimensionless, kUnitOpen, false, "0.35",
                                "Porosity of the initial cloud, which sets the ball count."),
                       specimen));
  k.push_back(only_for(quantity("generate[].genesis_stress", kPressure, kPositive, true, "",
                                "Isotropic stress of the compaction (seed: 1 % of the UCS)."),
                       specimen));
  k.push_back(only_for(
      quantity("generate[].material_density", kDensity, kPositive, false, "",
               "rho_mat: the balls get (1 + n) rho_mat, n the compacted porosity (seed eq. 6.8), "
               "instead of the material's density."),
      specimen));
  k.push_back(only_for(text("generate[].bond", true, "", "Bond type installed on every contact."),
                       specimen));
  k.push_back(only_for(quantity("generate[].bond_gap", kLength, kNonNegative, false,
                                "1e-6 x min_radius", "Surfaces closer than this are bonded."),
                       specimen));
  k.push_back(only_for(
      text("generate[].genesis_cache", false, "",
           "Folder (relative to the scenario file) where compacted boxes are kept and reused: "
           "a run with the same box, balls, material, stress, seed and threads skips the "
           "compaction; "
           "a run that finds the same box being compacted by another waits for it."),
      specimen));
  k.push_back(only_for(
      integer("generate[].genesis_threads", kNonNegative, "0",
              "Threads of the compaction, at most 4096; 0 = the run's.  The compacted box depends "
              "on the thread "
              "count (its sums run in another order), so the cache is keyed by it: a fixed value "
              "lets runs on other thread counts share a genesis_cache entry."),
      specimen));
  k.push_back(only_for(
      quantity(
          "generate[].relax_ratio", kDimensionless, kPositive, false, "1e-3",
          "The bonded box relaxes without walls until the unbalanced-force ratio is below this."),
      specimen));
}

void add_aggregates_keys(std::vector<KeySpec>& k) {
  const std::vector<std::string> specimen{"bonded_specimen"};
  // [generate.aggregates]: concrete (seed sec. 6.3.3; lab/concrete_aggregates.hpp).
  k.push_back(only_for(
      table("generate[].aggregates",
            "Coarse aggregates, ITZ and voids: the specimen becomes concrete (seed sec. 6.3.3)."),
      specimen));
  const Interval unit_closed{0, 1, false, false};
  k.push_back(text(
      "generate[].aggregates.templates", true, "",
      "Folder of aggregate shapes (.xyz, .ply, .stl point clouds), relative to the scenario file; "
      "each becomes its convex hull (examples/chapter6/aggregates holds 20)."));
  k.push_back(of_type(
      quantity("generate[].aggregates.sieve", kLength, kPositive, true, "",
               "Sieve sizes of the coarse aggregates' grading curve, increasing (seed eq. 6.11)."),
      VT::kQuantityArray));
  k.push_back(
      of_type(quantity("generate[].aggregates.percent_passing", kDimensionless,
                       Interval{0, 100, false, false}, true, "",
                       "Percent passing by mass at each sieve: 0 at the first, 100 at the last, "
                       "nondecreasing."),
              VT::kQuantityArray));
  k.push_back(choice(
      "generate[].aggregates.size_measure", false, "\"sieve\"", {"sieve", "equivalent_diameter"},
      "What the sieve sizes measure: the intermediate edge of the minimum bounding box, or the "
      "equal-volume sphere's diameter."));
  k.push_back(quantity("generate[].aggregates.fraction", kDimensionless, kUnitOpen, false, "0.45",
                       "Target aggregate volume fraction of the balls (seed: about 45 %)."));
  k.push_back(quantity("generate[].aggregates.tolerance", kDimensionless, kPositive, false, "0.01",
                       "Relative tolerance of the eta iteration on the fraction (seed: 1 %)."));
  k.push_back(
      quantity("generate[].aggregates.itz_contact_ratio", kDimensionless, unit_closed, false, "0.8",
               "alpha: share of the interface bonds kept (seed: 0.8, sensitivity 0.5-1.0)."));
  k.push_back(
      quantity("generate[].aggregates.void_ratio", kDimensionless, kUnitClosedOpen, false, "0.04",
               "Mortar balls deleted until their volume is this share of void_basis (seed: 4 %)."));
  k.push_back(choice(
      "generate[].aggregates.void_basis", false, "\"specimen\"", {"specimen", "balls"},
      "What void_ratio is a share of: the specimen's volume (air content of the concrete), or the "
      "balls' volume (of the modelled solid, 61 % of it)."));
  k.push_back(
      quantity("generate[].aggregates.void_clearance", kLength, kNonNegative, false, "0",
               "No void ball whose centre lies nearer the specimen's surface than this: the voids "
               "kept off the skin and the loaded rim (an experiment; the seed: 0)."));
  k.push_back(text("generate[].aggregates.material", false, "the specimen's",
                   "Material of the balls inside an aggregate."));
  k.push_back(
      text("generate[].aggregates.bond", true, "",
           "Bond type of the bonds inside an aggregate (seed table 6.2, aggregate column)."));
  k.push_back(text(
      "generate[].aggregates.interface_bond", false, "the specimen's bond",
      "Bond type of the kept bonds across an interface (mortar-aggregate, or two aggregates)."));
  k.push_back(choice(
      "generate[].aggregates.boundary", false, "\"cut\"", {"cut", "inside"},
      "\"cut\": an aggregate centre anywhere in the specimen, its shape cut by the surface (seed); "
      "\"inside\": whole aggregates only."));
  k.push_back(quantity("generate[].aggregates.gap", kLength, kNonNegative, false, "0",
                       "Clearance between the aggregates' equivalent spheres at placement."));
  k.push_back(integer("generate[].aggregates.max_attempts", kAtLeastOne, "5000",
                      "Position draws per aggregate before it is given up."));
  k.push_back(integer(
      "generate[].aggregates.seed", Interval{0, kInf, false, true}, "from run.seed",
      "Own seed of the placement, ITZ and voids: other aggregates in the same compacted packing "
      "(which a genesis_cache then reuses)."));
}

void add_file_and_random_fill_generators_keys(std::vector<KeySpec>& k) {
  k.push_back(
      only_for(text("generate[].path", true, "",
                    "Text file of \"id x y z r\" rows (SI), relative to the scenario file."),
               {"file"}));
  // random_fill (seed sec. 4.5.1).  radius, center and count are listed a second time: their
  // meaning (and count's type) differs from the lattice's and the grain's.  The region and sizes
  // keys are required per region / sizes choice, which the reader checks (read_random_fill.cpp).
  const std::vector<std::string> fill{"random_fill"};
  k.push_back(only_for(choice("generate[].region", true, "", {"cylinder", "box"},
                              "Where the grains are placed: a vertical cylinder (center, radius, "
                              "height) or an axis-aligned box (min, max)."),
                       fill));
  k.push_back(only_for(vector("generate[].center", kLength, false, "[0, 0, 0]",
                              "Cylinder region: centre of its bottom face; the axis is +z."),
                       fill));
  k.push_back(only_for(quantity("generate[].radius", kLength, kPositive, false, "",
                                "Cylinder region radius (required for region = \"cylinder\")."),
                       fill));
  k.push_back(only_for(quantity("generate[].height", kLength, kPositive, false, "",
                                "Cylinder region height (required for region = \"cylinder\")."),
                       fill));
  k.push_back(only_for(vector("generate[].min", kLength, false, "",
                              "Box region: lowest corner (required for region = \"box\")."),
                       fill));
  k.push_back(only_for(vector("generate[].max", kLength, false, "",
                              "Box region: highest corner, above min on every axis (required for "
                              "region = \"box\")."),
                       fill));
  k.push_back(
      only_for(choice("generate[].sizes", true, "", {"normal", "uniform", "table"},
                      "Grain diameters, drawn by number: a truncated normal, uniform between "
                      "min and max, or a grading table by mass (psd_file)."),
               fill));
  k.push_back(only_for(
      quantity("generate[].mean_diameter", kLength, kPositive, false, "",
               "normal: mean of the normal (with sd_diameter; or give uniformity and d50)."),
      fill));
  k.push_back(only_for(quantity("generate[].sd_diameter", kLength, kNonNegative, false, "",
                                "normal: standard deviation of the normal; 0 = equal grains."),
                       fill));
  k.push_back(only_for(
      quantity("generate[].uniformity", kDimensionless, Interval{1, kInf, false, true}, false, "",
               "normal: uniformity coefficient Cu = D60 / D10 of the grading by mass "
               "(seed: 1.07), with d50; sets mean and sd."),
      fill));
  k.push_back(
      only_for(quantity("generate[].d50", kLength, kPositive, false, "",
                        "normal: median diameter D50 by mass (seed: 1.36 mm), with uniformity."),
               fill));
  k.push_back(
      only_for(quantity("generate[].min_diameter", kLength, kNonNegative, false, "mean - 3 sd",
                        "normal: lower truncation (optional); uniform: smallest diameter "
                        "(required, > 0)."),
               fill));
  k.push_back(only_for(quantity("generate[].max_diameter", kLength, kPositive, false, "mean + 3 sd",
                                "normal: upper truncation (optional); uniform: largest diameter "
                                "(required)."),
                       fill));
  k.push_back(only_for(text("generate[].psd_file", false, "",
                            "table: CSV with a header `diameter,percent_passing`, then rows of "
                            "diameter in m and cumulative percent passing by mass (0 ... 100); "
                            "relative to the scenario file (required for sizes = \"table\")."),
                       fill));
  k.push_back(only_for(integer("generate[].count", kAtLeastOne, "",
                               "Number of grains (exactly one of count / solid_fraction)."),
                       fill));
  k.push_back(
      only_for(quantity("generate[].solid_fraction", kDimensionless, kUnitOpen, false, "",
                        "Grains drawn until their volume is this fraction of the region's."),
               fill));
  k.push_back(only_for(quantity("generate[].min_gap", kLength, kNonNegative, false, "0",
                                "Clearance kept between grains and to the region's boundary."),
                       fill));
  k.push_back(only_for(integer("generate[].max_attempts", kAtLeastOne, "1000",
                               "Random positions tried per grain before it counts as not placed "
                               "(an error)."),
                       fill));
  k.push_back(vector("generate[].velocity", kVelocity, false, "[0, 0, 0]", "Initial velocity."));
}

void add_bonds_keys(std::vector<KeySpec>& k) {
  // [[bond_type]], [[bond]]
  k.push_back(
      entries("bond_type",
              "Bond properties: parallel bonds (Potyondy & Cundall 2004, seed eqs. 3.5-3.7) "
              "or displacement-softening contact bonds (seed sec. 6.3.1)."));
  k.push_back(text("bond_type[].name", true, "", "Unique name, used by generators and [[bond]]."));
  k.push_back(choice(
      "bond_type[].model", false, "\"parallel\"", {"parallel", "softening"},
      "Bond model: \"parallel\" (a bonded cylinder carrying force and moment) or "
      "\"softening\" (a contact bond whose force softens linearly after its peak, seed fig. 6.6). "
      "One model per scenario."));
  k.push_back(quantity("bond_type[].radius_multiplier", kDimensionless, kPositive, false, "1",
                       "Bond radius / smaller ball radius."));
  k.push_back(
      quantity("bond_type[].normal_stiffness", kStiffnessPerArea, kPositive, false, "",
               "Normal stiffness per unit area kn (seed table 3.1: 1.6e13 N/m^3); or give young."));
  k.push_back(quantity("bond_type[].shear_stiffness", kStiffnessPerArea, kPositive, false,
                       "normal_stiffness", "Shear stiffness per unit area ks."));
  k.push_back(quantity(
      "bond_type[].young", kPressure, kPositive, false, "",
      "Bond modulus: parallel kn = E / (R_a + R_b) per bond (seed ch. 4); softening (required): "
      "k_nl = the mean of the balls' 4 R E = 2 E (R_a + R_b) (seed eq. 6.6 and sec. 6.3.1)."));
  k.push_back(quantity("bond_type[].shear_modulus", kPressure, kPositive, false, "young / 2.5",
                       "ks = G / (R_a + R_b) per bond, with young."));
  k.push_back(quantity(
      "bond_type[].tensile_strength", kPressure, kPositive, true, "",
      "Normal strength sigma_c (mean when scattered); softening: sigma_t, F_max = A0 sigma_t with "
      "A0 = pi (R_a + R_b)^2 / 4 (seed eq. 6.3)."));
  k.push_back(quantity("bond_type[].shear_strength", kPressure, kPositive, false,
                       "tensile_strength", "Shear strength tau_c (mean when scattered)."));
  k.push_back(
      quantity("bond_type[].strength_ratio", kDimensionless, kPositive, false, "",
               "softening: tau / sigma_t, instead of shear_strength; applies to each bond's drawn "
               "sigma_t (seed table 6.2: 20)."));
  k.push_back(quantity("bond_type[].stiffness_ratio", kDimensionless, kPositive, false, "1",
                       "softening: k_nl / k_sl (seed table 6.2: 6)."));
  k.push_back(quantity(
      "bond_type[].fracture_energy", kStiffness, kPositive, false, "",
      "softening: G_f; the area under the normal force-opening curve is G_f A0, which sets the "
      "softening stiffness (seed eq. 6.9; table 6.2: 80 N/m).  Give this or ultimate_opening."));
  k.push_back(quantity(
      "bond_type[].ultimate_opening", kLength, kPositive, false, "",
      "softening: the opening u_f at which the force is back to zero, so G_f = sigma_t u_f / 2 "
      "scales with the strength (the seed's aggregates, sec. 6.4.2)."));
  k.push_back(choice(
      "bond_type[].shear_softening", false, "\"shape\"", {"shape", "energy", "brittle"},
      "softening: how the shear force falls after its peak.  \"shape\": as the normal one, scaled "
      "(the same u_f / u_p); \"energy\": the area under the shear curve is G_f A0 as under the "
      "normal one, brittle where the elastic part alone holds more (table 6.2's ratios: every "
      "bond); \"brittle\": the bond fails when the shear force reaches F_max^s."));
  k.push_back(choice(
      "bond_type[].contact_shear", false, "\"parallel\"", {"parallel", "off"},
      "softening: the contact law's tangential spring and friction at a bonded contact.  "
      "\"parallel\": they act alongside the bond's shear spring; \"off\": the bond alone carries "
      "the shear (k_sl, F_max^s) until it breaks, as in a contact-bond model, and the contact's "
      "spring starts from zero after the break."));
  k.push_back(choice("bond_type[].strength_distribution", false, "\"constant\"",
                     {"constant", "normal", "weibull"},
                     "Per-bond scatter of both strengths, drawn from run.seed."));
  k.push_back(
      quantity("bond_type[].strength_cv", kDimensionless, kNonNegative, false, "0",
               "normal: standard deviation / mean (draws below 1 % of the mean are redrawn)."));
  k.push_back(quantity("bond_type[].weibull_modulus", kDimensionless, kPositive, false, "",
                       "weibull: shape m; the scale is set so the mean is the given strength."));
  k.push_back(entries("bond", "Explicit bonds between scenario particles."));
  k.push_back(
      of_type(integer("bond[].particles", kNonNegative, "", "The two particle indices (required)."),
              VT::kIntegerArray));
  k.push_back(text("bond[].type", true, "", "Bond type name."));
}

void add_lab_and_breakage_keys(std::vector<KeySpec>& k) {
  // [lab]: declared by the tests (io/lab_tests.hpp)
  for (auto& spec : lab_key_specs()) k.push_back(std::move(spec));

  // [breakage]
  k.push_back(table("breakage",
                    "Replacement breakage of grains (seed ch. 4): a sphere whose criterion stress "
                    "reaches its strength is replaced by fragments."));
  k.push_back(choice(
      "breakage.criterion", false, "max_contact_force",
      {"max_contact_force", "mean_stress", "octahedral_shear", "tsoungui", "mean_normal_force"},
      "Stress compared with the strength: F_max/d^2 (seed), p, q, (s1 - 3 s3)/2, mean F_n/d^2."));
  k.push_back(choice("breakage.strength", false, "weibull", {"weibull", "constant"},
                     "Per-grain strength: Weibull with size effect, P_s = exp[-(d/d0)^3 "
                     "(s/sigma0)^m], or sigma0."));
  k.push_back(quantity("breakage.sigma0", kPressure, kPositive, true, "",
                       "Characteristic strength at d0 (seed table 4.2: 12 MPa)."));
  k.push_back(quantity("breakage.weibull_modulus", kDimensionless, kPositive, false, "3",
                       "Weibull modulus m (seed table 4.2: 3)."));
  k.push_back(quantity("breakage.reference_diameter", kLength, kPositive, false,
                       "mean initial diameter of the breakable grains", "d0 of the size effect."));
  k.push_back(integer("breakage.check_every", kAtLeastOne, "10",
                      "Steps between breakage checks (seed: 10)."));
  k.push_back(quantity("breakage.min_diameter", kLength, kNonNegative, false, "0",
                       "Smaller spheres never split (seed: 0.2 mm, the XCT resolution)."));
  k.push_back(integer("breakage.max_generations", kAtLeastOne, "4",
                      "Generations of particles, the originals counted as the first (seed: 4)."));
  k.push_back(choice("breakage.plane", false, "seed",
                     {"seed", "max_tensile_stress", "max_contact_force", "force_chain",
                      "three_largest_forces", "weighted_distance"},
                     "Breakage plane rule: the seed's (sec. 4.4) or M1-M5 of seed sec. 4.3.2."));
  k.push_back(choice("breakage.fragments", false, "hybrid17",
                     {"hybrid17", "mcdowell_de_bono", "lobo_guerrero", "ciantia14"},
                     "Fragment template: two bonded 17-ball clusters (seed), 2, 8 or 14 spheres."));
  k.push_back(choice(
      "breakage.mass", false, "lose", {"lose", "conserve"},
      "lose: the volume outside the fragments is lost as fines; conserve: denser fragments."));
  k.push_back(quantity(
      "breakage.surface_energy", kStiffness, kNonNegative, false, "0.5 N/m",
      "Surface free energy Gamma [J/m^2 = N/m] (seed sec. 5.3.4: 0.5; rocks 0.3-1.0): history "
      "column breakage_surface_energy = Gamma x surface_created."));
  k.push_back(text("breakage.fragment_bond", false, "",
                   "[[bond_type]] joining the balls of a bonded fragment."));
  k.push_back(
      of_type(text("breakage.materials", false, "all", "Breakable materials."), VT::kStringArray));
}

void add_walls_keys(std::vector<KeySpec>& k) {
  // [[wall]]
  const std::vector<std::string> flat{"plane", "disk"};
  const std::vector<std::string> round{"disk", "cylinder"};
  k.push_back(entries("wall", "Rigid walls."));
  k.push_back(text("wall[].name", true, "", "Unique name, used by stages and output columns."));
  k.push_back(choice("wall[].shape", true, "", {"plane", "disk", "cylinder"},
                     "Plane (point, normal), disk (center, normal, radius) or cylinder "
                     "(center, axis, radius, height; contact on the inside)."));
  k.push_back(
      vector("wall[].point", kLength, false, "",
             "Plane point, disk centre or cylinder base centre (one of point/center required)."));
  k.push_back(only_for(vector("wall[].center", kLength, false, "", "Alias of point."), round));
  k.push_back(only_for(vector("wall[].normal", kDimensionless, true, "",
                              "Normal, pointing towards the particles; normalised."),
                       flat));
  k.push_back(only_for(
      vector("wall[].axis", kDimensionless, true, "", "Cylinder axis; normalised."), {"cylinder"}));
  k.push_back(only_for(
      quantity("wall[].radius", kLength, kPositive, true, "", "Disk or cylinder radius."), round));
  k.push_back(only_for(quantity("wall[].height", kLength, kPositive, true, "",
                                "Cylinder height along the axis from its base centre."),
                       {"cylinder"}));
  k.push_back(text("wall[].material", true, "", "Material name."));
  k.push_back(
      vector("wall[].velocity", kVelocity, false, "[0, 0, 0]", "Imposed translation velocity."));
  k.push_back(only_for(table("wall[].servo", "Force-controlled motion along the normal."), flat));
  k.push_back(quantity("wall[].servo.target_force", kForce, kNonNegative, false, "",
                       "Compressive force to reach (exactly one of target_force/target_stress)."));
  k.push_back(quantity("wall[].servo.target_stress", kPressure, kNonNegative, false, "",
                       "Compressive stress over the wall's loaded area."));
  k.push_back(quantity("wall[].servo.gain", kServoGain, kPositive, true, "",
                       "Velocity per unit force error."));
  k.push_back(quantity("wall[].servo.max_velocity", kVelocity, kPositive, true, "",
                       "Speed limit of the servo."));
  k.push_back(quantity("wall[].servo.area", kArea, kPositive, false, "disk area / cell section",
                       "Loaded area for stress targets (default: the disk's area, or the "
                       "cylinder cell's cross-section for a plane)."));
}

void add_stages_keys(std::vector<KeySpec>& k) {
  const auto params = contact::material_params();
  // [[stage]]
  k.push_back(entries(
      "stage", "Stages, run in order; at least one unless [lab] adds its own (they run first).",
      false));
  k.push_back(text("stage[].name", false, "\"stage-N\"", "Unique name, reported in run.json."));
  k.push_back(table("stage[].until", "Stop rule: exactly one of the keys below.", true));
  k.push_back(quantity("stage[].until.time", kTime, kPositive, false, "", "Stage duration."));
  k.push_back(integer("stage[].until.steps", kAtLeastOne, "", "Number of steps."));
  k.push_back(table("stage[].until.wall_displacement", "Stop when a wall has moved this far."));
  k.push_back(text("stage[].until.wall_displacement.wall", true, "", "Wall name."));
  k.push_back(quantity("stage[].until.wall_displacement.value", kLength, kAny, true, "",
                       "Distance moved since the stage start (non-zero)."));
  k.push_back(of_type(quantity("stage[].until.axial_strain", kDimensionless, kUnitOpen, false, "",
                               "Strain of the gap between two walls, or a table with value, wall, "
                               "base_wall."),
                      VT::kQuantityOrTable));
  k.push_back(quantity("stage[].until.axial_strain.value", kDimensionless, kUnitOpen, true, "",
                       "Axial strain to reach."));
  k.push_back(text("stage[].until.axial_strain.wall", false, "\"top\"", "Moving wall."));
  k.push_back(text("stage[].until.axial_strain.base_wall", false, "\"bottom\"",
                   "Opposite wall; the gap is the sample height."));
  // Below 1e-12 the ratio is under the round-off of the force sums (about 1e-16 of each
  // force, times the square root of the contact count), so the stage would never end.
  k.push_back(quantity(
      "stage[].until.equilibrium", kDimensionless, Interval{1e-12, kInf, false, true}, false, "",
      "Stop when the mean unbalanced force ratio falls below it (a target below 1e-12 "
      "is under the round-off of the force sums and is never met)."));
  k.push_back(integer("stage[].until.bonds_broken", kAtLeastOne, "",
                      "Stop when this many bonds have failed since the stage start."));
  k.push_back(
      table("stage[].until.fragmentation",
            "Stop a set approach after the loading force first drops (see the user guide)."));
  k.push_back(text("stage[].until.fragmentation.wall", false, "\"top\"", "Loading wall."));
  k.push_back(text("stage[].until.fragmentation.base_wall", false, "\"bottom\"", "Opposite wall."));
  k.push_back(quantity("stage[].until.fragmentation.drop", kDimensionless, kUnitOpen, false, "0.3",
                       "Fraction of the running peak force lost at fragmentation."));
  k.push_back(quantity("stage[].until.fragmentation.split", kDimensionless, kUnitClosedOpen, false,
                       "0.1", "... or the mass fraction the largest bonded piece lost (0: off)."));
  k.push_back(quantity("stage[].until.fragmentation.then", kLength, kNonNegative, true, "",
                       "Further approach of the walls after the drop."));
  k.push_back(quantity("stage[].until.fragmentation.max_displacement", kLength, kPositive, false,
                       "", "Stop anyway at this approach (no fragmentation found)."));
  k.push_back({"stage[].set",
               VT::kOpenTable,
               {},
               kAny,
               false,
               "",
               {},
               {},
               "Values applied at the stage start, keyed by the strings below."});
  k.push_back(vector("stage[].set.\"run.gravity\"", kAcceleration, false, "", "Gravity."));
  k.push_back(quantity("stage[].set.\"run.dt\"", kTime, kPositive, false, "", "Time step."));
  k.push_back(vector("stage[].set.\"wall.<name>.velocity\"", kVelocity, false, "",
                     "Imposed wall velocity."));
  k.push_back({"stage[].set.\"wall.<name>.servo\"",
               VT::kFalse,
               {},
               kAny,
               false,
               "",
               {},
               {},
               "false: disable the wall's servo."});
  k.push_back(quantity("stage[].set.\"wall.<name>.servo.target_force\"", kForce, kNonNegative,
                       false, "", "Servo target force (the wall must define a servo)."));
  k.push_back(quantity("stage[].set.\"wall.<name>.servo.target_stress\"", kPressure, kNonNegative,
                       false, "", "Servo target stress (the wall must define a servo)."));
  for (const auto& p : params)
    if (p.settable) {
      k.push_back(from_param("stage[].set.\"material.<name>.", p, "\""));
      k.back().default_value.clear();  // a `set` has a value, not a default
    }
}

void add_output_and_sweep_keys(std::vector<KeySpec>& k) {
  // [output]
  k.push_back(table("output", "What is written, and how often."));
  k.push_back(integer("output.history_every", kAtLeastOne, "10", "Steps between history rows."));
  k.push_back(of_type(integer("output.probes", kNonNegative, "[]",
                              "Particle indices whose state is written to history."),
                      VT::kIntegerArray));
  k.push_back(of_type(quantity("output.snapshot_every", kTime, kPositive, false, "",
                               "VTK snapshot interval: integer steps or a time; none if absent."),
                      VT::kStepsOrTime));
  k.push_back(integer("output.checkpoint_every", kAtLeastOne, "",
                      "Steps between periodic checkpoints; none if absent."));
  k.push_back(
      quantity("output.checkpoint_interval", kTime, kNonNegative, false, "\"10 min\"",
               "Wall time between checkpoints (and one at every stage end), so that a killed run "
               "loses at most this much; 0 = none but on Ctrl-C/SIGTERM and at guards."));
  k.push_back(
      integer("output.fragments_every", kAtLeastOne, "",
              "Steps between fragments/fragments_<step>.csv files (bonded runs); fragments.csv "
              "is always written at the end."));

  // [sweep]: read by `fragdem sweep`; `fragdem run` ignores it.
  k.push_back(
      table("sweep", "Parameter sweep for `fragdem sweep FILE` (ignored by `fragdem run`)."));
  k.push_back({"sweep.parameters",
               VT::kOpenTable,
               {},
               kAny,
               false,
               "",
               {},
               {},
               "Scenario keys (as for --set, e.g. \"material[0].friction\") mapped to a list of "
               "values, or to a range table { from, to, count, scale = \"linear\" | \"log\" }."});
  k.push_back(
      choice("sweep.combine", false, "\"grid\"", {"grid", "zip"},
             "grid: every combination of the parameter lists; zip: the i-th values together."));
  k.push_back(integer("sweep.replicas", kAtLeastOne, "1",
                      "Runs per combination, with seeds run.seed, run.seed + 1, ..."));
  k.push_back(integer("sweep.jobs", kNonNegative, "0", "Runs at once (processes); 0 = all cores."));
  k.push_back(integer("sweep.threads_per_run", kAtLeastOne, "1", "Threads of each run."));
}

// The table in documentation order, one function per section.
std::vector<KeySpec> build_keys() {
  std::vector<KeySpec> k;
  add_run_keys(k);
  add_materials_keys(k);
  add_particles_keys(k);
  add_lattice_and_grain_generators_keys(k);
  add_bonded_specimen_generator_keys(k);
  add_aggregates_keys(k);
  add_file_and_random_fill_generators_keys(k);
  add_bonds_keys(k);
  add_lab_and_breakage_keys(k);
  add_walls_keys(k);
  add_stages_keys(k);
  add_output_and_sweep_keys(k);
  return k;
}

std::string escape_cell(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

std::string unit_text(const KeySpec& s) {
  if (s.type != VT::kQuantity && s.type != VT::kVector && s.type != VT::kTimeOrAuto &&
      s.type != VT::kStepsOrTime && s.type != VT::kQuantityOrTable && s.type != VT::kQuantityArray)
    return "";
  if (s.dimension == kDimensionless) return s.type == VT::kVector ? "direction" : "dimensionless";
  const std::string ex =
      s.type == VT::kVector ? "0 0 " + example(s.dimension) : example(s.dimension);
  return fmt::format("{} [{}], e.g. `\"{}\"`",
                     describe(s.dimension).substr(describe(s.dimension).find(' ') + 1),
                     si_unit(s.dimension), ex);
}

}  // namespace

const std::vector<KeySpec>& scenario_keys() {
  static const std::vector<KeySpec> keys = build_keys();
  return keys;
}

const std::vector<const KeySpec*>& find_key_specs(std::string_view pattern) {
  static const auto index = [] {
    std::unordered_map<std::string, std::vector<const KeySpec*>> m;
    for (const auto& s : scenario_keys()) m[s.path].push_back(&s);
    return m;
  }();
  static const std::vector<const KeySpec*> none;
  const auto it = index.find(std::string(pattern));
  return it == index.end() ? none : it->second;
}

const KeySpec* find_key_spec(std::string_view pattern) {
  const auto& specs = find_key_specs(pattern);
  return specs.empty() ? nullptr : specs.front();
}

const KeySpec* find_key_spec(std::string_view pattern, std::string_view kind) {
  const auto& specs = find_key_specs(pattern);
  if (specs.empty()) return nullptr;
  for (const KeySpec* s : specs) {
    const auto& a = s->applies_to;
    if (kind.empty() || a.empty() || std::find(a.begin(), a.end(), kind) != a.end()) return s;
  }
  return specs.front();
}

std::string type_text(const KeySpec& s) {
  switch (s.type) {
    case VT::kTable:
      return "table";
    case VT::kTableArray:
      return "array of tables";
    case VT::kOpenTable:
      return "table of settings";
    case VT::kString:
      return s.choices.empty() ? "string" : "string (choice)";
    case VT::kInteger:
      return "integer";
    case VT::kBoolean:
      return "boolean";
    case VT::kQuantity:
      return "quantity";
    case VT::kVector:
      return "vector";
    case VT::kStringPair:
      return "array of 2 strings";
    case VT::kIntegerTriple:
      return "array of 3 integers";
    case VT::kIntegerArray:
      return "array of integers";
    case VT::kStringArray:
      return "array of strings";
    case VT::kQuantityArray:
      return "array of quantities";
    case VT::kTimeOrAuto:
      return "\"auto\" or quantity";
    case VT::kStepsOrTime:
      return "integer or quantity";
    case VT::kQuantityOrTable:
      return "quantity or table";
    case VT::kFalse:
      return "false";
  }
  return "?";
}

std::string scenario_reference_markdown() {
  std::string out;
  std::string section;
  for (const auto& s : scenario_keys()) {
    const std::string top = s.path.substr(0, s.path.find_first_of(".["));
    if (top != section) {
      section = top;
      const bool array = s.type == VT::kTableArray;
      out += fmt::format("{}## `{}{}{}`\n\n{}\n\n", out.empty() ? "" : "\n", array ? "[[" : "[",
                         top, array ? "]]" : "]", s.description);
      out += "| Key | Type | Unit | Allowed | Default | Applies to | Description |\n";
      out += "|---|---|---|---|---|---|---|\n";
      continue;
    }
    std::string allowed = s.range.describe();
    if (!s.choices.empty()) {
      for (const auto& c : s.choices)
        allowed += (allowed.empty() ? "" : ", ") + fmt::format("`\"{}\"`", c);
    }
    std::string applies;
    for (const auto& a : s.applies_to) applies += (applies.empty() ? "" : ", ") + a;
    std::string def = s.required ? "required" : s.default_value;
    // Values are code; words ("required", "mixed") are prose.
    const bool word = !def.empty() && std::isalpha(static_cast<unsigned char>(def[0])) &&
                      def != "true" && def != "false";
    if (!def.empty() && !word) def = fmt::format("`{}`", def);
    out += fmt::format("| `{}` | {} | {} | {} | {} | {} | {} |\n", escape_cell(s.path),
                       type_text(s), escape_cell(unit_text(s)), escape_cell(allowed),
                       escape_cell(def), applies, escape_cell(s.description));
  }
  return out;
}

}  // namespace fragdem::io
