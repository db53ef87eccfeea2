// The bond pass of the force computation: every intact parallel bond is advanced by one step
// (bond/parallel_bond.hpp), adds its force and moments to its two particles, and is queued
// for removal when it fails.  Failed bonds are removed after the pass (ARCHITECTURE.md:
// events are applied between force passes), their stored energy booked as breakage energy.
//
// A thread walks its bonds in chunks of kChunk, in three loops: a scalar gather of what the
// update reads of the two balls and of the bond's vector state into structure-of-arrays
// scratch, the update itself over SIMD lanes (parallel_bond_lane, branch-free), and a scalar
// scatter that writes the vector state back and adds the forces to the balls.  The update is
// about 250 floating-point operations per bond and dominated the pass when it ran one bond at
// a time on Vec3 (docs/benchmarks.md, problem B).
#include <algorithm>
#include <numbers>

#include "fragdem/bond/parallel_bond.hpp"
#include "fragdem/engine/engine.hpp"
#include "fragdem/engine/thread_index.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace fragdem::engine {

namespace {

constexpr std::size_t kChunk = 64;
// Rows of the gathered inputs and of the outputs of one chunk (one bond per column).
enum In : int {
  kDx,
  kDy,
  kDz,
  kDvx,
  kDvy,
  kDvz,
  kWax,
  kWay,
  kWaz,
  kWbx,
  kWby,
  kWbz,
  kRa,
  kRb,
  kN0x,
  kN0y,
  kN0z,
  kFsx,
  kFsy,
  kFsz,
  kMsx,
  kMsy,
  kMsz,
  kInRows
};
enum Out : int {
  kNx,
  kNy,
  kNz,
  kOfsx,
  kOfsy,
  kOfsz,
  kOmsx,
  kOmsy,
  kOmsz,
  kFbx,
  kFby,
  kFbz,
  kTax,
  kTay,
  kTaz,
  kTbx,
  kTby,
  kTbz,
  kAa,
  kOfn,
  kOmn,
  kOutRows
};
struct alignas(64) BondChunk {
  double in[kInRows][kChunk];
  double out[kOutRows][kChunk];
  bool broken[kChunk];
};
}  // namespace

void Engine::bond_forces() {
  auto& b = world_.bonds;
  diag_.bonds_broken = 0;
  diag_.bonds = b.size();
  if (b.empty()) return;
  const auto nt = static_cast<std::size_t>(threads_);
  bond_force_over_.resize(nt);
  bond_torque_over_.resize(nt);
  bond_breaks_.resize(nt);
  if (b.model == world::BondModel::kSoftening)
    softening_bond_pass();
  else
    parallel_bond_pass();
  auto& p = world_.particles;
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

Engine::BondThreadSpan Engine::begin_bond_thread(std::size_t t) {
  const auto& b = world_.bonds;
  const ThreadRange range = ranges_[t];
  BondThreadSpan s;
  // This thread's bonds: lower slot in [begin, end).
  s.lo = static_cast<std::size_t>(
      std::lower_bound(b.slot_a.begin(), b.slot_a.end(), static_cast<std::uint32_t>(range.begin)) -
      b.slot_a.begin());
  s.hi = static_cast<std::size_t>(
      std::lower_bound(b.slot_a.begin(), b.slot_a.end(), static_cast<std::uint32_t>(range.end)) -
      b.slot_a.begin());
  std::uint32_t reach = static_cast<std::uint32_t>(range.end);
  for (std::size_t k = s.lo; k < s.hi; ++k) reach = std::max(reach, b.slot_b[k] + 1u);
  auto& f_over_v = bond_force_over_[t];
  auto& t_over_v = bond_torque_over_[t];
  f_over_v.assign(reach - range.end, Vec3::Zero());
  t_over_v.assign(reach - range.end, Vec3::Zero());
  s.end = range.end;
  s.f_over = f_over_v.data() - range.end;  // index by slot
  s.t_over = t_over_v.data() - range.end;
  bond_breaks_[t].clear();
  return s;
}

void Engine::parallel_bond_pass() {
  auto& b = world_.bonds;
  auto& p = world_.particles;
  const std::size_t n = p.size();
  const double dt = increment_dt_;
  const bool diag = want_diagnostics_;
  const bool scaled = opt_.density_scaling;
#pragma omp parallel num_threads(threads_)
  {
    const auto t = static_cast<std::size_t>(thread_index());
    const BondThreadSpan span = begin_bond_thread(t);
    const std::size_t lo = span.lo, hi = span.hi;
    Vec3* f_over = span.f_over;
    Vec3* t_over = span.t_over;
    auto& breaks = bond_breaks_[t];
    const Vec3* x = p.x.data();
    const Vec3* v = p.v.data();
    const Vec3* w = p.w.data();
    const double* radius = p.radius.data();
    Vec3* f = p.f.data();
    Vec3* tq = p.torque.data();
    double* ks_sum = scaled ? stiffness_sum_.data() + t * n : nullptr;
    double* kr_sum = scaled ? rot_stiffness_sum_.data() + t * n : nullptr;
    const std::uint32_t* slot_a = b.slot_a.data();
    const std::uint32_t* slot_b = b.slot_b.data();
    const double* rest = b.rest_length.data();
    const double* bond_r = b.radius.data();
    const double* bond_kn = b.kn.data();
    const double* bond_ks = b.ks.data();
    const double* sigma_c = b.tensile_strength.data();
    const double* tau_c = b.shear_strength.data();
    double* bond_fn = b.fn.data();
    double* bond_mn = b.mn.data();
    BondChunk c;
    double strain = 0, force_sum = 0;
    for (std::size_t k0 = lo; k0 < hi; k0 += kChunk) {
      const std::size_t m = std::min(kChunk, hi - k0);
      // Gather.
      for (std::size_t l = 0; l < m; ++l) {
        const std::size_t k = k0 + l;
        const std::uint32_t i = slot_a[k], j = slot_b[k];
        const Vec3 d = x[j] - x[i], dv = v[j] - v[i];
        const Vec3& wa = w[i];
        const Vec3& wb = w[j];
        const Vec3& n0 = b.normal[k];
        const Vec3& fs = b.fs[k];
        const Vec3& ms = b.ms[k];
        c.in[kDx][l] = d.x(), c.in[kDy][l] = d.y(), c.in[kDz][l] = d.z();
        c.in[kDvx][l] = dv.x(), c.in[kDvy][l] = dv.y(), c.in[kDvz][l] = dv.z();
        c.in[kWax][l] = wa.x(), c.in[kWay][l] = wa.y(), c.in[kWaz][l] = wa.z();
        c.in[kWbx][l] = wb.x(), c.in[kWby][l] = wb.y(), c.in[kWbz][l] = wb.z();
        c.in[kRa][l] = radius[i], c.in[kRb][l] = radius[j];
        c.in[kN0x][l] = n0.x(), c.in[kN0y][l] = n0.y(), c.in[kN0z][l] = n0.z();
        c.in[kFsx][l] = fs.x(), c.in[kFsy][l] = fs.y(), c.in[kFsz][l] = fs.z();
        c.in[kMsx][l] = ms.x(), c.in[kMsy][l] = ms.y(), c.in[kMsz][l] = ms.z();
      }
      // Update, one bond per SIMD lane.
#pragma GCC ivdep  // (GCC 12 does not vectorise this loop under omp simd: "no vectype")
      for (std::size_t l = 0; l < m; ++l) {
        const std::size_t k = k0 + l;
        const auto& in = c.in;
        const bond::ParallelBondLaneIn li{{in[kDx][l], in[kDy][l], in[kDz][l]},
                                          {in[kDvx][l], in[kDvy][l], in[kDvz][l]},
                                          {in[kWax][l], in[kWay][l], in[kWaz][l]},
                                          {in[kWbx][l], in[kWby][l], in[kWbz][l]},
                                          in[kRa][l],
                                          in[kRb][l],
                                          {in[kN0x][l], in[kN0y][l], in[kN0z][l]},
                                          {in[kFsx][l], in[kFsy][l], in[kFsz][l]},
                                          {in[kMsx][l], in[kMsy][l], in[kMsz][l]},
                                          bond_mn[k],
                                          rest[k],
                                          bond_r[k],
                                          bond_kn[k],
                                          bond_ks[k],
                                          sigma_c[k],
                                          tau_c[k]};
        const auto o = bond::parallel_bond_lane(li, dt);
        auto& out = c.out;
        out[kNx][l] = o.n.x, out[kNy][l] = o.n.y, out[kNz][l] = o.n.z;
        out[kOfsx][l] = o.fs.x, out[kOfsy][l] = o.fs.y, out[kOfsz][l] = o.fs.z;
        out[kOmsx][l] = o.ms.x, out[kOmsy][l] = o.ms.y, out[kOmsz][l] = o.ms.z;
        out[kFbx][l] = o.force_b.x, out[kFby][l] = o.force_b.y, out[kFbz][l] = o.force_b.z;
        out[kTax][l] = o.torque_a.x, out[kTay][l] = o.torque_a.y, out[kTaz][l] = o.torque_a.z;
        out[kTbx][l] = o.torque_b.x, out[kTby][l] = o.torque_b.y, out[kTbz][l] = o.torque_b.z;
        out[kAa][l] = o.aa;
        out[kOfn][l] = o.fn, out[kOmn][l] = o.mn;
        c.broken[l] = o.broken;
      }
      // Scatter.
      for (std::size_t l = 0; l < m; ++l) {
        const std::size_t k = k0 + l;
        const std::uint32_t i = slot_a[k], j = slot_b[k];
        const auto& out = c.out;
        if (c.broken[l]) {
          // The state before the step is still in the store (fn, mn) and in the gathered inputs.
          const Vec3 fs0(c.in[kFsx][l], c.in[kFsy][l], c.in[kFsz][l]);
          const Vec3 ms0(c.in[kMsx][l], c.in[kMsy][l], c.in[kMsz][l]);
          const Vec3 fs1(out[kOfsx][l], out[kOfsy][l], out[kOfsz][l]);
          const Vec3 ms1(out[kOmsx][l], out[kOmsy][l], out[kOmsz][l]);
          const auto fail = bond::parallel_bond_failure(
              bond_r[k], bond_kn[k], bond_ks[k], sigma_c[k], tau_c[k], out[kOfn][l], fs1,
              out[kOmn][l], ms1, bond_fn[k], fs0, bond_mn[k], ms0);
          bond_fn[k] = out[kOfn][l];
          bond_mn[k] = out[kOmn][l];
          b.normal[k] = Vec3(out[kNx][l], out[kNy][l], out[kNz][l]);
          b.fs[k] = fs1;
          b.ms[k] = ms1;
          world::BondBreak rec;
          rec.time = world_.time + dt_;
          rec.step = world_.step + 1;
          rec.position = x[i] + out[kAa][l] * b.normal[k];
          rec.id_a = b.id_a[k];
          rec.id_b = b.id_b[k];
          rec.tensile = fail.tensile;
          rec.sigma = fail.sigma;
          rec.tau = fail.tau;
          rec.energy = fail.energy;
          rec.area = std::numbers::pi * bond_r[k] * bond_r[k];
          rec.type = b.type[k];
          breaks.push_back({static_cast<std::uint32_t>(k), rec});
          continue;  // no force: the bond is gone before its force acts
        }
        bond_fn[k] = out[kOfn][l];
        bond_mn[k] = out[kOmn][l];
        b.normal[k] = Vec3(out[kNx][l], out[kNy][l], out[kNz][l]);
        b.fs[k] = Vec3(out[kOfsx][l], out[kOfsy][l], out[kOfsz][l]);
        b.ms[k] = Vec3(out[kOmsx][l], out[kOmsy][l], out[kOmsz][l]);
        const Vec3 fb(out[kFbx][l], out[kFby][l], out[kFbz][l]);
        f[i] -= fb;
        tq[i] += Vec3(out[kTax][l], out[kTay][l], out[kTaz][l]);
        const Vec3 tb(out[kTbx][l], out[kTby][l], out[kTbz][l]);
        if (j < span.end) {
          f[j] += fb;
          tq[j] += tb;
        } else {
          f_over[j] += fb;
          t_over[j] += tb;
        }
        if (diag) {
          strain += bond::parallel_bond_energy(bond_kn[k], bond_ks[k],
                                               bond::ParallelBondSection::of(bond_r[k]), bond_fn[k],
                                               b.fs[k], bond_mn[k], b.ms[k]);
          force_sum += fb.norm();
        }
        if (scaled) {
          // Gershgorin row sums of the bond's stiffness (see update_density_scaling).
          const auto sec = bond::ParallelBondSection::of(bond_r[k]);
          const double kt = (bond_kn[k] + bond_ks[k]) * sec.area;
          const double a = 0.5 * (radius[i] + radius[j]);
          const double krot =
              bond_ks[k] * sec.area * a * a + bond_kn[k] * sec.inertia + bond_ks[k] * sec.polar;
          ks_sum[i] += kt;
          ks_sum[j] += kt;
          kr_sum[i] += krot;
          kr_sum[j] += krot;
        }
      }
    }
    tally_[t].bond_strain = strain;
    tally_[t].bond_force_sum = force_sum;
    tally_[t].bond_dissipated = 0;
  }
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
      clear_bond_shear_mask(c.bond);
      world_.bond_breaks.push_back(c.record);
      ledger_.bond_breakage += c.record.energy;
    }
  b.remove(bond_flag_);
  bond_shear_mask_revision_ = b.revision();
  diag_.bonds_broken = count;
  diag_.bonds = b.size();
}

}  // namespace fragdem::engine
