// The bond pass of the force computation: every intact parallel bond is advanced by one step
// (bond/parallel_bond.hpp), adds its force and moments to its two particles, and is queued
// for removal when it fails.  Failed bonds are removed after the pass (ARCHITECTURE.md:
// events are applied between force passes), their stored energy booked as breakage energy.
#include <algorithm>

#include "fragdem/bond/parallel_bond.hpp"
#include "fragdem/engine/engine.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace fragdem::engine {

namespace {
int thread_number() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}
}  // namespace

void Engine::bond_forces() {
  auto& b = world_.bonds;
  const std::size_t nb = b.size();
  diag_.bonds_broken = 0;
  diag_.bonds = nb;
  if (nb == 0) return;
  auto& p = world_.particles;
  const std::size_t n = p.size();
  const auto nt = static_cast<std::size_t>(threads_);
  bond_force_over_.resize(nt);
  bond_torque_over_.resize(nt);
  bond_breaks_.resize(nt);
  const double dt = bond_dt_;
  const bool diag = want_diagnostics_;
  const bool scaled = opt_.density_scaling;
#pragma omp parallel num_threads(threads_)
  {
    const auto t = static_cast<std::size_t>(thread_number());
    const ThreadRange range = ranges_[t];
    // This thread's bonds: lower slot in [begin, end).
    const auto lo = static_cast<std::size_t>(
        std::lower_bound(b.slot_a.begin(), b.slot_a.end(), static_cast<std::uint32_t>(range.begin)) - b.slot_a.begin());
    const auto hi = static_cast<std::size_t>(
        std::lower_bound(b.slot_a.begin(), b.slot_a.end(), static_cast<std::uint32_t>(range.end)) - b.slot_a.begin());
    std::uint32_t reach = static_cast<std::uint32_t>(range.end);
    for (std::size_t k = lo; k < hi; ++k) reach = std::max(reach, b.slot_b[k] + 1u);
    auto& f_over_v = bond_force_over_[t];
    auto& t_over_v = bond_torque_over_[t];
    f_over_v.assign(reach - range.end, Vec3::Zero());
    t_over_v.assign(reach - range.end, Vec3::Zero());
    Vec3* f_over = f_over_v.data() - range.end;  // index by slot
    Vec3* t_over = t_over_v.data() - range.end;
    auto& breaks = bond_breaks_[t];
    breaks.clear();
    Vec3* f = p.f.data();
    Vec3* tq = p.torque.data();
    double* ks_sum = scaled ? stiffness_sum_.data() + t * n : nullptr;
    double* kr_sum = scaled ? rot_stiffness_sum_.data() + t * n : nullptr;
    double strain = 0, force_sum = 0;
    for (std::size_t k = lo; k < hi; ++k) {
      const std::uint32_t i = b.slot_a[k], j = b.slot_b[k];
      const auto r = bond::parallel_bond_update({b.rest_length[k], b.fn[k], b.fs[k], b.mn[k], b.ms[k], b.normal[k]}, b.radius[k],
                                                b.kn[k], b.ks[k], b.tensile_strength[k], b.shear_strength[k],
                                                p.x[i], p.x[j], p.radius[i], p.radius[j], p.v[i], p.v[j], p.w[i],
                                                p.w[j], dt);
      if (r.broken) {
        world::BondBreak rec;
        rec.time = world_.time + dt_;
        rec.step = world_.step + 1;
        rec.position = r.contact;
        rec.id_a = b.id_a[k];
        rec.id_b = b.id_b[k];
        rec.tensile = r.tensile;
        rec.sigma = r.sigma;
        rec.tau = r.tau;
        rec.energy = r.strain_energy;
        rec.type = b.type[k];
        breaks.push_back({static_cast<std::uint32_t>(k), rec});
        continue;
      }
      f[i] -= r.force_b;
      tq[i] += r.torque_a;
      if (j < range.end) {
        f[j] += r.force_b;
        tq[j] += r.torque_b;
      } else {
        f_over[j] += r.force_b;
        t_over[j] += r.torque_b;
      }
      if (diag) {
        strain += r.strain_energy;
        force_sum += r.force_b.norm();
      }
      if (scaled) {
        // Gershgorin row sums of the bond's stiffness (see update_density_scaling).
        const auto sec = bond::ParallelBondSection::of(b.radius[k]);
        const double kt = (b.kn[k] + b.ks[k]) * sec.area;
        const double a = 0.5 * (p.radius[i] + p.radius[j]);
        const double krot = b.ks[k] * sec.area * a * a + b.kn[k] * sec.inertia + b.ks[k] * sec.polar;
        ks_sum[i] += kt;
        ks_sum[j] += kt;
        kr_sum[i] += krot;
        kr_sum[j] += krot;
      }
    }
    tally_[t].bond_strain = strain;
    tally_[t].bond_force_sum = force_sum;
  }
  for (std::size_t t = 0; t < nt; ++t) {
    const std::size_t end = ranges_[t].end;
    const auto& bf = bond_force_over_[t];
    const auto& bt = bond_torque_over_[t];
    for (std::size_t k = 0; k < bf.size(); ++k) {
      p.f[end + k] += bf[k];
      p.torque[end + k] += bt[k];
    }
  }
  apply_bond_breaks();
}

void Engine::apply_bond_breaks() {
  auto& b = world_.bonds;
  std::size_t count = 0;
  for (const auto& v : bond_breaks_) count += v.size();
  if (count == 0) return;
  bond_flag_.assign(b.size(), 0);
  // Thread order, and bond order within a thread: the log is the same for any thread count.
  for (const auto& v : bond_breaks_)
    for (const auto& c : v) {
      bond_flag_[c.bond] = 1;
      world_.bond_breaks.push_back(c.record);
      ledger_.bond_breakage += c.record.energy;
    }
  b.remove(bond_flag_);
  diag_.bonds_broken = count;
  diag_.bonds = b.size();
}

}  // namespace fragdem::engine
