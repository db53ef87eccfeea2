#include "fragdem/lab/compacted_assembly.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <string>

#include "fragdem/contact/pair_table.hpp"
#include "fragdem/core/error.hpp"
#include "fragdem/core/random.hpp"
#include "fragdem/core/run_pulse.hpp"
#include "fragdem/core/stop_request.hpp"
#include "fragdem/engine/engine.hpp"
#include "fragdem/genesis/random_fill.hpp"
#include "fragdem/genesis/touching_pairs.hpp"

namespace fragdem::lab {

namespace {

constexpr int kWalls = 6;  // x_lo, x_hi, y_lo, y_hi, z_lo, z_hi
// Random sequential addition places 30 % solid in a few draws per sphere (it jams near 38 %).
constexpr double kPlacementSolid = 0.30;
// While the spheres are loose (mean wall stress under kLooseStress sigma0) they grow by
// kGrowthPerChunk every kChunk steps: 1e-4 R per step, slow enough for damped frictionless
// spheres to get out of each other's way (a new overlap of 2e-4 R per step relaxes within a
// few steps), fast enough to go from 30 % to ~63 % solid (x 1.28 on the radii) in ~2,500 steps.
constexpr long long kChunk = 20;
constexpr double kGrowthPerChunk = 2e-3;
constexpr double kLooseStress = 0.1;
// Then one radius change per cycle of a few times the time a wave needs to cross the box
// (about 5 steps per particle diameter at dt = 0.2 sqrt(m / k), engine/time_step.hpp), so that
// the stress measured at the end of a cycle is close to the static one.
constexpr double kCrossingsPerCycle = 2.0;
constexpr double kStepsPerDiameter = 5.0;
// The change is a fraction g of the affine prediction, at most kMaxOverlapChange times the
// overlap that sigma0 needs (an overshoot that unjams the packing costs more than a slow
// approach).  Near jamming the assembly relaxes most of the affine stress increase away (the
// frictionless packing rearranges), so g adapts as in resilient back-propagation: x kGainUp
// while the error keeps its sign, x kGainDown when it flips, within [kGainMin, kGainMax].
constexpr double kMaxOverlapChange = 0.5;
constexpr double kGainStart = 0.7;
constexpr double kGainUp = 1.5;
constexpr double kGainDown = 0.5;
constexpr double kGainMin = 0.05;
constexpr double kGainMax = 30.0;
// Radius scaling hands over to the servo when the mean wall stress was within this fraction
// of sigma0 at two consecutive cycles.
constexpr double kCoarseTolerance = 0.05;
// Wall servo (v = G (F_target - F), world/wall.hpp): G = kServoFraction / (K_qs T dt) moves
// the wall, over one cycle of T steps, by the distance that corrects the force quasi-statically,
// K_qs = B A / L the wall's quasi-static stiffness with B ~ M / 3 the bulk modulus of the
// assembly (M = d sigma / d eps, the affine modulus above; near jamming the shear modulus
// vanishes and the constrained modulus is about B).  A gain based on the wall's own contacts
// (PFC's G = alpha / (k_n N_c dt)) ignores that the force needs a wave trip to respond, and
// rings in a box more than a few particles wide.
constexpr double kServoFraction = 0.5;
// Unbalanced-force ratio required while floaters remain: a sphere with one or two contacts is
// never balanced, so with a few % of them the ratio cannot fall much below a few %.
constexpr double kFloaterUnbalanced = 0.05;
// Settling under the servo: the final settle averages the wall stresses over this many cycles,
// and any settle gives up after kMaxSettleCycles.
constexpr int kSettleWindow = 3;
constexpr int kMaxSettleCycles = 40;
// Factor of each stiffening step from the soft to the true stiffness.
constexpr double kStiffenStep = 3.0;
// Floater cage search: obstacles whose surface is within this many (scaled) R_min.
constexpr double kFloaterReach = 1.0;
// A grown floater overlaps its cage by at least this many R_min: the mean overlap of stiff
// contacts (~1e-5 R) is below what the neighbours give way when it pushes them.
constexpr double kFloaterOverlap = 5e-4;
constexpr int kGrowRounds = 6;
// Most rounds of floater removal, each but the last followed by one step (prune_floaters).
// The rounds stop at the first that finds no floater.
constexpr int kPruneRounds = 12;
// The rearrangement runs with the stiffness scaled down until sigma0 needs overlaps of about
// this fraction of the radius: spheres as stiff as the mortar's (sigma0 R / k ~ 1e-5) would
// need ~100 times more steps to rearrange into a jammed packing that is practically the same
// (the jammed structure does not depend on the stiffness while overlaps are small).  The
// true stiffness is then restored, the radii brought back to sigma0, and the servo and the
// floater stage run with it.
constexpr double kSoftOverlap = 2e-3;
// Largest overlap / R the stress may need with the given stiffness.
constexpr double kMaxOverlapEstimate = 0.02;
// Coordination and porosity for the overlap estimate (a dense frictionless packing).
constexpr double kEstimateCoordination = 6.0;
constexpr double kEstimateSolid = 0.63;

// <R^3> for R uniform by number on [a, b]: (b^4 - a^4) / (4 (b - a)).
double mean_cube(double a, double b) {
  if (b - a <= 1e-12 * b) return a * a * a;
  return (b * b * b * b - a * a * a * a) / (4.0 * (b - a));
}

std::size_t particle_count(const CompactionSpec& s) {
  const Vec3 e = s.box_hi - s.box_lo;
  const double v = e.x() * e.y() * e.z();
  const double vp = 4.0 / 3.0 * std::numbers::pi * mean_cube(s.r_min, s.radius_ratio * s.r_min);
  return static_cast<std::size_t>(std::llround((1.0 - s.porosity) * v / vp));
}

// Overlap / R that sigma0 needs: mean contact force F = 4 pi R^2 sigma0 / (Z (1 - n)) (from
// sigma = N_c F l / (3 V), l = 2R), turned into an overlap by the law of the material.
double overlap_estimate(const CompactionSpec& s) {
  const double r = 0.5 * (1.0 + s.radius_ratio) * s.r_min;
  const double f =
      4.0 * std::numbers::pi * r * r * s.target_stress / (kEstimateCoordination * kEstimateSolid);
  const contact::PairParams pp = contact::mix(s.material, s.material);
  // Linear: k = k0 + k_per_radius R* (contact/linear.hpp), R* = R / 2 for two equal spheres.
  if (s.material.law == world::LawKind::kLinear)
    return f / (pp.kn + pp.kn_per_radius * 0.5 * r) / r;
  // Hertz: F = 4/3 E* sqrt(R*) delta^1.5, R* = R / 2.
  return std::pow(f / (4.0 / 3.0 * pp.e_star * std::sqrt(0.5 * r)), 2.0 / 3.0) / r;
}

class Compactor {
 public:
  explicit Compactor(const CompactionSpec& s) : spec_(s) {}

  CompactedAssembly run();

 private:
  void place();
  void add_walls();
  void advance(long long n, bool record_last);
  [[nodiscard]] Vec3 box_lo() const;
  [[nodiscard]] Vec3 box_hi() const;
  [[nodiscard]] std::array<double, kWalls> wall_stress() const;
  [[nodiscard]] double mean_wall_stress() const;
  [[nodiscard]] double unbalanced() const {
    return engine_->diagnostics().unbalanced_force_ratio();
  }
  // From the contact forces of the last (recorded) step: d sigma_mean / d eps (file header)
  // and the summed secant stiffness of each wall's contacts.
  struct Stiffness {
    double affine_modulus = 0;          // [Pa]
    std::array<double, kWalls> wall{};  // [N/m]
    double mean_contact = 0;            // mean k_c [N/m]
  };
  [[nodiscard]] Stiffness stiffness() const;
  void scale_radii(double factor);
  // Material stiffness = the caller's times `factor` (every stiffness field, so that any law
  // scales: k_n, k_s, E, G).
  void set_stiffness(double factor);
  // Stage 2 with fixed walls, until the mean stress is within kCoarseTolerance; false: out of
  // steps.  `overlap_ratio`: delta / R that sigma0 needs with the present stiffness.
  bool radius_control(double overlap_ratio);
  [[nodiscard]] long long cycle_steps() const;
  void set_servos(const Stiffness& k);
  // Servo control until every wall is within stress_tolerance of sigma0 (mean of the last
  // `window` cycles) and the unbalanced-force ratio below unbalanced_limit; false: not met
  // within kMaxSettleCycles or the step budget.
  bool settle_under_servo(double unbalanced_limit, double stress_tolerance, int window = 1);
  // Floater rounds (grow, settle) at the present stiffness until at most max_floaters remain
  // or kGrowRounds were run; false: a settle missed its stop rule.
  bool floater_rounds(double unbalanced_limit, double stress_tolerance);
  std::size_t count_floaters(std::vector<int>* counts = nullptr);
  // Removes every sphere with fewer than 3 contacts, repeatedly, until none is left.
  void prune_floaters();
  void report(CompactionStage stage) const;
  // Contacts per slot (overlap > 0), wall contacts included; and the sphere-sphere count.
  std::vector<int> contact_counts(std::size_t* pairs, std::size_t* wall_contacts,
                                  double* mean_overlap) const;
  // Moves every floater to the centre of the largest sphere that fits in its cage and gives it
  // that radius plus `overlap` (within the size band).
  void grow_floaters(const std::vector<int>& counts, double overlap);

  const CompactionSpec& spec_;
  world::World world_;
  std::unique_ptr<engine::Engine> engine_;
  double scale_ = 1;  // uniform radius scale
  long long steps_ = 0, servo_steps_ = 0;
  int cycles_ = 0, floater_rounds_ = 0;
  std::size_t placed_ = 0, removed_ = 0;
  bool servo_on_ = false;
  std::size_t floaters_ = 0;
};

void Compactor::report(CompactionStage stage) const {
  // The run's progress line and heartbeat (core/run_pulse.hpp): the radius scaling by the
  // wall stress over its target, the floater rounds by their count; the servo settles end
  // when they converge, which no fraction foretells.
  switch (stage) {
    case CompactionStage::kRadiusScaling:
      pulse("genesis: compaction (radius scaling)",
            std::clamp(mean_wall_stress() / spec_.target_stress, 0.0, 1.0), steps_);
      break;
    case CompactionStage::kServo:
      pulse("genesis: compaction (servo)", -1, steps_);
      break;
    case CompactionStage::kFloaters:
      pulse("genesis: compaction (floaters)", static_cast<double>(floater_rounds_) / kGrowRounds,
            steps_);
      break;
  }
  if (!spec_.progress) return;
  CompactionProgress pr;
  pr.stage = stage;
  pr.steps = steps_;
  pr.mean_stress = mean_wall_stress();
  for (double v : wall_stress())
    pr.worst_wall_error =
        std::max(pr.worst_wall_error, std::abs(v - spec_.target_stress) / spec_.target_stress);
  pr.unbalanced_ratio = unbalanced();
  pr.radius_scale = scale_;
  pr.floaters = floaters_;
  spec_.progress(pr);
}

void Compactor::place() {
  const std::size_t n = particle_count(spec_);
  placed_ = n;
  // Radii by number, uniform on [R_min, ratio R_min], drawn before placement so that the set
  // does not depend on how the placement goes.
  auto rng = random_stream(spec_.seed, "compaction radii");
  std::vector<double> radius(n);
  for (double& r : radius) r = spec_.r_min * (1.0 + (spec_.radius_ratio - 1.0) * uniform01(rng));
  // Placed at the size that fills kPlacementSolid of the box; a slightly smaller size if RSA
  // fails to place every sphere (possible for a box only a few diameters wide).
  const Vec3 e = spec_.box_hi - spec_.box_lo;
  double solid = 0;
  for (double r : radius) solid += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  double shrink = std::cbrt(kPlacementSolid * e.x() * e.y() * e.z() / solid);
  genesis::FillBox region{spec_.box_lo, spec_.box_hi};
  genesis::FillOptions opt;
  opt.max_attempts = 2000;
  for (int attempt = 0;; ++attempt) {
    std::vector<double> d(n);
    for (std::size_t i = 0; i < n; ++i) d[i] = 2.0 * shrink * radius[i];
    const auto fill =
        genesis::random_fill(region, d, opt, mix_seed(spec_.seed ^ hash_name("compaction place")));
    if (fill.failed == 0) {
      const auto& m = world_.materials[0];
      world_.particles.reserve(n);
      for (std::size_t i = 0; i < n; ++i)
        world_.particles.add(
            {fill.radii[i], fill.centres[i], Vec3::Zero(), Vec3::Zero(), 0, false, m.density});
      scale_ = shrink;
      return;
    }
    if (attempt == 10)
      throw ScenarioError(
          {{SourcePosition{}, "compaction.box",
            fmt::format("{} spheres could not be placed in the box even at {:.2f} x their size; "
                        "expected a box many diameters wide",
                        n, shrink)}});
    shrink *= 0.95;
  }
}

void Compactor::add_walls() {
  const char* names[kWalls] = {"x_lo", "x_hi", "y_lo", "y_hi", "z_lo", "z_hi"};
  for (int k = 0; k < kWalls; ++k) {
    const int axis = k / 2;
    const bool hi = k % 2 == 1;
    world::Wall w;
    w.name = names[k];
    w.shape = world::WallShape::kPlane;
    w.point = hi ? spec_.box_hi : spec_.box_lo;
    w.start_point = w.point;
    w.normal = Vec3::Zero();
    w.normal[axis] = hi ? -1.0 : 1.0;  // towards the particles
    w.material = 0;
    world_.walls.push_back(w);
  }
}

void Compactor::advance(long long n, bool record_last) {
  for (long long k = 0; k < n; ++k) {
    throw_if_stop_requested("the compaction of the specimen's box");
    const bool last = k + 1 == n;
    if (last && record_last) engine_->request_contact_forces();
    engine_->step(last);
  }
  steps_ += n;
  if (servo_on_) servo_steps_ += n;
}

Vec3 Compactor::box_lo() const {
  return {world_.walls[0].point.x(), world_.walls[2].point.y(), world_.walls[4].point.z()};
}
Vec3 Compactor::box_hi() const {
  return {world_.walls[1].point.x(), world_.walls[3].point.y(), world_.walls[5].point.z()};
}

std::array<double, kWalls> Compactor::wall_stress() const {
  const Vec3 e = box_hi() - box_lo();
  std::array<double, kWalls> s{};
  for (int k = 0; k < kWalls; ++k) {
    const int axis = k / 2;
    const double area = e[(axis + 1) % 3] * e[(axis + 2) % 3];
    const auto& w = world_.walls[static_cast<std::size_t>(k)];
    s[static_cast<std::size_t>(k)] =
        -w.force.dot(w.normal) / area;  // particles push against the normal
  }
  return s;
}

double Compactor::mean_wall_stress() const {
  const auto s = wall_stress();
  double sum = 0;
  for (double v : s) sum += v;
  return sum / kWalls;
}

Compactor::Stiffness Compactor::stiffness() const {
  const auto& p = world_.particles;
  const auto& pl = engine_->neighbors().pairs;
  const auto& wl = engine_->neighbors().wall_pairs;
  const auto& pf = engine_->pair_force();
  const auto& wf = engine_->wall_force();
  Stiffness k;
  double sum = 0, ksum = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i + 1 < pl.offset.size(); ++i)
    for (std::uint32_t c = pl.offset[i]; c < pl.offset[i + 1]; ++c) {
      if (pf[c].squaredNorm() == 0) continue;
      const std::uint32_t j = pl.partner[c];
      const Vec3 d = p.x[j] - p.x[i];
      const double dist = d.norm();
      const double rsum = p.radius[i] + p.radius[j];
      const double overlap = rsum - dist;
      const double fn = pf[c].dot(d) / dist;  // on j, along i -> j: compression positive
      if (overlap <= 0 || fn <= 0) continue;
      const double kc = fn / overlap;
      sum += kc * rsum * dist;
      ksum += kc;
      ++count;
    }
  for (std::size_t c = 0; c < wl.size(); ++c) {
    if (wf[c].squaredNorm() == 0) continue;
    const std::uint32_t i = wl.particle[c];
    const auto& w = world_.walls[wl.wall[c]];
    const auto geo = w.probe(p.x[i], p.radius[i], 0.0);
    if (!geo || geo->overlap <= 0) continue;
    const double fn = wf[c].dot(geo->normal);
    if (fn <= 0) continue;
    const double kc = fn / geo->overlap;
    sum += kc * p.radius[i] * (p.radius[i] - 0.5 * geo->overlap);
    k.wall[wl.wall[c]] += kc;
    ksum += kc;
    ++count;
  }
  const Vec3 e = box_hi() - box_lo();
  k.affine_modulus = sum / (3.0 * e.x() * e.y() * e.z());
  k.mean_contact = count ? ksum / static_cast<double>(count) : 0.0;
  return k;
}

void Compactor::scale_radii(double factor) {
  const double density = world_.materials[0].density;
  engine_->change_particles([&](world::World& w) {
    auto& p = w.particles;
    for (std::size_t i = 0; i < p.size(); ++i) {
      p.radius[i] *= factor;
      p.set_mass_from_density(i, density);
    }
  });
  scale_ *= factor;
  ++cycles_;
}

void Compactor::set_stiffness(double factor) {
  auto& m = world_.materials[0];
  m.kn = spec_.material.kn * factor;
  m.ks = spec_.material.ks * factor;
  m.young = spec_.material.young * factor;
  m.shear_modulus = spec_.material.shear_modulus * factor;
  // initialise() mixes the pair table and sets the automatic step for the new stiffness.
  engine_->change_particles([](world::World&) {});
}

long long Compactor::cycle_steps() const {
  const Vec3 e = box_hi() - box_lo();
  const double d_mean = (1.0 + spec_.radius_ratio) * spec_.r_min * scale_;
  const double steps = kCrossingsPerCycle * kStepsPerDiameter * e.maxCoeff() / d_mean;
  return std::max(kChunk, static_cast<long long>(std::ceil(steps)));
}

bool Compactor::radius_control(double overlap_ratio) {
  const double s0 = spec_.target_stress;
  const double max_change = kMaxOverlapChange * overlap_ratio;
  double gain = kGainStart;
  int last_sign = 0, within = 0;
  bool loose = mean_wall_stress() < kLooseStress * s0;
  while (steps_ < spec_.max_steps) {
    advance(loose ? kChunk : cycle_steps(), true);
    report(CompactionStage::kRadiusScaling);
    const double sigma = mean_wall_stress();
    loose = sigma < kLooseStress * s0;
    if (loose) {
      scale_radii(1.0 + kGrowthPerChunk);
      continue;
    }
    if (std::abs(sigma - s0) < kCoarseTolerance * s0) {
      if (++within >= 2) return true;
      continue;
    }
    within = 0;
    const double modulus = stiffness().affine_modulus;
    const int sign = sigma < s0 ? 1 : -1;
    if (last_sign != 0)
      gain = std::clamp(gain * (sign == last_sign ? kGainUp : kGainDown), kGainMin, kGainMax);
    last_sign = sign;
    double eps = modulus > 0 ? gain * (s0 - sigma) / modulus : max_change;
    eps = std::clamp(eps, -max_change, max_change);
    scale_radii(1.0 + eps);
  }
  return false;
}

void Compactor::set_servos(const Stiffness& k) {
  const Vec3 e = box_hi() - box_lo();
  const double dt = engine_->dt();
  const double bulk = k.affine_modulus / 3.0;
  const double cycle = static_cast<double>(cycle_steps());
  for (int c = 0; c < kWalls; ++c) {
    auto& w = world_.walls[static_cast<std::size_t>(c)];
    const int axis = c / 2;
    const double area = e[(axis + 1) % 3] * e[(axis + 2) % 3];
    const double k_qs = bulk * area / e[axis];
    world::WallServo servo;
    servo.gain = k_qs > 0 ? kServoFraction / (k_qs * cycle * dt) : 0.0;
    // A wall never outruns the spheres: at most 1e-3 R per step.
    servo.max_velocity = 1e-3 * spec_.r_min * scale_ / dt;
    w.servo = servo;
    w.servo_active = true;
    w.servo_area = area;
    w.servo_target_stress = spec_.target_stress;
  }
}

bool Compactor::settle_under_servo(double unbalanced_limit, double stress_tolerance, int window) {
  servo_on_ = true;
  advance(1, true);
  // The wall stresses of a marginal frictionless packing wander by 1-3 % from one cycle to the
  // next under the servo, so the final settle tests their mean over the last `window` cycles
  // (the coarse ones, at 5 %, test the last cycle: a window costs each of them cycles); and a
  // settle that has not met its rule after kMaxSettleCycles gives up (the caller reports it as
  // not converged) instead of running to the step budget.
  window = std::clamp(window, 1, kSettleWindow);
  std::array<std::array<double, kWalls>, kSettleWindow> recent{};
  for (int cycle = 0; steps_ < spec_.max_steps && cycle < kMaxSettleCycles; ++cycle) {
    set_servos(stiffness());  // areas and gains follow the walls and the contacts
    advance(cycle_steps(), true);
    report(floater_rounds_ > 0 ? CompactionStage::kFloaters : CompactionStage::kServo);
    recent[static_cast<std::size_t>(cycle % window)] = wall_stress();
    if (cycle + 1 < window) continue;
    bool ok = unbalanced() < unbalanced_limit;
    for (int k = 0; k < kWalls; ++k) {
      double mean = 0;
      for (int c = 0; c < window; ++c)
        mean += recent[static_cast<std::size_t>(c)][static_cast<std::size_t>(k)] / window;
      ok = ok && std::abs(mean - spec_.target_stress) < stress_tolerance * spec_.target_stress;
    }
    if (ok) return true;
  }
  return false;
}

std::vector<int> Compactor::contact_counts(std::size_t* pairs, std::size_t* wall_contacts,
                                           double* mean_overlap) const {
  const auto& p = world_.particles;
  std::vector<int> count(p.size(), 0);
  const auto touching = genesis::touching_pairs(p.x, p.radius, 0.0);
  std::size_t np = 0, nw = 0;
  double overlap_sum = 0;
  for (const auto& [i, j] : touching) {
    const double overlap = p.radius[i] + p.radius[j] - (p.x[i] - p.x[j]).norm();
    if (overlap <= 0) continue;  // exactly touching carries no force
    ++count[i];
    ++count[j];
    ++np;
    overlap_sum += overlap;
  }
  for (std::size_t i = 0; i < p.size(); ++i)
    for (const auto& w : world_.walls) {
      const auto geo = w.probe(p.x[i], p.radius[i], 0.0);
      if (geo && geo->overlap > 0) {
        ++count[i];
        ++nw;
      }
    }
  if (pairs) *pairs = np;
  if (wall_contacts) *wall_contacts = nw;
  if (mean_overlap) *mean_overlap = np ? overlap_sum / static_cast<double>(np) : 0.0;
  return count;
}

void Compactor::grow_floaters(const std::vector<int>& counts, double overlap) {
  const auto& p = world_.particles;
  const double r_lo = spec_.r_min * scale_;
  const double r_cap = spec_.radius_ratio * r_lo;
  const double reach = kFloaterReach * r_lo;
  // Candidate obstacles of each floater: spheres whose surface is within `reach` of it.
  std::vector<std::vector<std::uint32_t>> near(p.size());
  for (const auto& [i, j] : genesis::touching_pairs(p.x, p.radius, reach)) {
    if (counts[i] < 3) near[i].push_back(j);
    if (counts[j] < 3) near[j].push_back(i);
  }
  // Working copies: floaters are placed one after another, each seeing the ones before it.
  std::vector<Vec3> x = p.x;
  std::vector<double> r = p.radius;
  std::vector<std::uint8_t> remove(p.size(), 0);
  std::size_t removed = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (counts[i] >= 3) continue;
    if (p.radius[i] >= r_cap * (1.0 - 1e-12)) {
      remove[i] = 1;  // already at the top of the size band and still floating
      ++removed;
      continue;
    }
    // Surface distance s_j(c) from a centre c to obstacle j (sphere or wall), and the centre of
    // the largest sphere that fits among them: c* = argmax_c min_j s_j(c), by ascent on a soft
    // minimum (weights exp(-(s_j - min) / tau)) with an adaptive step.
    const auto& cand = near[i];
    auto distances = [&](const Vec3& c, Vec3* grad, double tau) {
      double m = std::numeric_limits<double>::max();
      thread_local std::vector<std::pair<double, Vec3>> sj;
      sj.clear();
      for (std::uint32_t j : cand) {
        if (remove[j]) continue;
        const Vec3 d = c - x[j];
        const double dist = d.norm();
        sj.emplace_back(dist - r[j], dist > 0 ? Vec3(d / dist) : Vec3(Vec3::UnitX()));
      }
      for (const auto& w : world_.walls) sj.emplace_back((c - w.point).dot(w.normal), w.normal);
      for (const auto& e : sj) m = std::min(m, e.first);
      if (grad) {
        Vec3 g = Vec3::Zero();
        double wsum = 0;
        for (const auto& e : sj) {
          const double w = std::exp(-(e.first - m) / tau);
          g += w * e.second;
          wsum += w;
        }
        *grad = wsum > 0 ? Vec3(g / wsum) : Vec3(Vec3::Zero());
      }
      return m;
    };
    Vec3 c = x[i];
    double tau = 0.05 * r_lo, step = 0.1 * r_lo;
    double best = distances(c, nullptr, tau);
    for (int it = 0; it < 400 && step > 1e-7 * r_lo; ++it) {
      Vec3 g;
      distances(c, &g, tau);
      if (g.norm() < 1e-9) break;
      Vec3 trial = c + step * g;
      // Within half the search reach of where it was, so that every obstacle it can meet is
      // a candidate (any other one is at least R_i + reach / 2 away from such a centre).
      const Vec3 shift = trial - x[i];
      if (shift.norm() > 0.5 * reach) trial = x[i] + shift * (0.5 * reach / shift.norm());
      const double m = distances(trial, nullptr, tau);
      if (m > best) {
        c = trial;
        best = m;
        step *= 1.2;
      } else {
        step *= 0.5;
        tau = std::max(0.7 * tau, 1e-6 * r_lo);
      }
    }
    // The sphere that fills its cage, overlapping each neighbour of the cage by about the mean
    // overlap, so that it carries a typical force in every direction of the cage (at the
    // maximin centre the active obstacles surround it).  Within the size band.
    x[i] = c;
    best = std::min(best, p.radius[i] + 0.5 * reach);
    r[i] = std::clamp(best + overlap, r_lo, r_cap);
  }
  const double density = world_.materials[0].density;
  engine_->change_particles([&](world::World& w) {
    auto& q = w.particles;
    for (std::size_t i = 0; i < q.size(); ++i)
      if (counts[i] < 3 && !remove[i]) {
        q.x[i] = x[i];
        q.v[i].setZero();
        q.w[i].setZero();
        q.radius[i] = r[i];
        q.set_mass_from_density(i, density);
      }
    if (removed > 0) q.remove(remove);
  });
  removed_ += removed;
  ++floater_rounds_;
}

std::size_t Compactor::count_floaters(std::vector<int>* counts) {
  const auto c = contact_counts(nullptr, nullptr, nullptr);
  floaters_ =
      static_cast<std::size_t>(std::count_if(c.begin(), c.end(), [](int v) { return v < 3; }));
  if (counts) *counts = c;
  return floaters_;
}

void Compactor::prune_floaters() {
  // The 3-core of the present contact graph, then one step, so that the wall stresses and the
  // unbalanced force are those of the pruned assembly.  A sphere that this step moves off a
  // contact is caught by the next round.  A large box does not get to a round without one (the
  // round full-size disc's box of ~1.5e5 balls still lost 8 to the step after the 12th), so
  // the last round is not followed by a step and leaves no floater.
  for (int round = 0; round < kPruneRounds; ++round) {
    std::size_t n_round = 0;
    engine_->change_particles([&](world::World& w) {  // w is world_, which contact_counts reads
      for (;;) {
        const auto counts = contact_counts(nullptr, nullptr, nullptr);
        std::vector<std::uint8_t> remove(counts.size(), 0);
        std::size_t n = 0;
        for (std::size_t i = 0; i < counts.size(); ++i)
          if (counts[i] < 3) {
            remove[i] = 1;
            ++n;
          }
        if (n == 0) break;
        w.particles.remove(remove);
        n_round += n;
      }
    });
    if (n_round == 0) break;
    removed_ += n_round;
    // No step after the last round: what it removed leaves the 3-core (change_particles has
    // evaluated the forces of the pruned assembly), and a step would move a few more spheres
    // off their contacts.
    if (round + 1 < kPruneRounds) advance(1, true);
  }
}

bool Compactor::floater_rounds(double unbalanced_limit, double stress_tolerance) {
  bool ok = true;
  while (floater_rounds_ < kGrowRounds) {
    double mean_overlap = 0;
    const auto counts = contact_counts(nullptr, nullptr, &mean_overlap);
    floaters_ = static_cast<std::size_t>(
        std::count_if(counts.begin(), counts.end(), [](int v) { return v < 3; }));
    if (floaters_ <= spec_.max_floaters) break;
    grow_floaters(counts, std::max(mean_overlap, kFloaterOverlap * spec_.r_min * scale_));
    ok = settle_under_servo(unbalanced_limit, stress_tolerance) && ok;
    if (steps_ >= spec_.max_steps) break;
  }
  return ok;
}

CompactedAssembly Compactor::run() {
  world::Material m = spec_.material;
  m.friction = 0.0;  // P&C: frictionless genesis, so that the assembly packs densely
  m.local_damping = spec_.local_damping;
  world_.materials = {m};
  place();
  add_walls();
  engine::EngineOptions opt;
  opt.threads = spec_.threads;
  engine_ = std::make_unique<engine::Engine>(world_, opt);
  engine_->initialise();

  // Stage 2: uniform radius scaling, walls fixed, with the soft stiffness; then the servo.
  const double soft = std::min(1.0, overlap_estimate(spec_) / kSoftOverlap);
  if (soft < 1.0) set_stiffness(soft);
  const double loose_limit = std::max(spec_.unbalanced_tolerance, kFloaterUnbalanced);
  // A stage that misses its stop rule is recorded (converged = false) and the next one runs:
  // the stiffening must reach the material's stiffness whatever happened before.
  bool settled = radius_control(overlap_estimate(spec_) / soft);
  // Before the floater rounds a few % of the spheres float, and the unbalanced-force ratio
  // cannot get far below 0.05: the first settle allows twice that.
  settled = settle_under_servo(2.0 * loose_limit, kCoarseTolerance) && settled;
  // Stage 3 at the soft stiffness, where a settle costs few steps: floaters grown into their
  // cages, the assembly settled under the servo after each round (a growth without settling
  // after it, tried, leaves the walls 5-15 % above sigma0).  Done with the true stiffness, as
  // first written, each round took ~20 servo cycles at ~2 % wall-stress noise and the rounds
  // stalled at 1-4 % floaters while costing 90 % of the steps.
  settled = floater_rounds(loose_limit, kCoarseTolerance) && settled;
  // The true stiffness in steps of kStiffenStep, the servo holding sigma0: the walls back off
  // and every contact keeps its force with a smaller overlap (an isostatic network is
  // statically determinate), so no contact opens, unlike a shrink of the radii, which takes
  // the same length off every overlap and would open the weaker half of the contacts.
  for (double f = soft; f < 1.0;) {
    f = std::min(1.0, f * kStiffenStep);
    set_stiffness(f);
    settled = settle_under_servo(loose_limit, kCoarseTolerance) && settled;
  }
  settled = settle_under_servo(loose_limit, spec_.stress_tolerance, kSettleWindow) && settled;
  // The floaters left (rattlers, a few per mille to a few %) are removed, and with them any
  // sphere that is left with fewer than 3 contacts: what remains is the 3-core of the contact
  // graph.  A rattler carries almost no force, so the wall stresses barely move.
  prune_floaters();
  const std::size_t floaters = count_floaters();
  std::size_t pairs = 0, wall_contacts = 0;
  contact_counts(&pairs, &wall_contacts, nullptr);
  CompactedAssembly out;

  const auto& p = world_.particles;
  out.centres = p.x;
  out.radii = p.radius;
  out.box_lo = box_lo();
  out.box_hi = box_hi();
  out.wall_stress = wall_stress();
  out.mean_stress = mean_wall_stress();
  const Vec3 e = out.box_hi - out.box_lo;
  out.porosity = 1.0 - p.solid_volume() / (e.x() * e.y() * e.z());
  out.coordination =
      p.size() ? 2.0 * static_cast<double>(pairs) / static_cast<double>(p.size()) : 0.0;
  out.wall_contacts = wall_contacts;
  out.floaters = floaters;
  out.removed_floaters = removed_;
  out.unbalanced_ratio = unbalanced();
  out.radius_scale = scale_;
  out.r_min = spec_.r_min * scale_;
  out.r_max = spec_.radius_ratio * spec_.r_min * scale_;
  out.placed = placed_;
  out.steps = steps_;
  out.servo_steps = servo_steps_;
  out.scaling_cycles = cycles_;
  out.floater_rounds = floater_rounds_;
  out.converged = settled && floaters <= spec_.max_floaters;
  return out;
}

bool finite_positive(double x) { return std::isfinite(x) && x > 0; }

}  // namespace

void validate(const CompactionSpec& s) {
  std::vector<ScenarioIssue> issues;
  auto issue = [&](const char* key, std::string msg) {
    issues.push_back({SourcePosition{}, std::string("compaction.") + key, std::move(msg)});
  };
  const Vec3 e = s.box_hi - s.box_lo;
  const bool box_ok = s.box_lo.allFinite() && s.box_hi.allFinite() && (e.array() > 0).all();
  if (!box_ok) issue("box", "expected finite corners with box_hi > box_lo on every axis");
  if (!finite_positive(s.r_min))
    issue("r_min", fmt::format("got {}; expected a radius > 0 [m]", s.r_min));
  if (!(s.radius_ratio >= 1.0 && s.radius_ratio <= 10.0))
    issue("radius_ratio", fmt::format("got {}; expected R_max / R_min in [1, 10]", s.radius_ratio));
  if (!(s.porosity > 0.2 && s.porosity < 0.7))
    issue("porosity", fmt::format("got {}; expected a porosity in (0.2, 0.7) (the seed uses 0.35)",
                                  s.porosity));
  if (!finite_positive(s.target_stress))
    issue("target_stress",
          fmt::format("got {}; expected an isotropic stress > 0 [Pa]", s.target_stress));
  const auto& m = s.material;
  if (!finite_positive(m.density))
    issue("material.density", fmt::format("got {}; expected > 0 [kg/m^3]", m.density));
  bool law_ok = true;
  if (m.law == world::LawKind::kLinear && m.stiffness_from_moduli) {
    // k_n = 4 R E, k_s = 4 R G per ball (seed eqs. 6.6-6.7).
    if (!finite_positive(m.young) || !(std::isfinite(m.shear_modulus) && m.shear_modulus >= 0)) {
      issue("material.young",
            fmt::format("got E = {}, G = {}; expected E > 0 and G >= 0 [Pa] for a linear law "
                        "from moduli",
                        m.young, m.shear_modulus));
      law_ok = false;
    }
  } else if (m.law == world::LawKind::kLinear) {
    if (!finite_positive(m.kn)) {
      issue("material.kn", fmt::format("got {}; expected a normal stiffness > 0 [N/m]", m.kn));
      law_ok = false;
    }
    if (!(std::isfinite(m.ks) && m.ks >= 0)) {
      issue("material.ks", fmt::format("got {}; expected a tangential stiffness >= 0 [N/m]", m.ks));
      law_ok = false;
    }
  } else {
    if (!finite_positive(m.young) || !finite_positive(m.shear_modulus) ||
        !(m.poisson > -1 && m.poisson < 0.5)) {
      issue("material",
            "Hertz-Mindlin needs young > 0, shear_modulus > 0 and poisson in (-1, 0.5)");
      law_ok = false;
    }
  }
  if (!(m.restitution > 0 && m.restitution <= 1))
    issue("material.restitution",
          fmt::format("got {}; expected a restitution in (0, 1]", m.restitution));
  if (!(s.local_damping >= 0 && s.local_damping < 1))
    issue("local_damping", fmt::format("got {}; expected alpha in [0, 1)", s.local_damping));
  if (!(s.stress_tolerance > 0 && s.stress_tolerance < 0.5))
    issue("stress_tolerance",
          fmt::format("got {}; expected a fraction in (0, 0.5)", s.stress_tolerance));
  if (!(s.unbalanced_tolerance > 0 && s.unbalanced_tolerance < 1))
    issue("unbalanced_tolerance",
          fmt::format("got {}; expected a ratio in (0, 1)", s.unbalanced_tolerance));
  if (s.threads < 1) issue("threads", fmt::format("got {}; expected >= 1", s.threads));
  if (s.max_steps < 1) issue("max_steps", fmt::format("got {}; expected >= 1", s.max_steps));
  const bool sizes_ok = box_ok && finite_positive(s.r_min) && s.radius_ratio >= 1.0 &&
                        s.radius_ratio <= 10.0 && s.porosity > 0.2 && s.porosity < 0.7;
  if (sizes_ok) {
    const double d_max = 2.0 * s.radius_ratio * s.r_min;
    if (e.minCoeff() < 4.0 * d_max)
      issue("box",
            fmt::format(
                "the shortest edge, {} m, is under 4 largest diameters ({} m); expected a box "
                "several particles wide",
                e.minCoeff(), 4.0 * d_max));
    else if (particle_count(s) > std::numeric_limits<std::uint32_t>::max() - 1)
      issue("box", "more than 2^32 - 1 particles; expected a smaller box or larger r_min");
  }
  if (sizes_ok && law_ok && finite_positive(s.target_stress) && finite_positive(m.density)) {
    const double ratio = overlap_estimate(s);
    if (!(ratio <= kMaxOverlapEstimate))
      issue("target_stress", fmt::format("{} Pa needs contact overlaps of about {:.3g} x the "
                                         "radius with this stiffness; expected "
                                         "at most {} (a stiffer material or a lower stress)",
                                         s.target_stress, ratio, kMaxOverlapEstimate));
  }
  if (!issues.empty()) throw ScenarioError(std::move(issues));
}

CompactedAssembly compacted_assembly(const CompactionSpec& spec) {
  validate(spec);
  Compactor c(spec);
  return c.run();
}

}  // namespace fragdem::lab
