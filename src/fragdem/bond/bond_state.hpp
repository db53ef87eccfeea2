// What a bond's stored state means, for either bond model: the force it exerts now and the
// elastic energy it stores.  The bond store (world/bond_store.hpp) holds the columns; the
// physics of reading them is here, beside the laws (bond/parallel_bond.hpp,
// bond/softening_bond.hpp).
#pragma once
#include <algorithm>
#include <cstddef>

#include "fragdem/bond/parallel_bond.hpp"
#include "fragdem/world/bond_store.hpp"

namespace fragdem::bond {

// The force bond k exerts on its particle b as its state stands (a gets the opposite) [N].
//   parallel:  F_s - F_n n (the accumulated forces; F_n > 0 is tension)
//   softening: -((1 - D_s) k_sl u_s + (1 - D_n) k_nl max(u_n, 0) n)   (seed sec. 6.3.1)
inline Vec3 force_on_b(const world::BondStore& b, std::size_t k) {
  if (b.model == world::BondModel::kParallel) return b.fs[k] - b.fn[k] * b.normal[k];
  return -((1.0 - b.shear_damage[k]) * b.ks[k] * b.shear_displacement[k] +
           (1.0 - b.damage[k]) * b.kn[k] * std::max(b.opening[k], 0.0) * b.normal[k]);
}

// The elastic energy bond k stores [J].
//   parallel:  parallel_bond_energy (bond/parallel_bond.hpp)
//   softening: ((1 - D_n) k_nl max(u_n, 0)^2 + (1 - D_s) k_sl |u_s|^2) / 2
inline double stored_energy(const world::BondStore& b, std::size_t k) {
  if (b.model == world::BondModel::kParallel)
    return parallel_bond_energy(b.kn[k], b.ks[k], ParallelBondSection::of(b.radius[k]), b.fn[k],
                                b.fs[k], b.mn[k], b.ms[k]);
  const double u = std::max(b.opening[k], 0.0);
  return 0.5 * ((1.0 - b.damage[k]) * b.kn[k] * u * u +
                (1.0 - b.shear_damage[k]) * b.ks[k] * b.shear_displacement[k].squaredNorm());
}

}  // namespace fragdem::bond
