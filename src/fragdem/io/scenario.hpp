// The parsed, validated scenario: every quantity in SI.  Produced by io/scenario_reader,
// consumed by engine/world_builder.  Field names follow the TOML keys of SCENARIO.md.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "fragdem/core/error.hpp"
#include "fragdem/core/vec3.hpp"
#include "fragdem/genesis/aggregate_placement.hpp"
#include "fragdem/genesis/random_fill.hpp"
#include "fragdem/genesis/size_distribution.hpp"
#include "fragdem/genesis/void_spheres.hpp"
#include "fragdem/io/lab_tests.hpp"
#include "fragdem/world/bond_store.hpp"
#include "fragdem/world/material.hpp"
#include "fragdem/world/wall.hpp"

namespace fragdem::io {

using world::LawKind;
using world::WallShape;

struct RunConfig {
  std::string name = "fragdem";
  std::uint64_t seed = 1;
  Vec3 gravity = Vec3::Zero();     // [m/s^2]
  std::optional<double> dt;        // [s]; empty = "auto"
  double dt_safety = 0.2;          // fraction of the critical step, (0, 1]
  int threads = 0;                 // 0 = all cores
  bool density_scaling = false;    // seed ch. 3 fictitious inertia
  bool exact_dissipation = true;   // energy ledger: dashpots booked exactly (engine.hpp)
  double max_overlap_ratio = 0.5;  // overlap / smaller radius that stops the run as unstable
  double overlap_tolerance =
      0.01;  // initial overlap of explicit particles accepted, / smaller radius
  std::optional<double> max_wall_time;  // [s]: end as "stopped", with a checkpoint
  std::optional<long long> max_steps;   // likewise after this many steps (of the whole run)
};

// A [[material]] as written: the parameters not given are NaN (contact/material_completion.hpp
// derives them); keys and defaults are declared by the models (contact/contact_model.hpp).
struct MaterialConfig : world::Material {
  SourcePosition where;
};

struct InteractionConfig {
  std::string material_a, material_b;
  std::optional<double> friction;
  std::optional<double> restitution;
  std::optional<double> kn, ks;                             // linear law override [N/m]
  std::optional<double> rolling_friction, rolling_damping;  // contact/rolling_resistance.hpp
  SourcePosition where;
};

struct ParticleConfig {
  std::string material;
  double radius = 0;                     // [m]
  Vec3 position = Vec3::Zero();          // [m]
  Vec3 velocity = Vec3::Zero();          // [m/s]
  Vec3 angular_velocity = Vec3::Zero();  // [rad/s]
  bool fixed = false;
  SourcePosition where;
};

struct LatticeGenerator {  // [[generate]] kind = "lattice"
  std::string material;
  double radius = 0;   // [m]
  double spacing = 0;  // centre-to-centre [m]
  std::array<int, 3> count{1, 1, 1};
  Vec3 origin = Vec3::Zero();
  double jitter = 0;  // fraction of spacing
  Vec3 velocity = Vec3::Zero();
  SourcePosition where;
};

struct XyzrFileGenerator {  // [[generate]] kind = "file": "id x y z r" rows (SI)
  std::string material;
  std::string path;  // as written, resolved against the scenario file's folder
  Vec3 velocity = Vec3::Zero();
  SourcePosition where;
};

// [[generate]] kind = "hcp_cluster": a crushable grain, equal balls on a hexagonal close
// packing inside a sphere (seed sec. 3.2.2), optionally flattened, flawed and bonded.
struct HcpClusterGenerator {
  std::string material;
  double radius = 0;    // ball radius [m]
  double diameter = 0;  // grain diameter D [m]
  Vec3 center = Vec3::Zero();
  double layer_angle = 0;  // HCP layers' tilt from the horizontal [rad]
  double flatten = 0;      // fraction of D trimmed off in z, in total
  double porosity = 0;     // fraction of balls removed at random
  int flaw_count = 0;      // or: this many flaws ...
  int flaw_size = 1;       // ... of this many balls each
  std::string bond;        // [[bond_type]] joining touching balls; empty = none
  double bond_gap = 0;     // surfaces closer than this count as touching [m]
  Vec3 velocity = Vec3::Zero();
  SourcePosition where;
};

// [[generate]] kind = "random_fill": grains drawn from a size distribution and placed without
// overlap in a cylinder or box (seed sec. 4.5.1), for a deposition stage to settle under
// gravity.  The placement runs when the world is built (lab/random_fill_generator.hpp).
struct RandomFillGenerator {
  std::string material;
  genesis::FillRegion region;        // cylinder (base centre, R, H; axis +z) or box
  genesis::SizeDistribution sizes;   // diameters by number: normal, uniform, or a table by mass
  std::optional<double> uniformity;  // Cu, when the normal was given as Cu and D50 ...
  std::optional<double> d50;         // ... D50 by mass [m] (echoed in run.json)
  std::string psd_file;              // sizes = "table": the CSV, resolved against the scenario
  genesis::FillTarget target;        // count, or solid fraction of the region volume
  genesis::FillOptions options;      // min_gap [m], max_attempts
  Vec3 velocity = Vec3::Zero();      // [m/s]
  SourcePosition where;
};

// [[generate]] kind = "bonded_specimen": a bonded-particle specimen made by the Potyondy &
// Cundall (2004) genesis (seed sec. 6.3.2): a box compacted to an isotropic stress, floaters
// grown, every contact bonded, walls removed and relaxed, then cut to a disc (axis y, for the
// Brazilian test) or a cylinder (axis z, for uniaxial compression) centred on `center`.
enum class SpecimenShape { kDisc, kCylinder };

// [generate.aggregates] of a bonded_specimen: a concrete specimen (seed sec. 6.3.3): coarse
// aggregates of template shapes placed by a grading curve (seed eq. 6.11) until their volume
// fraction is within `tolerance` of `fraction`; the balls inside take `material` and the bonds
// inside `bond`; interface bonds are `interface_bond`, kept with probability
// itz_contact_ratio; mortar balls deleted to the void ratio (lab/concrete_aggregates.hpp).
struct AggregatesConfig {
  std::string templates;           // folder of .xyz/.ply/.stl shapes, relative to the scenario
  genesis::GradingCurve grading;   // coarse aggregates, by mass
  double fraction = 0.45;          // target volume fraction phi* (seed: about 45 %)
  double tolerance = 0.01;         // relative (seed: 1 %)
  double itz_contact_ratio = 0.8;  // alpha (seed: 0.8)
  double void_ratio = 0.04;        // share of void_basis (seed: 4 %)
  genesis::VoidBasis void_basis = genesis::VoidBasis::kSpecimenVolume;  // or the balls' volume
  double void_clearance = 0;            // [m] no void centre nearer the surface (seed: 0)
  std::string material;                 // the aggregates' balls; empty: the specimen's
  std::string bond;                     // [[bond_type]] inside an aggregate
  std::string interface_bond;           // [[bond_type]] across an interface; empty: the specimen's
  genesis::PlacementOptions placement;  // boundary, size measure, gap, attempts
  std::optional<std::uint64_t> seed;    // own seed: other aggregates in the same packing
  SourcePosition where;
};

struct BondedSpecimenGenerator {
  std::string material;
  SpecimenShape shape = SpecimenShape::kCylinder;
  double diameter = 0;         // D [m]
  double length = 0;           // disc thickness t or cylinder height L [m]
  double flat_angle = 0;       // disc: arc 2 alpha cut flat where each platen bears [rad]
  Vec3 center = Vec3::Zero();  // [m]
  double min_radius = 0;       // R_min [m] (seed: 1 mm)
  double radius_ratio = 1.66;  // R_max / R_min (seed)
  double porosity = 0.35;      // of the initial cloud (seed: about 35 %)
  double genesis_stress = 0;   // isotropic stress of the compaction [Pa] (seed: 1 % of UCS)
  std::optional<double> material_density;  // rho_mat: balls get (1 + n) rho_mat (seed eq. 6.8)
  std::string bond;                        // [[bond_type]] installed on every contact
  double bond_gap = 0;                     // surfaces closer than this are bonded [m]
  double relax_ratio = 1e-3;               // relaxation ends below this unbalanced-force ratio
  std::string genesis_cache;  // folder of cached compactions, relative to the scenario; empty: none
  int genesis_threads = 0;    // threads of the compaction (part of its cache key); 0: the run's
  std::optional<AggregatesConfig> aggregates;  // concrete; none: mortar
  SourcePosition where;
};

using GeneratorConfig = std::variant<LatticeGenerator, XyzrFileGenerator, HcpClusterGenerator,
                                     RandomFillGenerator, BondedSpecimenGenerator>;

enum class StrengthDistribution { kConstant, kNormal, kWeibull };

// How the softening bond's shear branch falls from its peak (bond/softening_bond.hpp).
enum class ShearSoftening {
  kShape,   // the normal branch's shape: the same u_f / u_p
  kEnergy,  // the normal branch's energy: the area under it is G_f A0 too (brittle if less)
  kBrittle  // no softening: the shear spring breaks at its peak
};

// [[bond_type]]: parallel-bond properties (Potyondy & Cundall 2004; seed table 3.1) or a
// displacement-softening contact bond (seed sec. 6.3.1, table 6.2).
struct BondTypeConfig {
  std::string name;
  world::BondModel model = world::BondModel::kParallel;
  double radius_multiplier = 1.0;          // bond radius / smaller ball radius
  std::optional<double> kn, ks;            // stiffness per unit area [N/m^3]
  std::optional<double> young;             // or from moduli: kn = E / (R_a + R_b) ...
  std::optional<double> shear_modulus;     // ... ks = G / (R_a + R_b)   (seed ch. 4)
  double tensile_strength = 0;             // sigma_c [Pa]
  std::optional<double> shear_strength;    // tau_c [Pa]; default = tensile
  std::optional<double> strength_ratio;    // softening: tau / sigma_t [-]
  double stiffness_ratio = 1.0;            // softening: k_nl / k_sl [-]
  std::optional<double> fracture_energy;   // softening: G_f [N/m]
  std::optional<double> ultimate_opening;  // softening: u_f [m], or G_f = sigma_t u_f / 2
  ShearSoftening shear_softening = ShearSoftening::kShape;  // softening: the shear branch
  bool contact_shear = true;  // softening: the contact's tangential force acts while bonded
  StrengthDistribution distribution = StrengthDistribution::kConstant;
  double strength_cv = 0;      // normal: standard deviation / mean
  double weibull_modulus = 0;  // weibull: shape m (scale gives the stated mean)
  SourcePosition where;
};

// [[bond]]: one explicit bond between two scenario particles.
struct BondConfig {
  int a = 0, b = 0;  // particle indices
  std::string type;
  SourcePosition where;
};

// [breakage]: replacement breakage of grains (seed ch. 4, lab/grain_breakage.hpp).  The names
// are checked by the reader against the lists in breakage/ (criteria, strength, plane_rules,
// fragment_templates), which stay the single source of the allowed values.
struct BreakageConfig {
  bool enabled = false;
  std::string criterion = "max_contact_force";
  std::string strength = "weibull";  // "weibull" | "constant"
  double sigma0 = 0;                 // [Pa] characteristic strength at d0 (seed: 12 MPa)
  double weibull_modulus = 3.0;      // m (seed table 4.2)
  std::optional<double>
      reference_diameter;   // d0 [m]; default: mean initial diameter of the breakable grains
  int check_every = 10;     // steps (seed: 10)
  double min_diameter = 0;  // [m] (seed: 0.2 mm)
  int max_generations = 4;  // particle generations, originals included (seed: 4)
  std::string plane = "seed";
  std::string fragments = "hybrid17";
  std::string mass = "lose";           // "lose" | "conserve"
  double surface_energy = 0.5;         // Gamma [J/m^2] (seed sec. 5.3.4)
  std::string fragment_bond;           // [[bond_type]] of the fragment bonds (bonded templates)
  std::vector<std::string> materials;  // breakable materials; empty: all
  SourcePosition where;
};

struct ServoConfig {
  std::optional<double> target_force;   // [N], along the wall normal, pushing on particles
  std::optional<double> target_stress;  // [Pa], over the wall's loaded area
  double gain = 0;                      // [m/(s N)]: velocity = gain * force error
  double max_velocity = 0;              // [m/s]
  std::optional<double> area;           // [m^2] loaded area for target_stress (default: disk
                                        // area, or a cylinder cell's cross-section for planes)
};

struct WallConfig {
  std::string name;
  WallShape shape = WallShape::kPlane;
  Vec3 point = Vec3::Zero();  // plane point / disk centre / cylinder base centre [m]
  Vec3 normal{0, 0, 1};       // plane and disk normal; cylinder axis (unit)
  double radius = 0;          // disk and cylinder [m]
  double height = 0;          // cylinder [m]
  std::string material;
  Vec3 velocity = Vec3::Zero();  // imposed [m/s]
  std::optional<ServoConfig> servo;
  SourcePosition where;
};

enum class StopKind {
  kTime,
  kSteps,
  kWallDisplacement,
  kAxialStrain,
  kEquilibrium,
  kBondsBroken,    // this many bonds failed since the stage start
  kFragmentation,  // a loading force dropped below (1 - drop) x its peak, then `then` more approach
};

struct StopRule {
  StopKind kind = StopKind::kSteps;
  double value = 0;       // time [s], steps, displacement [m], strain [-], ratio [-]
  std::string wall;       // wall_displacement / axial_strain: the moving wall
  std::string base_wall;  // axial_strain: the opposite wall (gap = sample height)
  // fragmentation: the force is the mean compressive force on wall and base_wall, the
  // displacement their approach since the stage start.
  double drop = 0.3;         // fraction of the peak force lost
  double split = 0.1;        // or: a bonded piece of this mass fraction broke off
  long long min_breaks = 0;  // a drop counts once this many bonds broke (a drop
                             // before is seating, or the specimen shifting)
  double then = 0;           // further approach after the drop [m]
  // equilibrium: also every active servo within this fraction of its target (0: not checked)
  double servo_tolerance = 0;
  double max_displacement = 0;  // give up (status still completed) [m]; 0 = never
                                // bonds_broken: also stop once `wall` moved this far
};

// A value assigned by a stage's `set` table, typed by the key it targets.
using SetValue = std::variant<double, Vec3, bool>;
struct SetAction {
  std::string key;  // e.g. "wall.top.velocity", "run.gravity"
  SetValue value;
  SourcePosition where;
};

struct StageConfig {
  std::string name;
  StopRule until;
  std::vector<SetAction> set;
  SourcePosition where;
};

struct OutputConfig {
  int history_every = 10;   // steps
  std::vector<int> probes;  // particle indices
  std::optional<int> snapshot_every_steps;
  std::optional<double> snapshot_every_time;  // [s]
  std::optional<int> checkpoint_every_steps;  // periodic checkpoints (besides on interrupt)
  double checkpoint_interval = 600;           // wall time between checkpoints [s]; 0 = none
  std::optional<int> fragments_every_steps;   // fragments/fragments_<step>.csv (bonded runs)
};

struct Scenario {
  std::string file;         // path as given
  std::string source_text;  // the TOML text (echoed into the checkpoint)
  RunConfig run;
  std::vector<MaterialConfig> materials;
  std::vector<InteractionConfig> interactions;
  std::vector<ParticleConfig> particles;
  std::vector<GeneratorConfig> generators;
  std::vector<WallConfig> walls;
  std::vector<StageConfig> stages;
  OutputConfig output;
  std::vector<BondTypeConfig> bond_types;
  std::vector<BondConfig> bonds;
  LabConfig lab;
  BreakageConfig breakage;
};

}  // namespace fragdem::io
