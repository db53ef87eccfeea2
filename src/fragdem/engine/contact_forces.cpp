// The contact force passes of the step: the choice of the contact model, the pair loop
// compiled per combination of sub-models, the sphere-wall loop, and the stored energy of the
// contacts.  The rest of the step (integration, body forces, density scaling) is engine.cpp.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "fragdem/bond/bond_state.hpp"
#include "fragdem/contact/contact_model.hpp"
#include "fragdem/contact/coulomb_spring.hpp"
#include "fragdem/core/error.hpp"
#include "fragdem/engine/engine.hpp"
#include "fragdem/engine/thread_index.hpp"

namespace fragdem::engine {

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

  contact::visit_model(law_, rolling_, [&]<class Model>() {
    if constexpr (std::is_same_v<typename Model::law, contact::MixedLaw>) {
      if (opt_.density_scaling) {
        diag ? pair_forces<Model, true, true>() : pair_forces<Model, true, false>();
        return;
      }
    }
    diag ? pair_forces<Model, false, true>() : pair_forces<Model, false, false>();
  });
  bond_forces();
  contact::visit_model(contact::MixedLaw{}, rolling_, [&]<class Model>() { wall_forces<Model>(); });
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
  contact::visit_model(contact::MixedLaw{}, rolling_,
                       [&]<class Model>() { ledger_.strain = contact_strain<Model>(); });
  const auto& b = world_.bonds;
  double bond_strain = 0;
  for (std::size_t k = 0; k < b.size(); ++k) bond_strain += bond::stored_energy(b, k);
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
    w.normal_stiffness_sum = 0;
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
    const Vec3 v_wall = w.surface_velocity(nrm);
    const Vec3 v_c = p.v[i] - ai * p.w[i].cross(nrm) - v_wall;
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
    w.normal_stiffness_sum += nr.stiffness;
    w.torque += (geo->point - w.point).cross(-fs);
    boundary_power += fs.dot(v_wall);
    tally.strain += nr.strain_energy + tr.strain;
    // The dashpots dissipate -F_d . (v_c - v_wall): the sphere's share is taken in
    // body_forces with the other dashpot forces on it, the wall's (exact) share here.
    const Vec3 fd = nr.force_damping * nrm + tr.damping_force;
    if (opt_.exact_dissipation) {
      dis[DissipativeForces::kDashpotForce][i] += fd;
      dis[DissipativeForces::kDashpotTorque][i] += (-ai * nrm).cross(tr.damping_force);
      wall_dashpot_power += fd.dot(v_wall);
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

}  // namespace fragdem::engine
