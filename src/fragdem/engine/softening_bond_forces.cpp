// The bond pass for displacement-softening contact bonds (bond/softening_bond.hpp, seed sec.
// 6.3.1): every intact bond is advanced by one step, adds its force and the force's moments
// about the two centres to its particles, books what its damage dissipated this step, and is
// queued for removal when a damage reaches one (bond_forces.cpp applies the removals).
//
// One bond at a time: the update is about 120 floating-point operations with two square
// roots and four divisions (a third root and four more divisions only for a bond past half a
// peak, bond/softening_bond.hpp), and the gather/scatter of the parallel-bond pass pays off
// only for its 250.
#include <algorithm>
#include <numbers>

#include "fragdem/bond/softening_bond.hpp"
#include "fragdem/engine/engine.hpp"
#include "fragdem/engine/thread_index.hpp"

namespace fragdem::engine {

namespace {
bond::detail::V3 v3(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
Vec3 vec(const bond::detail::V3& v) { return {v.x, v.y, v.z}; }
}  // namespace

void Engine::softening_bond_pass() {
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
    auto& breaks = bond_breaks_[t];
    const Vec3* x = p.x.data();
    const Vec3* v = p.v.data();
    const Vec3* w = p.w.data();
    const double* radius = p.radius.data();
    Vec3* f = p.f.data();
    Vec3* tq = p.torque.data();
    double* ks_sum = scaled ? stiffness_sum_.data() + t * n : nullptr;
    double* kr_sum = scaled ? rot_stiffness_sum_.data() + t * n : nullptr;
    double strain = 0, force_sum = 0, dissipated = 0;
    for (std::size_t k = span.lo; k < span.hi; ++k) {
      const std::uint32_t i = b.slot_a[k], j = b.slot_b[k];
      const double area = std::numbers::pi * b.radius[k] * b.radius[k];  // A0, seed eq. 6.3
      const bond::SofteningBondLaneIn in{v3(x[j] - x[i]),
                                         v3(v[j] - v[i]),
                                         v3(w[i]),
                                         v3(w[j]),
                                         radius[i],
                                         radius[j],
                                         v3(b.normal[k]),
                                         v3(b.shear_displacement[k]),
                                         b.opening[k],
                                         b.damage[k],
                                         b.shear_damage[k],
                                         b.kn[k],
                                         b.ks[k],
                                         area * b.tensile_strength[k],
                                         area * b.shear_strength[k],
                                         b.kn_soft[k],
                                         b.ks_soft[k]};
      const auto o = bond::softening_bond_lane(in, dt);
      b.normal[k] = vec(o.n);
      b.shear_displacement[k] = vec(o.us);
      b.opening[k] = o.un;
      if (o.broken) {
        world::BondBreak rec;
        rec.time = world_.time + dt_;
        rec.step = world_.step + 1;
        rec.position = x[i] + o.aa * b.normal[k];
        rec.id_a = b.id_a[k];
        rec.id_b = b.id_b[k];
        rec.tensile = o.tensile;
        // The peak stresses the bond could carry (it carries none now): what a crack map
        // colours by, alongside the mode.
        rec.sigma = b.tensile_strength[k];
        rec.tau = b.shear_strength[k];
        rec.energy = o.released;
        rec.area = area;
        rec.type = b.type[k];
        breaks.push_back({static_cast<std::uint32_t>(k), rec});
        continue;  // no force: the bond is gone before its force acts
      }
      b.damage[k] = o.damage;
      b.shear_damage[k] = o.shear_damage;
      dissipated += o.dissipated;
      const Vec3 fb = vec(o.force_b);
      f[i] -= fb;
      tq[i] += vec(o.torque_a);
      const Vec3 tb = vec(o.torque_b);
      if (j < span.end) {
        f[j] += fb;
        tq[j] += tb;
      } else {
        span.f_over[j] += fb;
        span.t_over[j] += tb;
      }
      if (diag) {
        strain += o.stored;
        force_sum += fb.norm();
      }
      if (scaled) {
        // Gershgorin row sums of the bond's (undamaged) stiffness (see update_density_scaling):
        // the shear spring at the contact point resists the spin with lever arm R.
        const double kt = b.kn[k] + b.ks[k];
        ks_sum[i] += kt;
        ks_sum[j] += kt;
        kr_sum[i] += b.ks[k] * radius[i] * radius[i];
        kr_sum[j] += b.ks[k] * radius[j] * radius[j];
      }
    }
    tally_[t].bond_strain = strain;
    tally_[t].bond_force_sum = force_sum;
    tally_[t].bond_dissipated = dissipated;
  }
}

}  // namespace fragdem::engine
