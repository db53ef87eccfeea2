// The parsed, validated scenario: every quantity in SI.  Produced by io/scenario_reader,
// consumed by engine/world_builder.  Field names follow the TOML keys of SCENARIO.md.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <array>
#include <variant>
#include <vector>

#include "fragdem/core/error.hpp"
#include "fragdem/core/vec3.hpp"
#include "fragdem/world/material.hpp"
#include "fragdem/world/wall.hpp"

namespace fragdem::io {

using world::LawKind;
using world::WallShape;

struct RunConfig {
  std::string name = "fragdem";
  std::uint64_t seed = 1;
  Vec3 gravity = Vec3::Zero();    // [m/s^2]
  std::optional<double> dt;       // [s]; empty = "auto"
  double dt_safety = 0.2;         // fraction of the critical step, (0, 1]
  int threads = 0;                // 0 = all cores
  bool density_scaling = false;   // seed ch. 3 fictitious inertia
  double max_overlap_ratio = 0.5; // overlap / smaller radius that stops the run as unstable
  double overlap_tolerance = 0.01; // initial overlap of explicit particles accepted, / smaller radius
};

struct MaterialConfig {
  std::string name;
  double density = 0;                  // [kg/m^3]
  LawKind law = LawKind::kHertzMindlin;
  std::optional<double> young;         // E [Pa]
  std::optional<double> shear_modulus; // G [Pa]
  double poisson = 0.25;               // nu [-], in (-1, 0.5)
  std::optional<double> kn;            // linear law normal stiffness [N/m]
  std::optional<double> ks;            // linear law tangential stiffness [N/m]
  double friction = 0.5;               // Coulomb mu [-]
  double restitution = 1.0;            // normal e [-], (0, 1]
  double local_damping = 0.0;          // PFC alpha [-], [0, 1)
  SourcePosition where;
};

struct InteractionConfig {
  std::string material_a, material_b;
  std::optional<double> friction;
  std::optional<double> restitution;
  std::optional<double> kn, ks;        // linear law override [N/m]
  SourcePosition where;
};

struct ParticleConfig {
  std::string material;
  double radius = 0;                   // [m]
  Vec3 position = Vec3::Zero();        // [m]
  Vec3 velocity = Vec3::Zero();        // [m/s]
  Vec3 angular_velocity = Vec3::Zero();// [rad/s]
  bool fixed = false;
  SourcePosition where;
};

struct LatticeGenerator {               // [[generate]] kind = "lattice"
  std::string material;
  double radius = 0;                    // [m]
  double spacing = 0;                   // centre-to-centre [m]
  std::array<int, 3> count{1, 1, 1};
  Vec3 origin = Vec3::Zero();
  double jitter = 0;                    // fraction of spacing
  Vec3 velocity = Vec3::Zero();
  SourcePosition where;
};

struct XyzrFileGenerator {              // [[generate]] kind = "file": "id x y z r" rows (SI)
  std::string material;
  std::string path;                     // as written, resolved against the scenario file's folder
  Vec3 velocity = Vec3::Zero();
  SourcePosition where;
};

using GeneratorConfig = std::variant<LatticeGenerator, XyzrFileGenerator>;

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
  Vec3 point = Vec3::Zero();            // plane point / disk centre / cylinder base centre [m]
  Vec3 normal{0, 0, 1};                 // plane and disk normal; cylinder axis (unit)
  double radius = 0;                    // disk and cylinder [m]
  double height = 0;                    // cylinder [m]
  std::string material;
  Vec3 velocity = Vec3::Zero();         // imposed [m/s]
  std::optional<ServoConfig> servo;
  SourcePosition where;
};

enum class StopKind { kTime, kSteps, kWallDisplacement, kAxialStrain, kEquilibrium };

struct StopRule {
  StopKind kind = StopKind::kSteps;
  double value = 0;                     // time [s], steps, displacement [m], strain [-], ratio [-]
  std::string wall;                     // wall_displacement / axial_strain: the moving wall
  std::string base_wall;                // axial_strain: the opposite wall (gap = sample height)
};

// A value assigned by a stage's `set` table, typed by the key it targets.
using SetValue = std::variant<double, Vec3, bool>;
struct SetAction {
  std::string key;                      // e.g. "wall.top.velocity", "run.gravity"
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
  int history_every = 10;               // steps
  std::vector<int> probes;              // particle indices
  std::optional<int> snapshot_every_steps;
  std::optional<double> snapshot_every_time;  // [s]
  std::optional<int> checkpoint_every_steps;  // periodic checkpoints (besides on interrupt)
};

struct Scenario {
  std::string file;                     // path as given
  std::string source_text;              // the TOML text (echoed into the checkpoint)
  RunConfig run;
  std::vector<MaterialConfig> materials;
  std::vector<InteractionConfig> interactions;
  std::vector<ParticleConfig> particles;
  std::vector<GeneratorConfig> generators;
  std::vector<WallConfig> walls;
  std::vector<StageConfig> stages;
  OutputConfig output;
};

}  // namespace fragdem::io
