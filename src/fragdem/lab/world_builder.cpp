#include "fragdem/lab/world_builder.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <thread>

#include "fragdem/contact/material_completion.hpp"
#include "fragdem/core/random.hpp"
#include "fragdem/core/stop_request.hpp"
#include "fragdem/genesis/flaws.hpp"
#include "fragdem/genesis/hcp_cluster.hpp"
#include "fragdem/genesis/touching_pairs.hpp"
#include "fragdem/io/aggregate_library.hpp"
#include "fragdem/lab/bond_factory.hpp"
#include "fragdem/lab/bonded_specimen.hpp"
#include "fragdem/lab/concrete_aggregates.hpp"
#include "fragdem/lab/protocols/crush_lab.hpp"
#include "fragdem/lab/random_fill_generator.hpp"
#include "fragdem/lab/start_checks.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace fragdem::lab {

int resolve_threads(int requested) {
  if (requested > 0) return requested;
#ifdef _OPENMP
  return std::max(1, omp_get_num_procs());
#else
  return 1;
#endif
}

static world::Material to_material(const io::MaterialConfig& m) {
  return contact::complete_material(static_cast<const world::Material&>(m));
}

static void add_lattice(world::World& w, const io::LatticeGenerator& g, std::uint64_t seed,
                        int index) {
  const int mat = w.material_index(g.material);
  const double density = w.materials[static_cast<std::size_t>(mat)].density;
  auto rng = random_stream(seed, "generate." + std::to_string(index));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < g.count[2]; ++k)
    for (int j = 0; j < g.count[1]; ++j)
      for (int i = 0; i < g.count[0]; ++i) {
        Vec3 pos = g.origin + g.spacing * Vec3(i, j, k);
        if (g.jitter > 0) pos += g.jitter * g.spacing * Vec3(u(rng), u(rng), u(rng));
        w.particles.add({g.radius, pos, g.velocity, Vec3::Zero(), mat, false, density});
      }
}

// `g.path` is resolved already (io/read_bodies.cpp: against the scenario's folder).
static void add_xyzr_file(world::World& w, const io::XyzrFileGenerator& g) {
  namespace fs = std::filesystem;
  const fs::path path = g.path;
  std::ifstream in(path);
  if (!in) throw ScenarioError({{g.where, "generate.path", "cannot open " + path.string()}});
  const int mat = w.material_index(g.material);
  const double density = w.materials[static_cast<std::size_t>(mat)].density;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    double id, x, y, z, r;
    if (!(ls >> id >> x >> y >> z >> r) || r <= 0) {
      SourcePosition where{path.string(), line_no, 1};
      throw ScenarioError(
          {{where, "generate.path", "expected 'id x y z r' with r > 0 (SI units)"}});
    }
    w.particles.add({r, Vec3(x, y, z), g.velocity, Vec3::Zero(), mat, false, density});
  }
}

static int bond_type_index(const io::Scenario& s, const std::string& name) {
  for (std::size_t k = 0; k < s.bond_types.size(); ++k)
    if (s.bond_types[k].name == name) return static_cast<int>(k);
  return -1;
}

// Bonds every pair of the given particles whose surfaces are within `gap`.
static void bond_touching(world::World& w, std::span<const std::uint32_t> ids, double gap,
                          BondFactory& factory) {
  auto& p = w.particles;
  std::vector<Vec3> x;
  std::vector<double> r;
  x.reserve(ids.size());
  r.reserve(ids.size());
  for (auto id : ids) {
    x.push_back(p.x[p.slot_of(id)]);
    r.push_back(p.radius[p.slot_of(id)]);
  }
  const auto pairs = genesis::touching_pairs(x, r, gap);
  w.bonds.reserve(w.bonds.size() + pairs.size());
  for (const auto& [a, b] : pairs)
    w.bonds.add(ids[a], ids[b], factory.make(r[a], r[b]), x[b] - x[a]);
}

// A crushable grain (seed sec. 3.2.2 and 3.4): HCP balls in a sphere, flaws, bonds.
static void add_hcp_cluster(world::World& w, const io::Scenario& s,
                            const io::HcpClusterGenerator& g, int index) {
  const int mat = w.material_index(g.material);
  const double density = w.materials[static_cast<std::size_t>(mat)].density;
  genesis::HcpClusterSpec spec;
  spec.ball_radius = g.radius;
  spec.diameter = g.diameter;
  spec.layer_angle = g.layer_angle;
  spec.flatten = g.flatten;
  spec.center = g.center;
  std::vector<Vec3> centres = genesis::hcp_cluster(spec);
  if (centres.empty())
    throw ScenarioError(
        {{g.where, "generate",
          "the grain holds no whole ball; expected diameter well above 2 x radius"}});
  try {
    const std::uint64_t flaw_seed =
        mix_seed(s.run.seed ^ hash_name("flaws." + std::to_string(index)));
    if (g.porosity > 0) {
      const auto f =
          genesis::make_flaws(centres, g.radius, genesis::PorosityFlaws{g.porosity}, flaw_seed);
      centres = genesis::remove_indices(centres, f.removed);
    } else if (g.flaw_count > 0) {
      const auto f = genesis::make_flaws(
          centres, g.radius, genesis::ClusteredFlaws{g.flaw_count, g.flaw_size}, flaw_seed);
      centres = genesis::remove_indices(centres, f.removed);
    }
  } catch (const std::invalid_argument& e) {
    throw ScenarioError({{g.where, "generate", e.what()}});
  }
  std::vector<std::uint32_t> ids;
  ids.reserve(centres.size());
  for (const auto& c : centres) {
    ids.push_back(w.particles.add({g.radius, c, g.velocity, Vec3::Zero(), mat, false, density}));
    w.particles.cluster.back() = index;
  }
  if (g.bond.empty()) return;
  const int type = bond_type_index(s, g.bond);
  BondFactory factory(s.bond_types[static_cast<std::size_t>(type)], type, s.run.seed);
  bond_touching(w, ids, g.bond_gap, factory);
}

static void add_explicit_bonds(world::World& w, const io::Scenario& s) {
  std::vector<BondFactory> factories;
  for (std::size_t k = 0; k < s.bond_types.size(); ++k)
    factories.emplace_back(s.bond_types[k], static_cast<int>(k), s.run.seed ^ 0x5bd1e995ULL);
  auto& p = w.particles;
  for (const auto& b : s.bonds) {
    const auto ia = p.slot_of(static_cast<std::uint32_t>(b.a)),
               ib = p.slot_of(static_cast<std::uint32_t>(b.b));
    const int type = bond_type_index(s, b.type);
    w.bonds.add(static_cast<std::uint32_t>(b.a), static_cast<std::uint32_t>(b.b),
                factories[static_cast<std::size_t>(type)].make(p.radius[ia], p.radius[ib]),
                p.x[ib] - p.x[ia]);
  }
}

// Generated particles are checked here, where they exist (the reader checks explicit ones):
// a sphere poking through an oedometer cell would be expelled violently at the first step.
static void check_generated_inside_cylinders(const io::Scenario& s, const world::World& w,
                                             std::vector<ScenarioIssue>& issues) {
  const std::size_t first_generated = s.particles.size();
  for (const auto& cyl : w.walls) {
    if (cyl.shape != world::WallShape::kCylinder) continue;
    const auto& wc = s.walls[static_cast<std::size_t>(w.wall_index(cyl.name))];
    int reported = 0;
    for (std::size_t i = first_generated; i < w.particles.size() && reported < 3; ++i) {
      const Vec3 rel = w.particles.x[i] - cyl.point;
      const double h = rel.dot(cyl.normal);
      if (h < 0 || h > cyl.height) continue;
      const double rho = (rel - h * cyl.normal).norm();
      if (rho + w.particles.radius[i] > cyl.radius * (1 + 1e-9)) {
        issues.push_back({wc.where, "wall." + cyl.name,
                          "generated particle " + std::to_string(i) + " reaches " +
                              std::to_string(rho + w.particles.radius[i]) +
                              " m from the axis, outside the cylinder radius " +
                              std::to_string(cyl.radius) +
                              " m; move the generator or widen the cell"});
        ++reported;
      }
    }
  }
}

// The aggregates of a concrete specimen (seed sec. 6.3.3), or nothing for mortar.  Their own
// seed, when given, varies the aggregates in the same packing (which a genesis cache reuses).
static std::optional<ConcreteLayout> concrete_layout(const io::Scenario& s,
                                                     const io::BondedSpecimenGenerator& g,
                                                     const BondedSpecimen& specimen,
                                                     std::uint64_t seed) {
  if (!g.aggregates) return std::nullopt;
  const auto& a = *g.aggregates;
  const auto templates = io::load_aggregate_templates(
      (std::filesystem::path(s.file).parent_path() / a.templates).string());
  const std::uint64_t own = mix_seed(a.seed.value_or(seed) ^ hash_name("aggregates"));
  try {
    return lay_out_concrete(specimen, g, templates, own);
  } catch (const std::exception& e) {
    throw ScenarioError(
        {{a.where, "generate.aggregates", std::string("concrete genesis failed: ") + e.what()}});
  }
}

// A bonded-particle specimen (seed sec. 6.3.2): genesis in a world of its own, then its balls
// and relaxed bonds join this one.  With material_density the balls get (1 + n) rho_mat, n the
// specimen's porosity (seed eq. 6.8); an aggregate material of its own is corrected likewise,
// its density taken as its rho_mat.  Concrete: aggregate balls take the aggregate material,
// deleted (void) balls and removed (ITZ) bonds are left out, and the bonds of the aggregate and
// interface zones take their bond types' properties while keeping their relaxed state.
static void add_bonded_specimen(world::World& w, const io::Scenario& s,
                                const io::BondedSpecimenGenerator& g, int index, int threads,
                                std::vector<SpecimenReport>& reports) {
  const auto started = std::chrono::steady_clock::now();
  const int mat = w.material_index(g.material);
  const int type = bond_type_index(s, g.bond);
  BondFactory factory(s.bond_types[static_cast<std::size_t>(type)], type, s.run.seed);
  const std::uint64_t seed =
      mix_seed(s.run.seed ^ hash_name("bonded_specimen." + std::to_string(index)));
  BondedSpecimen specimen;
  try {
    const std::string cache =
        g.genesis_cache.empty()
            ? ""
            : (std::filesystem::path(s.file).parent_path() / g.genesis_cache).string();
    specimen = make_bonded_specimen(
        g, w.materials[static_cast<std::size_t>(mat)],
        [&](double ra, double rb) { return factory.make(ra, rb); }, seed, threads, cache);
  } catch (const ScenarioError&) {
    throw;
  } catch (const StopRequested&) {
    throw;  // Ctrl-C, not a fault of the scenario
  } catch (const std::exception& e) {
    throw ScenarioError(
        {{g.where, "generate", std::string("specimen genesis failed: ") + e.what()}});
  }
  const auto concrete = concrete_layout(s, g, specimen, seed);
  const int agg_mat = aggregate_material(g, w);
  if (g.material_density) {
    w.materials[static_cast<std::size_t>(mat)].density =
        (1.0 + specimen.porosity) * *g.material_density;
    if (agg_mat != mat)
      w.materials[static_cast<std::size_t>(agg_mat)].density *= 1.0 + specimen.porosity;
  }
  std::vector<std::uint32_t> ids(specimen.centres.size(), UINT32_MAX);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (concrete && concrete->concrete.voids.is_deleted[i]) continue;
    const int m = concrete && concrete->concrete.fit.labels.label[i] >= 0 ? agg_mat : mat;
    ids[i] = w.particles.add({specimen.radii[i], specimen.centres[i], Vec3::Zero(), Vec3::Zero(), m,
                              false, w.materials[static_cast<std::size_t>(m)].density});
  }
  const auto& b = specimen.bonds;
  if (!w.bonds.empty() && w.bonds.model != b.model)
    throw ScenarioError({{g.where, "generate.bond",
                          "the specimen's bonds and the scenario's other bonds have "
                          "different models; expected one bond model per scenario"}});
  std::optional<BondFactory> aggregate_bonds, interface_bonds;
  if (concrete) {
    const auto& a = *g.aggregates;
    const int at = bond_type_index(s, a.bond);
    aggregate_bonds.emplace(s.bond_types[static_cast<std::size_t>(at)], at, s.run.seed);
    if (!a.interface_bond.empty()) {
      const int it = bond_type_index(s, a.interface_bond);
      interface_bonds.emplace(s.bond_types[static_cast<std::size_t>(it)], it, s.run.seed);
    }
  }
  w.bonds.reserve(w.bonds.size() + b.size());
  for (std::size_t k = 0; k < b.size(); ++k) {
    const std::uint32_t ia = b.id_a[k], ib = b.id_b[k];
    BondFactory* retype = nullptr;  // null: the bond keeps its mortar properties
    if (concrete) {
      const auto& c = concrete->concrete;
      if (!c.bond_keep[k]) continue;
      if (c.itz.zone[k] == genesis::BondZone::kAggregate) retype = &*aggregate_bonds;
      if (c.itz.zone[k] == genesis::BondZone::kInterface && interface_bonds)
        retype = &*interface_bonds;
    }
    const world::BondParams p =
        retype ? retype->make(specimen.radii[ia], specimen.radii[ib]) : world::BondParams{};
    w.bonds.add_copy(b, k, ids[ia], ids[ib], specimen.centres[ib] - specimen.centres[ia],
                     retype ? &p : nullptr);
  }
  auto report = specimen_report(
      specimen, w.materials[static_cast<std::size_t>(mat)].density, w.bonds.size(),
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  if (concrete)
    report.values.insert(report.values.end(), concrete->report.begin(), concrete->report.end());
  reports.push_back(std::move(report));
}

// What `check` can test of a specimen without making it: its bond type makes a valid bond
// between the smallest and between the largest balls (eq. 6.9 holds for both).
static void check_bonded_specimen(const io::Scenario& s, const io::BondedSpecimenGenerator& g) {
  std::vector<std::string> types{g.bond};
  if (g.aggregates) {
    types.push_back(g.aggregates->bond);
    if (!g.aggregates->interface_bond.empty()) types.push_back(g.aggregates->interface_bond);
  }
  for (const auto& name : types) {
    const int type = bond_type_index(s, name);
    BondFactory factory(s.bond_types[static_cast<std::size_t>(type)], type, s.run.seed);
    (void)factory.make(g.min_radius, g.min_radius);
    (void)factory.make(g.radius_ratio * g.min_radius, g.radius_ratio * g.min_radius);
  }
}

namespace {

// The [[interaction]] overrides, by material index (< 0: the mixing rule).
void add_interactions(const io::Scenario& s, world::World& w) {
  for (const auto& ic : s.interactions) {
    world::InteractionOverride o;
    o.material_a = w.material_index(ic.material_a);
    o.material_b = w.material_index(ic.material_b);
    o.friction = ic.friction.value_or(-1);
    o.restitution = ic.restitution.value_or(-1);
    o.kn = ic.kn.value_or(-1);
    o.ks = ic.ks.value_or(-1);
    o.rolling_friction = ic.rolling_friction.value_or(-1);
    o.rolling_damping = ic.rolling_damping.value_or(-1);
    w.overrides.push_back(o);
  }
}

}  // namespace

BuiltWorld build_world(const io::Scenario& s, int threads_override, bool run_genesis) {
  BuiltWorld out;
  world::World& w = out.world;
  for (const auto& m : s.materials) w.materials.push_back(to_material(m));
  add_interactions(s, w);
  {
    // Before anything is allocated: a lattice of 300^3 would otherwise end in bad_alloc.
    std::vector<ScenarioIssue> memory;
    check_memory(s, memory);
    if (!memory.empty()) throw ScenarioError(memory);
  }
  std::size_t total = s.particles.size();
  for (const auto& g : s.generators)
    if (const auto* l = std::get_if<io::LatticeGenerator>(&g))
      total += static_cast<std::size_t>(l->count[0]) * l->count[1] * l->count[2];
  w.particles.reserve(total);
  for (const auto& p : s.particles) {
    const int mat = w.material_index(p.material);
    w.particles.add({p.radius, p.position, p.velocity, p.angular_velocity, mat, p.fixed,
                     w.materials[static_cast<std::size_t>(mat)].density});
  }
  std::vector<ScenarioIssue> issues;
  const int threads = resolve_threads(threads_override > 0 ? threads_override : s.run.threads);
  for (std::size_t k = 0; k < s.generators.size(); ++k) {
    if (const auto* l = std::get_if<io::LatticeGenerator>(&s.generators[k]))
      add_lattice(w, *l, s.run.seed, static_cast<int>(k));
    else if (const auto* b = std::get_if<io::BondedSpecimenGenerator>(&s.generators[k])) {
      if (run_genesis)
        add_bonded_specimen(w, s, *b, static_cast<int>(k), threads, out.specimens);
      else
        check_bonded_specimen(s, *b);
    } else if (const auto* h = std::get_if<io::HcpClusterGenerator>(&s.generators[k]))
      add_hcp_cluster(w, s, *h, static_cast<int>(k));
    else if (const auto* f = std::get_if<io::RandomFillGenerator>(&s.generators[k])) {
      if (auto issue = add_random_fill(w, *f, s.run.seed, static_cast<int>(k)))
        issues.push_back(*issue);
    } else
      add_xyzr_file(w, std::get<io::XyzrFileGenerator>(s.generators[k]));
  }
  add_explicit_bonds(w, s);
  double cylinder_area = 0;
  for (const auto& wc : s.walls)
    if (wc.shape == world::WallShape::kCylinder)
      cylinder_area = std::numbers::pi * wc.radius * wc.radius;
  for (const auto& wc : s.walls) {
    world::Wall wall;
    wall.name = wc.name;
    wall.shape = wc.shape;
    wall.point = wall.start_point = wc.point;
    wall.normal = wc.normal.normalized();
    wall.radius = wc.radius;
    wall.height = wc.height;
    wall.material = w.material_index(wc.material);
    wall.velocity = wc.velocity;
    if (wc.servo) {
      world::WallServo servo;
      servo.gain = wc.servo->gain;
      servo.max_velocity = wc.servo->max_velocity;
      servo.target_force = wc.servo->target_force.value_or(0.0);
      // The loaded area, known for every servo so that a later stage may switch a force
      // servo to a stress target.
      if (wc.servo->area)
        wall.servo_area = *wc.servo->area;
      else if (wc.shape == world::WallShape::kDisk)
        wall.servo_area = std::numbers::pi * wc.radius * wc.radius;
      else if (cylinder_area > 0)
        wall.servo_area = cylinder_area;
      const bool stress_later =
          std::any_of(s.stages.begin(), s.stages.end(), [&](const io::StageConfig& st) {
            return std::any_of(st.set.begin(), st.set.end(), [&](const io::SetAction& a) {
              return a.key == "wall." + wc.name + ".servo.target_stress";
            });
          });
      if ((wc.servo->target_stress || stress_later) && wall.servo_area <= 0)
        issues.push_back({wc.where, "wall." + wc.name + ".servo",
                          "a stress target on a plane needs `area` (there is no cylinder cell to "
                          "take it from)"});
      if (wc.servo->target_stress) wall.servo_target_stress = wc.servo->target_stress;
      wall.servo = servo;
    }
    w.walls.push_back(wall);
  }
  protocol_for(s).add_walls(s, w, issues);
  check_generated_inside_cylinders(s, w, issues);
  check_walls_clear_of_particles(s, w, issues);
  if (!issues.empty()) throw ScenarioError(issues);
  w.gravity = s.run.gravity;

  auto& o = out.options;
  o.dt = s.run.dt.value_or(0.0);
  o.dt_safety = s.run.dt_safety;
  o.threads = resolve_threads(threads_override > 0 ? threads_override : s.run.threads);
  o.density_scaling = s.run.density_scaling;
  o.exact_dissipation = s.run.exact_dissipation;
  o.max_overlap_ratio = s.run.max_overlap_ratio;
  return out;
}

}  // namespace fragdem::lab
