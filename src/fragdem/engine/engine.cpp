#include "fragdem/engine/engine.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "fragdem/bond/parallel_bond.hpp"
#include "fragdem/contact/contact_model.hpp"
#include "fragdem/contact/coulomb_spring.hpp"
#include "fragdem/core/error.hpp"
#include "fragdem/engine/thread_index.hpp"
#include "fragdem/engine/time_step.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace fragdem::engine {

using world::LawKind;

int effective_threads(const EngineOptions& o, std::size_t particles) {
#ifdef _OPENMP
  const std::size_t per = static_cast<std::size_t>(std::max(1, o.min_particles_per_thread));
  const int by_size = static_cast<int>(std::max<std::size_t>(1, particles / per));
  return std::max(1, std::min(o.threads, by_size));
#else
  (void)o;
  (void)particles;
  return 1;
#endif
}

Engine::Engine(world::World& world, const EngineOptions& options) : world_(world), opt_(options) {}

void Engine::refresh_materials() {
  table_ = contact::PairTable(world_);
  list_.set_history_stride(contact::history_stride(table_));
}

double Engine::critical_time_step() const { return critical_step(world_, table_); }

void Engine::initialise() {
  auto& p = world_.particles;
  table_ = contact::PairTable(world_);
  list_.set_history_stride(contact::history_stride(table_));
  threads_ = effective_threads(opt_, p.size());
  rmin_ = std::numeric_limits<double>::max();
  double rmax = 0;
  for (double r : p.radius) {
    rmin_ = std::min(rmin_, r);
    rmax = std::max(rmax, r);
  }
  if (p.size() == 0) rmin_ = rmax = 1.0;
  // Skin: a fraction of the smallest radius keeps lists short for dense packings while
  // rebuilds stay rare (LIGGGHTS and LAMMPS users typically pick 0.1-0.5 R).
  list_.skin = opt_.skin >= 0 ? opt_.skin : 0.2 * rmin_;
  if (dt_set_) {
    // kept: a stage chose this step
  } else if (opt_.dt > 0) {
    dt_ = opt_.dt;
  } else {
    dt_ = opt_.dt_safety * critical_time_step();
    if (opt_.density_scaling) dt_ = 1.0;
  }
  // The domain: the initial box of particles and bounded walls, with a generous margin.
  domain_lo_ = Vec3::Constant(std::numeric_limits<double>::max());
  domain_hi_ = -domain_lo_;
  for (std::size_t i = 0; i < p.size(); ++i) {
    domain_lo_ = domain_lo_.cwiseMin(p.x[i] - Vec3::Constant(p.radius[i]));
    domain_hi_ = domain_hi_.cwiseMax(p.x[i] + Vec3::Constant(p.radius[i]));
  }
  for (const auto& w : world_.walls) {
    if (w.shape == world::WallShape::kPlane) continue;
    const double ext = std::max(w.radius, w.height);
    domain_lo_ = domain_lo_.cwiseMin(w.point - Vec3::Constant(ext));
    domain_hi_ = domain_hi_.cwiseMax(w.point + Vec3::Constant(ext));
  }
  if (p.size() == 0 && world_.walls.empty()) domain_lo_ = domain_hi_ = Vec3::Zero();
  const double size = (domain_hi_ - domain_lo_).maxCoeff();
  const double margin =
      opt_.domain_margin > 0 ? opt_.domain_margin : std::max(10.0 * size, 100.0 * rmax);
  domain_lo_ -= Vec3::Constant(margin);
  domain_hi_ += Vec3::Constant(margin);

  thread_force_.assign(static_cast<std::size_t>(threads_), {});
  ranges_build_ = -1;
  thread_torque_.assign(static_cast<std::size_t>(threads_), {});
  thread_dissipative_.assign(static_cast<std::size_t>(threads_), {});
  tally_.assign(static_cast<std::size_t>(threads_), ThreadTally{});
  list_.rebuild(p, world_.walls, opt_.sort_every > 0, threads_);
  world_.bonds.refresh_slots(p);
  refresh_bond_shear_mask();
  if (opt_.density_scaling) {
    scaled_inv_mass_.assign(p.size(), 0.0);
    scaled_inv_inertia_.assign(p.size(), 0.0);
  }
  // The next half-kick of the present forces will not happen: the forces evaluated below
  // replace them, and their share is booked instead (body_forces).
  ledger_.viscous -= ledger_.viscous_in_flight;
  ledger_.local_damping -= ledger_.local_in_flight;
  ledger_.viscous_in_flight = ledger_.local_in_flight = 0;
  increment_dt_ =
      0.0;  // the state as it stands: no spring increment or dissipation for a step not taken
  compute_forces();
  increment_dt_ = dt_;
  compute_kinetic();
  if (!initialised_) ledger_.initial = ledger_.kinetic() + ledger_.stored();
  initialised_ = true;
}

// ---------------------------------------------------------------------------------------------
// Integration

void Engine::first_half() {
  auto& p = world_.particles;
  const double h = 0.5 * dt_;
  const std::size_t n = p.size();
  const double* inv_m = opt_.density_scaling ? scaled_inv_mass_.data() : p.inv_mass.data();
  const double* inv_i = opt_.density_scaling ? scaled_inv_inertia_.data() : p.inv_inertia.data();
  const Vec3 g = world_.gravity;
  // Per-thread partial sums added in thread order: an OpenMP reduction would combine them in
  // arrival order and make the ledger differ in the last bits between identical runs.
  for (auto& t : tally_) t.gravity_work = t.constraint_work = 0;
#pragma omp parallel num_threads(threads_)
  {
    const int t = thread_index();
    double gravity_work = 0, constraint_work = 0;
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (p.fixed[i]) {
        // The constraint force -F_contact keeps the velocity imposed; its work enters the system.
        constraint_work -= p.f_contact[i].dot(p.v[i]) * dt_;
        p.x[i] += dt_ * p.v[i];
        continue;
      }
      p.v[i] += h * inv_m[i] * p.f[i];
      p.w[i] += h * inv_i[i] * p.torque[i];
      const Vec3 dx = dt_ * p.v[i];
      gravity_work += p.mass[i] * g.dot(dx);
      p.x[i] += dx;
    }
    tally_[static_cast<std::size_t>(t)].gravity_work = gravity_work;
    tally_[static_cast<std::size_t>(t)].constraint_work = constraint_work;
  }
  for (const auto& t : tally_) {
    ledger_.gravity_work += t.gravity_work;
    ledger_.boundary_work += t.constraint_work;
  }
}

void Engine::second_half() {
  auto& p = world_.particles;
  const double h = 0.5 * dt_;
  const std::size_t n = p.size();
  const double* inv_m = opt_.density_scaling ? scaled_inv_mass_.data() : p.inv_mass.data();
  const double* inv_i = opt_.density_scaling ? scaled_inv_inertia_.data() : p.inv_inertia.data();
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (p.fixed[i]) continue;
    p.v[i] += h * inv_m[i] * p.f[i];
    p.w[i] += h * inv_i[i] * p.torque[i];
  }
}

void Engine::compute_kinetic() {
  const auto& p = world_.particles;
  const std::size_t n = p.size();
  const bool scaled = opt_.density_scaling && scaled_inv_mass_.size() == n;
#pragma omp parallel num_threads(threads_)
  {
    const int t = thread_index();
    double kt = 0, kr = 0;
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      // Under density scaling the fictitious masses are the ones the dynamics use.
      const double m = scaled && scaled_inv_mass_[i] > 0 ? 1.0 / scaled_inv_mass_[i] : p.mass[i];
      const double inertia = scaled && scaled_inv_inertia_[i] > 0
                                 ? 1.0 / scaled_inv_inertia_[i]
                                 : 0.4 * p.mass[i] * p.radius[i] * p.radius[i];
      kt += 0.5 * m * p.v[i].squaredNorm();
      kr += 0.5 * inertia * p.w[i].squaredNorm();
    }
    tally_[static_cast<std::size_t>(t)].kinetic_translational = kt;
    tally_[static_cast<std::size_t>(t)].kinetic_rotational = kr;
  }
  double kt = 0, kr = 0;
  for (const auto& t : tally_) {
    kt += t.kinetic_translational;
    kr += t.kinetic_rotational;
  }
  ledger_.kinetic_translational = kt;
  ledger_.kinetic_rotational = kr;
}

void Engine::update_walls() {
  for (auto& w : world_.walls) {
    if (w.servo && w.servo_active) {
      // Servo (PFC style): v = gain x (target - measured) along the inward normal, capped.
      const double measured = -w.force.dot(w.normal);  // compressive force on the wall [N]
      double target = w.servo->target_force;
      if (w.servo_target_stress) target = *w.servo_target_stress * w.servo_area;
      const double speed = std::clamp(w.servo->gain * (target - measured), -w.servo->max_velocity,
                                      w.servo->max_velocity);
      w.velocity = speed * w.normal;
    }
    w.point += dt_ * w.velocity;
  }
}

void Engine::step(bool diagnostics) {
  const bool record = record_contacts_;
  want_diagnostics_ =
      diagnostics || record;  // the contact record is written by the diagnostic pass
  first_half();
  update_walls();
  if (list_.needs_rebuild(world_.particles, world_.walls)) {
    const bool sort = opt_.sort_every > 0 && (list_.builds % opt_.sort_every) == 0;
    check_stability();
    // The fictitious masses belong to particles, not slots: a sort moves them along, so that
    // the next update compares each particle's new mass with its own old one.
    std::vector<std::uint32_t> old_ids;
    if (sort && opt_.density_scaling) old_ids = world_.particles.id;
    list_.rebuild(world_.particles, world_.walls, sort, threads_);
    if (sort) world_.bonds.refresh_slots(world_.particles);
    if (!old_ids.empty()) carry_scaled_masses(old_ids);
    refresh_bond_shear_mask();
  } else if (world_.bonds.revision() != bond_shear_mask_revision_) {
    refresh_bond_shear_mask();  // bonds added or removed between steps, outside the bond pass
  }
  if (record) {
    pair_force_.assign(list_.pairs.size(), Vec3::Zero());
    wall_force_.assign(list_.wall_pairs.size(), Vec3::Zero());
  }
  increment_dt_ = dt_;
  compute_forces();
  second_half();
  if (want_diagnostics_) compute_kinetic();
  world_.time += dt_;
  ++world_.step;
  if (record) {
    record_contacts_ = false;
    contacts_recorded_step_ = world_.step;
  }
}

// ---------------------------------------------------------------------------------------------
// Forces

void Engine::compute_forces() {
  auto& p = world_.particles;
  const std::size_t n = p.size();
  for (auto& t : tally_) t = ThreadTally{};
  update_thread_ranges();
  if (opt_.density_scaling) {
    stiffness_sum_.assign(static_cast<std::size_t>(threads_) * n, 0.0);
    rot_stiffness_sum_.assign(static_cast<std::size_t>(threads_) * n, 0.0);
  }
  // The contact model is chosen once here, so each force loop is compiled for one combination
  // of sub-models (STYLE.md, contact/contact_model.hpp); density scaling uses the mixed law.
  const bool diag = want_diagnostics_;
  const auto rolling = contact::choose_rolling(table_);
  contact::visit_model(
      contact::choose_law(table_, opt_.density_scaling), rolling, [&]<class Model>() {
        if constexpr (std::is_same_v<typename Model::law, contact::MixedLaw>) {
          if (opt_.density_scaling) {
            diag ? pair_forces<Model, true, true>() : pair_forces<Model, true, false>();
            return;
          }
        }
        diag ? pair_forces<Model, false, true>() : pair_forces<Model, false, false>();
      });
  bond_forces();
  contact::visit_model(contact::MixedLaw{}, rolling, [&]<class Model>() { wall_forces<Model>(); });
  // Fictitious masses first: they depend only on this step's stiffness sums, and local
  // damping's energy estimate needs the masses the integrator is about to use.
  if (opt_.density_scaling) update_density_scaling();
  body_forces();
  // Ledger terms from the per-thread tallies, summed in thread order (deterministic).
  double strain = 0, slip = 0, fsum = 0, ratio = 0, bond_strain = 0, bond_fsum = 0, stiffening = 0;
  double rolling_slip = 0;
  double bond_damage = 0;
  std::size_t contacts = 0;
  for (const auto& t : tally_) {
    bond_strain += t.bond_strain;
    bond_damage += t.bond_dissipated;
    bond_fsum += t.bond_force_sum;
    strain += t.strain;
    slip += t.slip;
    rolling_slip += t.rolling;
    stiffening += t.stiffening;
    fsum += t.force_sum;
    contacts += t.contacts;
    ratio = std::max(ratio, t.max_ratio);
  }
  if (diag) {
    ledger_.strain = strain;
    ledger_.bond_strain = bond_strain;
  }
  // Without a step (initialise, a particle change) a spring capped by a smaller normal force
  // loses energy that is part of the change the caller books (engine_topology.cpp).
  if (increment_dt_ > 0) {
    ledger_.friction += slip;
    ledger_.rolling += rolling_slip;
  }
  ledger_.spring_stiffening += stiffening;
  ledger_.bond_breakage += bond_damage;
  diag_.contacts = contacts;
  // Bonds carry load like contacts: both enter the mean force of the unbalanced-force ratio.
  const std::size_t carriers = contacts + diag_.bonds;
  if (diag)
    diag_.mean_contact_force = carriers ? (fsum + bond_fsum) / static_cast<double>(carriers) : 0.0;
  diag_.max_overlap_ratio = ratio;
  if (ratio > opt_.max_overlap_ratio) {
    const auto& worst =
        *std::max_element(tally_.begin(), tally_.end(),
                          [](const auto& a, const auto& b) { return a.max_ratio < b.max_ratio; });
    std::ostringstream msg;
    msg << "overlap of " << ratio << " x the smaller radius between particle id "
        << world_.particles.id[worst.worst_i];
    if (worst.worst_j == std::numeric_limits<std::uint32_t>::max())
      msg << " and a wall";
    else
      msg << " and particle id " << world_.particles.id[worst.worst_j];
    msg << " at step " << world_.step + 1
        << " (limit run.max_overlap_ratio = " << opt_.max_overlap_ratio
        << "): the time step is probably too large for the contact stiffness, or the "
           "loading too fast";
    throw InstabilityError(msg.str());
  }
}

// Dissipation by the dashpots (normal and tangential) and by local damping.  Velocity Verlet
// applies each force F(n+1) in two half-kicks, v(n+1/2) -> v(n+1) now and v(n+1) -> v(n+3/2)
// at the start of the next step; each takes dt/4 F . (v_before + v_after) out of the kinetic
// energy, together dt F . v(n+1).  The dashpot forces are summed per particle with their
// torques (dissipative_); body_forces books dt F . v(n+1) for them and for local damping,
// and keeps the share of the next half-kick as ledger.*_in_flight, so that the
// ledger matches the kinetic energy at every reported step.
// Earlier bookings and what they left in the ledger:
//  - P = -F_d . v(n+1/2): over-counts a collision's dissipation at first order in dt (a 5 %
//    residual at dt = 0.2 t_R, e = 0.3);
//  - v(n+1) estimated from the contact's own force: fails in a packing, where neighbours
//    balance that force (negative dissipation, -0.8 % of the work in an oedometer);
//  - the whole dt F . v(n+1) without the in-flight share: exact over a test, but half a step
//    ahead of the kinetic energy while F acts (2e-3 KE0 in the middle of an impact).
// Slip is exact locally (coulomb_spring.hpp).
// The energy a tangential spring s gains in this step because k_t changed with the overlap:
// |s|^2 (k_t(delta) - k_t(delta_before)) / 2, with delta_before = delta + v_n dt (the overlap
// one step earlier: d delta/dt = -v_n).  Exact for the engine's stored energy k_t |s|^2 / 2
// up to that estimate of delta_before; zero for a constant k_t.
template <class L>
[[gnu::always_inline]] inline double spring_stiffening(const contact::PairParams& pp, const Vec3& s,
                                                       double kt, double overlap, double vn,
                                                       double r_eff, double dt) {
  const double s2 = s.squaredNorm();
  if (s2 == 0.0) return 0.0;
  return 0.5 * s2 * (kt - L::tangential_stiffness(pp, overlap + vn * dt, r_eff));
}

template <class Model, bool kScaled, bool kDiag>
void Engine::pair_forces() {
  using L = typename Model::law;
  constexpr std::size_t kStride = Model::history_size;
  auto& p = world_.particles;
  const std::size_t n = p.size();
  const auto& pl = list_.pairs;
  const std::uint32_t* offset = pl.offset.data();
  const std::uint32_t* partner = pl.partner.data();
  double* history = list_.pairs.history.values.data();
  const Vec3* x = p.x.data();
  const Vec3* v = p.v.data();
  const Vec3* w = p.w.data();
  const double* radius = p.radius.data();
  const double* inv_mass = p.inv_mass.data();
  const int* material = p.material.data();
  const double dt = increment_dt_;  // spring increments and dissipation
  const double limit = opt_.max_overlap_ratio;
  Vec3* record = record_contacts_ && pair_force_.size() == pl.size() ? pair_force_.data() : nullptr;
  const std::uint8_t* bond_shear_only =
      bond_shear_mask_.empty() ? nullptr : bond_shear_mask_.data();
#pragma omp parallel num_threads(threads_)
  {
    const int t = thread_index();
    const ThreadRange range = ranges_[static_cast<std::size_t>(t)];
    Vec3* f = p.f.data();
    Vec3* tq = p.torque.data();
    Vec3* f_over = thread_force_[static_cast<std::size_t>(t)].data() - range.end;  // index by j
    Vec3* t_over = thread_torque_[static_cast<std::size_t>(t)].data() - range.end;
    auto& dis_over = thread_dissipative_[static_cast<std::size_t>(t)];
    Vec3* fdash = dissipative_.sum[DissipativeForces::kDashpotForce].data();
    Vec3* tdash = dissipative_.sum[DissipativeForces::kDashpotTorque].data();
    Vec3* fd_over = dis_over.sum[DissipativeForces::kDashpotForce].data() - range.end;
    Vec3* td_over = dis_over.sum[DissipativeForces::kDashpotTorque].data() - range.end;
    // Each thread clears what it accumulates into: no serial pass, no barrier needed.
    std::fill(f + range.begin, f + range.end, Vec3::Zero());
    std::fill(tq + range.begin, tq + range.end, Vec3::Zero());
    const bool exact = opt_.exact_dissipation;
    if (exact) {
      dissipative_.clear(range.begin, range.end);
      dis_over.clear(0, range.overflow_end - range.end);
    }
    std::fill(thread_force_[static_cast<std::size_t>(t)].begin(),
              thread_force_[static_cast<std::size_t>(t)].end(), Vec3::Zero());
    std::fill(thread_torque_[static_cast<std::size_t>(t)].begin(),
              thread_torque_[static_cast<std::size_t>(t)].end(), Vec3::Zero());
    double* ks = kScaled ? stiffness_sum_.data() + static_cast<std::size_t>(t) * n : nullptr;
    double* kr = kScaled ? rot_stiffness_sum_.data() + static_cast<std::size_t>(t) * n : nullptr;
    ThreadTally tally{};
    double worst_excess = 0;  // max of delta - limit min(R_i, R_j): > 0 means unstable
    const std::size_t i_begin = range.begin, i_end = range.end;
    for (std::size_t i = i_begin; i < i_end; ++i) {
      const Vec3 xi = x[i];
      const Vec3 vi = v[i];
      const Vec3 wi = w[i];
      const double ri = radius[i];
      const int mi = material[i];
      const double inv_mi = inv_mass[i];
      Vec3 fi = Vec3::Zero(), ti = Vec3::Zero(), fdi = Vec3::Zero(), tdi = Vec3::Zero();
      for (std::uint32_t k = offset[i]; k < offset[i + 1]; ++k) {
        const std::uint32_t j = partner[k];
        const Vec3 d = x[j] - xi;
        const double rj = radius[j];
        const double rsum = ri + rj;
        const double dist2 = d.squaredNorm();
        double* h = history + k * kStride;
        if (dist2 >= rsum * rsum) {
          // Separated: the springs are released (written only if they were loaded).
          for (std::size_t c = 0; c < kStride; ++c)
            if (h[c] != 0.0) h[c] = 0.0;
          continue;
        }
        const double dist = std::sqrt(dist2);
        const double overlap = rsum - dist;
        const double inv_sum = inv_mi + inv_mass[j];
        // 1/dist, R* = R_i R_j / (R_i + R_j) and m* = 1 / (1/m_i + 1/m_j) from one division
        // (divisions and square roots bound this loop): with D = dist (R_i + R_j) (1/m_i + 1/m_j),
        // 1/dist = (R_i + R_j)(1/m_i + 1/m_j)/D, 1/(R_i + R_j) = dist (1/m_i + 1/m_j)/D, m* = dist
        // (R_i + R_j)/D.
        double inv_dist, r_eff, m_eff;
        if (inv_sum > 0) {
          const double inv_d = 1.0 / (dist * rsum * inv_sum);
          inv_dist = rsum * inv_sum * inv_d;
          r_eff = ri * rj * dist * inv_sum * inv_d;
          m_eff = dist * rsum * inv_d;
        } else {  // both bodies fixed: no inertia to damp
          inv_dist = 1.0 / dist;
          r_eff = ri * rj / rsum;
          m_eff = 0.0;
        }
        const Vec3 nrm = d * inv_dist;                                  // from i to j
        const double ai = ri - 0.5 * overlap, aj = rj - 0.5 * overlap;  // centre to contact point
        const Vec3 v_rel = v[j] - vi - (aj * w[j] + ai * wi).cross(nrm);
        const double vn = v_rel.dot(nrm);
        const Vec3 vt = v_rel - vn * nrm;
        const auto& pp = table_(mi, material[j]);
        const auto nr = Model::normal(pp, overlap, r_eff, m_eff, vn);
        const double fn = nr.force_elastic + nr.force_damping;
        contact::TangentialResult tr{Vec3::Zero(), 0.0, Vec3::Zero(), 0.0};
        Vec3 shear(h[Model::kShear], h[Model::kShear + 1], h[Model::kShear + 2]);
        if (bond_shear_only && bond_shear_only[k]) {
          // A softening bond with contact_shear = "off" carries the shear: the contact's spring
          // stays unloaded, so that it starts from zero when the bond breaks.
          shear.setZero();
        } else {
          tally.stiffening += spring_stiffening<L>(pp, shear, nr.kt, overlap, vn, r_eff, dt);
          tr = contact::coulomb_spring(shear, nrm, vt, dt, nr.kt, nr.eta_t, pp.friction, fn);
        }
        Vec3::Map(h + Model::kShear) = shear;
        const Vec3 fj = fn * nrm + tr.force;  // force on j
        const Vec3 nxf = nrm.cross(tr.force);
        fi -= fj;
        ti -= ai * nxf;
        if (j < i_end) {
          f[j] += fj;
          tq[j] -= aj * nxf;
        } else {
          f_over[j] += fj;
          t_over[j] -= aj * nxf;
        }
        // Dissipation is a path integral: accumulated every step.  Stored energy and force
        // magnitudes are state functions, evaluated only on steps that report them.
        if (exact) {
          // The dashpots' share of fj and of the torques, for their power (see above).
          const Vec3 fdj = nr.force_damping * nrm + tr.damping_force;
          const Vec3 nxd = nrm.cross(tr.damping_force);
          fdi -= fdj;
          tdi -= ai * nxd;
          if (j < i_end) {
            fdash[j] += fdj;
            tdash[j] -= aj * nxd;
          } else {
            fd_over[j] += fdj;
            td_over[j] -= aj * nxd;
          }
        } else {
          // First order: the dashpot power at the half-step velocity.
          tally.dashpot_power -= nr.force_damping * vn + tr.damping_force.dot(vt);
        }
        tally.slip += tr.slip;
        if constexpr (Model::rolling::active) {
          // Rolling resistance: a moment on i and its opposite on j (contact/contact_model.hpp).
          const auto rr =
              Model::rolling_moment(pp, h, nr, fn, overlap, vn, r_eff, dt, nrm, wi - w[j],
                                    contact::rolling_inertia(inv_mi, ri, inv_mass[j], rj));
          ti += rr.moment;
          (j < i_end ? tq[j] : t_over[j]) -= rr.moment;
          if (exact) {
            tdi += rr.damping_moment;
            (j < i_end ? tdash[j] : td_over[j]) -= rr.damping_moment;
          } else {
            tally.dashpot_power -= rr.damping_moment.dot(wi - w[j]);
          }
          tally.rolling += rr.slip;
          tally.stiffening += rr.stiffening;
          if constexpr (kDiag) tally.strain += rr.strain;
          if constexpr (kScaled) {
            kr[i] += rr.stiffness;
            kr[j] += rr.stiffness;
          }
        }
        ++tally.contacts;
        if constexpr (kDiag) {
          tally.strain += nr.strain_energy + tr.strain;
          tally.force_sum += fj.norm();
          if (record) record[k] = fj;  // pair_force_ was zeroed: separated pairs stay zero
        }
        const double excess = overlap - limit * std::min(ri, rj);
        if (excess > worst_excess) {
          worst_excess = excess;
          tally.max_ratio = overlap / std::min(ri, rj);
          tally.worst_i = static_cast<std::uint32_t>(i);
          tally.worst_j = j;
        }
        if constexpr (kScaled) {
          const double k_sum = nr.stiffness + nr.kt;
          ks[i] += k_sum;
          ks[j] += k_sum;
          kr[i] += nr.kt * ai * ai;
          kr[j] += nr.kt * aj * aj;
        }
      }
      f[i] += fi;
      tq[i] += ti;
      if (exact) {
        fdash[i] += fdi;
        tdash[i] += tdi;
      }
    }
    tally_[static_cast<std::size_t>(t)] = tally;
  }
  // Overflow buffers, added in thread order (deterministic for a given thread count).
  for (int t = 0; t < threads_; ++t) {
    const auto& r = ranges_[static_cast<std::size_t>(t)];
    const auto& bf = thread_force_[static_cast<std::size_t>(t)];
    const auto& bt = thread_torque_[static_cast<std::size_t>(t)];
    for (std::size_t k = 0; k < bf.size(); ++k) {
      p.f[r.end + k] += bf[k];
      p.torque[r.end + k] += bt[k];
    }
    if (opt_.exact_dissipation)
      dissipative_.add(thread_dissipative_[static_cast<std::size_t>(t)], r.end);
  }
}

void Engine::update_thread_ranges() {
  const auto& pl = list_.pairs;
  const std::size_t n = world_.particles.size();
  if (ranges_build_ == list_.builds && ranges_.size() == static_cast<std::size_t>(threads_) &&
      (ranges_.empty() || ranges_.back().end == n))
    return;
  ranges_build_ = list_.builds;
  ranges_.assign(static_cast<std::size_t>(threads_), ThreadRange{});
  thread_force_.resize(static_cast<std::size_t>(threads_));
  thread_torque_.resize(static_cast<std::size_t>(threads_));
  thread_dissipative_.resize(static_cast<std::size_t>(threads_));
  dissipative_.resize(n);
  const std::size_t total = n ? pl.offset[n] : 0;
  std::size_t begin = 0;
  for (int t = 0; t < threads_; ++t) {
    // Contiguous ranges holding equal numbers of list entries.
    std::size_t end = n;
    if (t + 1 < threads_) {
      const std::size_t target =
          total / static_cast<std::size_t>(threads_) * static_cast<std::size_t>(t + 1);
      end = static_cast<std::size_t>(
          std::lower_bound(pl.offset.begin(), pl.offset.begin() + static_cast<std::ptrdiff_t>(n),
                           target) -
          pl.offset.begin());
      end = std::max(end, begin);
    }
    std::size_t reach = end;
    for (std::uint32_t k = pl.offset[begin]; k < pl.offset[end]; ++k)
      reach = std::max<std::size_t>(reach, pl.partner[k] + 1u);
    ranges_[static_cast<std::size_t>(t)] = {begin, end, reach};
    thread_force_[static_cast<std::size_t>(t)].assign(reach - end, Vec3::Zero());
    thread_torque_[static_cast<std::size_t>(t)].assign(reach - end, Vec3::Zero());
    thread_dissipative_[static_cast<std::size_t>(t)].assign(reach - end);
    begin = end;
  }
}

template <class Model>
double Engine::contact_strain() const {
  const auto& p = world_.particles;
  const auto& pl = list_.pairs;
  double strain = 0;
  // Same formulas as the force pass, on the springs as that pass left them.
  for (std::size_t i = 0; i + 1 < pl.offset.size(); ++i)
    for (std::uint32_t k = pl.offset[i]; k < pl.offset[i + 1]; ++k) {
      const std::uint32_t j = pl.partner[k];
      const double rsum = p.radius[i] + p.radius[j];
      const double dist = (p.x[j] - p.x[i]).norm();
      if (dist >= rsum) continue;
      const auto& pp = table_(p.material[i], p.material[j]);
      const double r_eff = p.radius[i] * p.radius[j] / rsum;
      const auto nr = Model::normal(pp, rsum - dist, r_eff, 0, 0);
      strain += nr.strain_energy + 0.5 * nr.kt * pl.history.shear(k).squaredNorm() +
                Model::rolling_strain(pp, pl.history.of(k), nr, r_eff);
    }
  const auto& wl = list_.wall_pairs;
  for (std::size_t k = 0; k < wl.size(); ++k) {
    const auto& w = world_.walls[wl.wall[k]];
    const std::uint32_t i = wl.particle[k];
    const auto geo = w.probe(p.x[i], p.radius[i], 0.0);
    if (!geo || geo->overlap <= 0.0) continue;
    const auto& pp = table_(p.material[i], w.material);
    const auto nr = Model::normal(pp, geo->overlap, p.radius[i], 0, 0);
    strain += nr.strain_energy + 0.5 * nr.kt * wl.history.shear(k).squaredNorm() +
              Model::rolling_strain(pp, wl.history.of(k), nr, p.radius[i]);
  }
  return strain;
}

void Engine::refresh_energies() {
  contact::visit_model(contact::MixedLaw{}, contact::choose_rolling(table_),
                       [&]<class Model>() { ledger_.strain = contact_strain<Model>(); });
  const auto& b = world_.bonds;
  double bond_strain = 0;
  for (std::size_t k = 0; k < b.size(); ++k) bond_strain += b.stored_energy(k);
  ledger_.bond_strain = bond_strain;
  compute_kinetic();
}

template <class Model>
void Engine::wall_forces() {
  using L = typename Model::law;
  constexpr std::size_t kStride = Model::history_size;
  auto& p = world_.particles;
  auto& wl = list_.wall_pairs;
  for (auto& w : world_.walls) {
    w.force.setZero();
    w.torque.setZero();
    w.normal_force_sum = 0;
  }
  ThreadTally& tally = tally_[0];
  double boundary_power = 0, wall_dashpot_power = 0;
  auto& dis = dissipative_.sum;
  const bool record = record_contacts_ && wall_force_.size() == wl.size();
  for (std::size_t k = 0; k < wl.size(); ++k) {
    const std::uint32_t i = wl.particle[k];
    auto& w = world_.walls[wl.wall[k]];
    const auto geo = w.probe(p.x[i], p.radius[i], 0.0);
    double* h = wl.history.of(k);
    if (!geo || geo->overlap <= 0.0) {
      std::fill(h, h + kStride, 0.0);
      continue;
    }
    const Vec3 nrm = geo->normal;  // from the wall to the sphere
    const double overlap = geo->overlap;
    const double ri = p.radius[i];
    const double m_eff = p.inv_mass[i] > 0 ? 1.0 / p.inv_mass[i] : 0.0;
    const double ai = ri - 0.5 * overlap;
    // The sphere's contact point is at -ai n from its centre: v_c = v + w x (-ai n) - v_wall.
    const Vec3 v_c = p.v[i] - ai * p.w[i].cross(nrm) - w.velocity;
    const double vn = v_c.dot(nrm);
    const Vec3 vt = v_c - vn * nrm;
    const auto& pp = table_(p.material[i], w.material);
    const auto nr = Model::normal(pp, overlap, ri, m_eff, vn);
    const double fn = nr.force_elastic + nr.force_damping;
    Vec3 shear(h[Model::kShear], h[Model::kShear + 1], h[Model::kShear + 2]);
    tally.stiffening += spring_stiffening<L>(pp, shear, nr.kt, overlap, vn, ri, increment_dt_);
    const auto tr =
        contact::coulomb_spring(shear, nrm, vt, increment_dt_, nr.kt, nr.eta_t, pp.friction, fn);
    Vec3::Map(h + Model::kShear) = shear;
    const Vec3 fs = fn * nrm + tr.force;  // on the sphere
    if (record) wall_force_[k] = fs;
    p.f[i] += fs;
    p.torque[i] += (-ai * nrm).cross(fs);
    w.force -= fs;
    w.normal_force_sum += fn;
    w.torque += (geo->point - w.point).cross(-fs);
    boundary_power += fs.dot(w.velocity);
    tally.strain += nr.strain_energy + tr.strain;
    // The dashpots dissipate -F_d . (v_c - v_wall): the sphere's share is taken in
    // body_forces with the other dashpot forces on it, the wall's (exact) share here.
    const Vec3 fd = nr.force_damping * nrm + tr.damping_force;
    if (opt_.exact_dissipation) {
      dis[DissipativeForces::kDashpotForce][i] += fd;
      dis[DissipativeForces::kDashpotTorque][i] += (-ai * nrm).cross(tr.damping_force);
      wall_dashpot_power += fd.dot(w.velocity);
    } else {
      wall_dashpot_power -=
          nr.force_damping * vn + tr.damping_force.dot(vt);  // half-step, v_c relative
    }
    if constexpr (Model::rolling::active) {
      // The sphere is the first body; the wall does not spin.
      const auto rr =
          Model::rolling_moment(pp, h, nr, fn, overlap, vn, ri, increment_dt_, nrm, p.w[i],
                                contact::rolling_inertia(p.inv_mass[i], ri, 0, 0));
      p.torque[i] += rr.moment;
      w.torque -= rr.moment;
      if (opt_.exact_dissipation)
        dis[DissipativeForces::kDashpotTorque][i] += rr.damping_moment;
      else
        wall_dashpot_power -= rr.damping_moment.dot(p.w[i]);
      tally.rolling += rr.slip;
      tally.stiffening += rr.stiffening;
      tally.strain += rr.strain;
      if (opt_.density_scaling) rot_stiffness_sum_[i] += rr.stiffness;
    }
    tally.slip += tr.slip;
    tally.force_sum += fs.norm();
    ++tally.contacts;
    const double ratio = overlap / ri;
    if (ratio > tally.max_ratio) {
      tally.max_ratio = ratio;
      tally.worst_i = i;
      tally.worst_j = std::numeric_limits<std::uint32_t>::max();
    }
    if (opt_.density_scaling) {
      stiffness_sum_[i] += nr.stiffness + nr.kt;
      rot_stiffness_sum_[i] += nr.kt * ai * ai;
    }
  }
  ledger_.boundary_work += boundary_power * increment_dt_;
  ledger_.viscous += wall_dashpot_power * increment_dt_;
}

void Engine::body_forces() {
  auto& p = world_.particles;
  const std::size_t n = p.size();
  const Vec3 g = world_.gravity;
  const bool diag = want_diagnostics_;
  std::vector<double> alpha_of(world_.materials.size());
  for (std::size_t m = 0; m < alpha_of.size(); ++m) alpha_of[m] = world_.materials[m].local_damping;
  auto sign = [](double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); };
  // The end-of-step velocity estimate uses the masses the dynamics use: under density scaling
  // the fictitious ones, updated for this step just before.
  const bool scaled = opt_.density_scaling && scaled_inv_mass_.size() == n;
  const double* inv_m = scaled ? scaled_inv_mass_.data() : p.inv_mass.data();
  const double* inv_i = scaled ? scaled_inv_inertia_.data() : p.inv_inertia.data();
#pragma omp parallel num_threads(threads_)
  {
    const int t = thread_index();
    double local_power = 0, unbalanced = 0, free_mass = 0, dashpot_power = 0, in_flight = 0;
    double local_in_flight = 0;
    const auto& dis = dissipative_.sum;
    const bool exact = opt_.exact_dissipation;  // else the contact pass booked the dashpots
    std::size_t free_count = 0;
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      p.f_contact[i] = p.f[i];
      if (p.fixed[i]) {
        // The velocity is imposed: both half-kicks see v.
        if (exact) {
          const double power = dis[DissipativeForces::kDashpotForce][i].dot(p.v[i]) +
                               dis[DissipativeForces::kDashpotTorque][i].dot(p.w[i]);
          dashpot_power -= power;
          in_flight -= 0.5 * power;
        }
        continue;
      }
      ++free_count;
      p.f[i] += p.mass[i] * g;
      if (diag) {
        unbalanced += p.f[i].norm();
        free_mass += p.mass[i];
      }
      const double alpha = alpha_of[static_cast<std::size_t>(p.material[i])];
      Vec3 fl = Vec3::Zero(), tl = Vec3::Zero();  // local damping force and torque
      if (alpha > 0) {
        // Cundall's local non-viscous damping (PFC): F_d = -alpha |F| sign(v), per component.
        for (int c = 0; c < 3; ++c) {
          const double fd = -alpha * std::abs(p.f[i][c]) * sign(p.v[i][c]);
          const double md = -alpha * std::abs(p.torque[i][c]) * sign(p.w[i][c]);
          p.f[i][c] += fd;
          p.torque[i][c] += md;
          fl[c] = fd;
          tl[c] = md;
        }
      }
      // p.f is complete: v(n+1) is what second_half() will give, and the next first_half()
      // goes on to v(n+3/2) = v(n+1) + dt/2 F/m (see above pair_forces).
      const Vec3 dv = 0.5 * dt_ * inv_m[i] * p.f[i], dw = 0.5 * dt_ * inv_i[i] * p.torque[i];
      const Vec3 v_end = p.v[i] + dv, w_end = p.w[i] + dw;
      const Vec3 fd = exact ? dis[DissipativeForces::kDashpotForce][i] : Vec3::Zero();
      const Vec3 td = exact ? dis[DissipativeForces::kDashpotTorque][i] : Vec3::Zero();
      dashpot_power -= fd.dot(v_end) + td.dot(w_end);
      local_power -= fl.dot(v_end) + tl.dot(w_end);
      // The next half-kick's share, dt/4 F . (v(n+1) + v(n+3/2)), in units of dt.
      const Vec3 v_next = 2.0 * v_end + dv, w_next = 2.0 * w_end + dw;
      in_flight -= 0.25 * (fd.dot(v_next) + td.dot(w_next));
      local_in_flight -= 0.25 * (fl.dot(v_next) + tl.dot(w_next));
    }
    auto& tally = tally_[static_cast<std::size_t>(t)];
    tally.local_power = local_power;
    tally.unbalanced = unbalanced;
    tally.free_mass = free_mass;
    tally.dashpot_power += dashpot_power;  // += : the first-order contact pass may have booked some
    tally.in_flight = in_flight;
    tally.local_in_flight = local_in_flight;
    tally.free_count = free_count;
  }
  double local_power = 0, unbalanced = 0, mass = 0, dashpot_power = 0, in_flight = 0,
         local_in_flight = 0;
  std::size_t free_count = 0;
  for (const auto& t : tally_) {  // thread order: deterministic
    local_power += t.local_power;
    dashpot_power += t.dashpot_power;
    in_flight += t.in_flight;
    local_in_flight += t.local_in_flight;
    unbalanced += t.unbalanced;
    mass += t.free_mass;
    free_count += t.free_count;
  }
  if (increment_dt_ > 0) {
    ledger_.local_damping += increment_dt_ * local_power;
    ledger_.viscous += increment_dt_ * dashpot_power;
  } else {
    // The state as it stands (initialise, a particle change): no half-kick ends here, but the
    // next step's first one will apply these forces.
    ledger_.local_damping += dt_ * local_in_flight;
    ledger_.viscous += dt_ * in_flight;
  }
  // Booked, but the kinetic energy loses it only in the next first half-kick.
  ledger_.viscous_in_flight = dt_ * in_flight;
  ledger_.local_in_flight = dt_ * local_in_flight;
  if (diag) {
    diag_.mean_unbalanced_force = free_count ? unbalanced / static_cast<double>(free_count) : 0.0;
    diag_.mean_weight = free_count ? mass * g.norm() / static_cast<double>(free_count) : 0.0;
  }
}

void Engine::update_density_scaling() {
  // Seed ch. 3: a fictitious mass per particle so that the step dt is stable.  The largest
  // eigenvalue of a particle's stiffness row is bounded by 2 sum k (Gershgorin); the mass
  // m_i = sum_c (k_n + k_t) dt^2 keeps dt below 2 sqrt(m / (2 sum k)) with a factor sqrt(2)
  // to spare, and the same for the inertia with the rotational stiffness k_t a^2.
  auto& p = world_.particles;
  const std::size_t n = p.size();
  scaled_inv_mass_.resize(n);
  scaled_inv_inertia_.resize(n);
  const double dt2 = dt_ * dt_;
  double real_mass = 0, used_mass = 0, gained = 0;
  for (std::size_t i = 0; i < n; ++i) {
    double ks = 0, kr = 0;
    for (int t = 0; t < threads_; ++t) {
      ks += stiffness_sum_[static_cast<std::size_t>(t) * n + i];
      kr += rot_stiffness_sum_[static_cast<std::size_t>(t) * n + i];
    }
    if (p.fixed[i]) {
      scaled_inv_mass_[i] = scaled_inv_inertia_[i] = 0;
      continue;
    }
    const double m = std::max(p.mass[i], ks * dt2);
    const double inertia = std::max(0.4 * p.mass[i] * p.radius[i] * p.radius[i], 2.0 * kr * dt2);
    // The half-kicks before and after this point use the old and the new mass on the same
    // velocity v(n+1/2): the kinetic energy jumps by dm |v|^2 / 2 with no force doing work.
    // A zero entry is a mass not yet set (initialise, a particle change): nothing to book.
    if (scaled_inv_mass_[i] > 0)
      gained += 0.5 * (m - 1.0 / scaled_inv_mass_[i]) * p.v[i].squaredNorm();
    if (scaled_inv_inertia_[i] > 0)
      gained += 0.5 * (inertia - 1.0 / scaled_inv_inertia_[i]) * p.w[i].squaredNorm();
    scaled_inv_mass_[i] = 1.0 / m;
    scaled_inv_inertia_[i] = 1.0 / inertia;
    real_mass += p.mass[i];
    used_mass += m;
  }
  diag_.scaled_mass_ratio = real_mass > 0 ? used_mass / real_mass : 1.0;
  ledger_.mass_scaling += gained;
}

void Engine::carry_scaled_masses(const std::vector<std::uint32_t>& old_ids) {
  const auto& p = world_.particles;
  if (scaled_inv_mass_.size() != old_ids.size()) return;
  std::vector<double> m(p.size()), inertia(p.size());
  for (std::size_t old = 0; old < old_ids.size(); ++old) {
    const std::uint32_t slot = p.slot_of(old_ids[old]);
    m[slot] = scaled_inv_mass_[old];
    inertia[slot] = scaled_inv_inertia_[old];
  }
  scaled_inv_mass_ = std::move(m);
  scaled_inv_inertia_ = std::move(inertia);
}

void Engine::check_stability() {
  const auto& p = world_.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& x = p.x[i];
    if (!x.allFinite() || !p.v[i].allFinite()) {
      std::ostringstream msg;
      msg << "particle id " << p.id[i] << " has a non-finite position or velocity at step "
          << world_.step + 1 << ": the time step is probably too large for the contact stiffness";
      throw InstabilityError(msg.str());
    }
    if ((x.array() < domain_lo_.array()).any() || (x.array() > domain_hi_.array()).any()) {
      std::ostringstream msg;
      msg << "particle id " << p.id[i] << " escaped the domain at (" << x.x() << ", " << x.y()
          << ", " << x.z() << ") at step " << world_.step + 1
          << ": a wall is missing or the time step is too large for the contact stiffness";
      throw InstabilityError(msg.str());
    }
  }
}

}  // namespace fragdem::engine
