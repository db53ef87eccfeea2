#include "fragdem/lab/bonded_specimen.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "fragdem/core/run_pulse.hpp"
#include "fragdem/core/stop_request.hpp"
#include "fragdem/engine/contact_snapshot.hpp"
#include "fragdem/engine/engine.hpp"
#include "fragdem/genesis/touching_pairs.hpp"
#include "fragdem/lab/compaction_cache.hpp"

namespace fragdem::lab {

namespace {

constexpr double kGenesisDamping = 0.7;  // local damping of compaction and relaxation
constexpr long long kMaxRelaxSteps = 200000;
constexpr int kCheckEvery = 20;

// Half extents of the box the specimen is cut from.  Across the axis: the specimen plus two of
// the largest diameters on every side, so that the curved surface is cut away from the layer
// the walls ordered.  Along the axis: the specimen's length, so that its two end faces are
// the faces the walls compacted, flat as a sawn and ground specimen's: a cylinder cut out of
// the packing has ends rough by a ball radius, the platens first touch the few balls that
// stand out, and the first runs (30 x 60 mm, R_min 1 mm) measured a modulus of 1.5-1.7 GPa,
// the compliance of those few end contacts, for a mortar of E = 36.8 GPa.
Vec3 box_half_extent(const io::BondedSpecimenGenerator& g) {
  const double margin = 2.0 * 2.0 * g.radius_ratio * g.min_radius;
  // A specimen less than four diameters long is cut from a longer box (the compaction needs a
  // box several balls wide), and its ends are then rough.
  const double r = 0.5 * g.diameter + margin;
  const double h = 0.5 * g.length < margin ? 0.5 * g.length + margin : 0.5 * g.length;
  if (g.shape != io::SpecimenShape::kDisc) return Vec3(r, r, h);
  // A flattened disc's flats are faces the walls compacted too, for the same reason: flats cut
  // out of the packing are rough by a ball radius, and the platen bears on the one or two
  // balls that stand out (the first flats were cut so; a 20 deg flat on the 40 mm disc of 1 mm
  // balls gave 0.50 MPa, a lower BTS than no flat).
  return Vec3(r, h, g.flat_angle > 0 ? flat_distance(g) : r);
}

// The specimen's volume: that of the region of its ball centres (each ball counted whole when
// its centre is in, so that the balls' volume over it is the solid fraction).  A disc's flats
// cut two circular segments off the circle of centres where the flat's plane lies inside it.
double specimen_volume(const io::BondedSpecimenGenerator& g) {
  const double r = 0.5 * g.diameter;
  const double plane = g.flat_angle > 0 ? flat_distance(g) : r;
  double flats = 0;
  if (g.shape == io::SpecimenShape::kDisc && plane < r) {
    const double a = std::acos(plane / r);  // half-angle of the segment
    flats = 2.0 * r * r * (a - std::sin(a) * std::cos(a));
  }
  return (std::numbers::pi * r * r - flats) * g.length;
}

// Mean stress tensor of the assembly from the contact forces of the step just taken
// (compression positive): sum over particles of sum_c (x_c - x_p) (x) f_c, over -V.
Mat3 assembly_stress(const engine::Engine& e, double volume) {
  const auto contacts = engine::gather_particle_contacts(e);
  const auto& p = e.world().particles;
  Mat3 s = Mat3::Zero();
  for (std::size_t i = 0; i < p.size(); ++i)
    for (const auto& c : contacts.of(i)) s -= (c.point - p.x[i]) * c.force.transpose();
  s = 0.5 * (s + s.transpose());
  return s / volume;
}

}  // namespace

double flat_distance(const io::BondedSpecimenGenerator& g) {
  const double mean_radius = 0.5 * (1.0 + g.radius_ratio) * g.min_radius;
  return 0.5 * g.diameter * std::cos(0.5 * g.flat_angle) + mean_radius;
}

bool inside_specimen(const io::BondedSpecimenGenerator& g, const Vec3& d) {
  const double r = 0.5 * g.diameter, h = 0.5 * g.length;
  // A flattened disc ends at its flats' planes along the load.
  if (g.shape == io::SpecimenShape::kDisc)
    return d.x() * d.x() + d.z() * d.z() <= r * r && std::abs(d.y()) <= h &&
           (g.flat_angle <= 0 || std::abs(d.z()) <= flat_distance(g));
  return d.x() * d.x() + d.y() * d.y() <= r * r && std::abs(d.z()) <= h;
}

double surface_distance(const io::BondedSpecimenGenerator& g, const Vec3& d) {
  const double r = 0.5 * g.diameter, h = 0.5 * g.length;
  if (g.shape == io::SpecimenShape::kDisc) {
    const double round_and_ends = std::min(r - std::hypot(d.x(), d.z()), h - std::abs(d.y()));
    return g.flat_angle > 0 ? std::min(round_and_ends, flat_distance(g) - std::abs(d.z()))
                            : round_and_ends;
  }
  return std::min(r - std::hypot(d.x(), d.y()), h - std::abs(d.z()));
}

BondedSpecimen make_bonded_specimen(
    const io::BondedSpecimenGenerator& g, const world::Material& material,
    const std::function<world::BondParams(double, double)>& make_bond, std::uint64_t seed,
    int threads, const std::string& cache_dir) {
  BondedSpecimen out;
  // 1. Compaction (P&C steps 1-3).
  CompactionSpec spec;
  const Vec3 half = box_half_extent(g);
  spec.box_lo = -half;
  spec.box_hi = half;
  spec.r_min = g.min_radius;
  spec.radius_ratio = g.radius_ratio;
  spec.porosity = g.porosity;
  spec.target_stress = g.genesis_stress;
  spec.material = material;
  spec.seed = seed;
  spec.threads = g.genesis_threads > 0 ? g.genesis_threads : threads;
  spec.local_damping = kGenesisDamping;
  {
    std::optional<CompactionLock> lock;  // a run of the same box that started first compacts it
    if (!cache_dir.empty()) lock.emplace(cache_dir, spec);
    auto cached = cache_dir.empty() ? std::nullopt : load_compaction(cache_dir, spec);
    out.compaction_cached = cached.has_value();
    out.compaction = cached ? std::move(*cached) : compacted_assembly(spec);
    if (!cache_dir.empty() && !cached) store_compaction(cache_dir, spec, out.compaction);
  }
  const auto& c = out.compaction;

  // 2. Bonds on every contact (P&C step 4).
  world::World w;
  world::Material m = material;
  m.local_damping = kGenesisDamping;
  w.materials.push_back(m);
  for (std::size_t i = 0; i < c.centres.size(); ++i)
    w.particles.add({c.radii[i], c.centres[i], Vec3::Zero(), Vec3::Zero(), 0, false, m.density});
  for (const auto& [i, j] : genesis::touching_pairs(c.centres, c.radii, g.bond_gap))
    w.bonds.add(i, j, make_bond(c.radii[i], c.radii[j]), c.centres[j] - c.centres[i]);
  out.box_bonds = w.bonds.size();

  // 3. Walls removed: the bonded box relaxes (P&C step 5).
  engine::EngineOptions opt;
  opt.threads = threads;
  engine::Engine e(w, opt);
  e.initialise();
  double first_ratio = 0;
  for (;;) {
    throw_if_stop_requested("the relaxation of the bonded box");
    const bool check = out.relax_steps % kCheckEvery == 0;
    if (check) e.request_contact_forces();
    e.step(check);
    ++out.relax_steps;
    if (check) {
      out.relax_ratio = e.diagnostics().unbalanced_force_ratio();
      if (out.relax_ratio < g.relax_ratio || out.relax_steps >= kMaxRelaxSteps) break;
      // Progress: the ratio on a log scale from its first value to the target.
      if (first_ratio <= 0) first_ratio = out.relax_ratio;
      const double span = std::log(first_ratio / g.relax_ratio);
      pulse(
          "genesis: relaxation of the bonded box",
          span > 0 ? std::clamp(std::log(first_ratio / out.relax_ratio) / span, 0.0, 0.999) : -1.0,
          out.relax_steps);
    }
  }
  const Vec3 box = c.box_hi - c.box_lo;
  out.locked_in_stress = assembly_stress(e, box.x() * box.y() * box.z());
  out.locked_in_mean = out.locked_in_stress.trace() / 3.0;

  // 4. Cut: the balls whose centres lie inside, and the bonds between them, with their state.
  const auto& p = w.particles;
  std::vector<std::uint32_t> index(p.size(), UINT32_MAX);
  const Vec3 mid = 0.5 * (c.box_lo + c.box_hi);
  double solid = 0;
  for (std::uint32_t id = 0; id < p.next_id(); ++id) {
    const std::uint32_t s = p.slot_of(id);
    if (!inside_specimen(g, p.x[s] - mid)) continue;
    index[id] = static_cast<std::uint32_t>(out.centres.size());
    out.centres.push_back(p.x[s] - mid + g.center);
    out.radii.push_back(p.radius[s]);
    solid += 4.0 / 3.0 * std::numbers::pi * std::pow(p.radius[s], 3);
  }
  out.porosity = 1.0 - solid / specimen_volume(g);
  const auto& b = w.bonds;
  for (std::size_t k = 0; k < b.size(); ++k) {
    const std::uint32_t ia = index[b.id_a[k]], ib = index[b.id_b[k]];
    if (ia == UINT32_MAX || ib == UINT32_MAX) continue;
    // The relaxed state travels with the bond (the parallel model's rest length stays the
    // distance at bonding, so its force is unchanged).
    out.bonds.add_copy(b, k, ia, ib, out.centres[ib] - out.centres[ia]);
  }
  return out;
}

SpecimenReport specimen_report(const BondedSpecimen& s, double density, std::size_t bonds,
                               double wall_seconds) {
  const auto& c = s.compaction;
  SpecimenReport r;
  auto add = [&](const std::string& name, double v) { r.values.emplace_back(name, v); };
  add("particles", static_cast<double>(s.centres.size()));
  add("bonds", static_cast<double>(bonds));
  add("porosity", s.porosity);
  add("density", density);
  add("genesis_particles", static_cast<double>(c.placed));
  add("genesis_mean_stress", c.mean_stress);
  const char* faces[6] = {"x_lo", "x_hi", "y_lo", "y_hi", "z_lo", "z_hi"};
  for (int k = 0; k < 6; ++k)
    add(std::string("genesis_wall_stress_") + faces[k], c.wall_stress[static_cast<std::size_t>(k)]);
  add("genesis_porosity", c.porosity);
  add("genesis_coordination", c.coordination);
  add("genesis_floaters", static_cast<double>(c.floaters));
  add("genesis_removed_floaters", static_cast<double>(c.removed_floaters));
  add("genesis_radius_min", c.r_min);
  add("genesis_radius_max", c.r_max);
  add("genesis_steps", static_cast<double>(c.steps));
  add("genesis_converged", c.converged ? 1.0 : 0.0);
  add("genesis_cached", s.compaction_cached ? 1.0 : 0.0);
  add("box_bonds", static_cast<double>(s.box_bonds));
  add("relax_steps", static_cast<double>(s.relax_steps));
  add("relax_unbalanced_ratio", s.relax_ratio);
  add("locked_in_mean_stress", s.locked_in_mean);
  add("locked_in_stress_xx", s.locked_in_stress(0, 0));
  add("locked_in_stress_yy", s.locked_in_stress(1, 1));
  add("locked_in_stress_zz", s.locked_in_stress(2, 2));
  add("wall_seconds", wall_seconds);
  return r;
}

}  // namespace fragdem::lab
