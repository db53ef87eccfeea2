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

void Engine::set_pair_table() {
  table_ = contact::PairTable(world_);
  law_ = contact::choose_law(table_, opt_.density_scaling);
  rolling_ = contact::choose_rolling(table_);
  list_.set_history_stride(contact::history_stride(rolling_));
}

void Engine::refresh_materials() { set_pair_table(); }

double Engine::critical_time_step() const { return critical_step(world_, table_); }

void Engine::initialise() {
  auto& p = world_.particles;
  set_pair_table();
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
    const bool cylinder = w.shape == world::WallShape::kCylinder;
    if (w.servo && w.servo_active) {
      // Servo (PFC style): v = gain x (target - measured) along the inward normal, capped.
      // A cylinder's inward direction is its radius shrinking.
      const double error = w.servo_target_force() - w.servo_measured_force();
      const double vmax = w.servo->max_velocity;
      double speed = 0;
      if (w.servo->step_fraction > 0 && !(w.normal_stiffness_sum > 0))
        speed = error > 0 ? vmax : (error < 0 ? -vmax : 0.0);  // no contact yet: approach
      else {
        const double gain = w.servo->step_fraction > 0
                                ? w.servo->step_fraction / (w.normal_stiffness_sum * dt_)
                                : w.servo->gain;
        speed = std::clamp(gain * error, -vmax, vmax);
      }
      if (cylinder)
        w.radial_velocity = -speed;
      else
        w.velocity = speed * w.normal;
    }
    w.point += dt_ * w.velocity;
    if (cylinder) w.radius += dt_ * w.radial_velocity;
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
