#include "fragdem/world/bond_store.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "fragdem/world/particle_store.hpp"

namespace fragdem::world {

void BondStore::reserve(std::size_t n) {
  for_each_column([n](const char*, auto& v) { v.reserve(n); });
}

void BondStore::add(std::uint32_t a, std::uint32_t b, const BondParams& p, const Vec3& d) {
  if (a == b) throw std::invalid_argument("a bond needs two different particles");
  if (empty()) model = p.model;
  if (p.model != model)
    throw std::invalid_argument("parallel and softening bonds cannot be mixed in one model");
  ++revision_;
  id_a.push_back(a);
  id_b.push_back(b);
  slot_a.push_back(a);
  slot_b.push_back(b);
  radius.push_back(p.radius);
  kn.push_back(p.kn);
  ks.push_back(p.ks);
  tensile_strength.push_back(p.tensile_strength);
  shear_strength.push_back(p.shear_strength);
  type.push_back(p.type);
  normal.push_back(d.normalized());
  if (model == BondModel::kParallel) {
    fn.push_back(0.0);
    mn.push_back(0.0);
    fs.push_back(Vec3::Zero());
    ms.push_back(Vec3::Zero());
    rest_length.push_back(d.norm());
  } else {
    kn_soft.push_back(p.kn_soft);
    ks_soft.push_back(p.ks_soft);
    damage.push_back(0.0);
    shear_damage.push_back(0.0);
    opening.push_back(0.0);
    shear_displacement.push_back(Vec3::Zero());
    contact_shear.push_back(p.contact_shear ? 1 : 0);
  }
}

namespace {
// Applies a gather `order` (new k <- old order[k]) to one array; the arrays of the other
// model are empty and stay so.
template <class T>
void gather(std::vector<T>& v, const std::vector<std::uint32_t>& order) {
  if (v.empty()) return;
  std::vector<T> out;
  out.reserve(order.size());
  for (std::uint32_t k : order) out.push_back(v[k]);
  v.swap(out);
}
}  // namespace

void BondStore::remove(std::span<const std::uint8_t> flag) {
  std::vector<std::uint32_t> keep;
  keep.reserve(size());
  for (std::uint32_t k = 0; k < size(); ++k)
    if (!flag[k]) keep.push_back(k);
  if (keep.size() == size()) return;
  ++revision_;
  for_each_column([&keep](const char*, auto& v) { gather(v, keep); });
}

void BondStore::refresh_slots(const ParticleStore& p) {
  ++revision_;
  const std::size_t n = size();
  bool sorted = true;
  for (std::size_t k = 0; k < n; ++k) {
    std::uint32_t sa = p.slot_of(id_a[k]), sb = p.slot_of(id_b[k]);
    // The frame of the stored force is from a to b: swapping the ends flips the normal and
    // the sense of every stored quantity acting on b.
    if (sa > sb) {
      std::swap(sa, sb);
      std::swap(id_a[k], id_b[k]);
      normal[k] = -normal[k];
      if (model == BondModel::kParallel) {
        fs[k] = -fs[k];
        ms[k] = -ms[k];
        // mn: a twist about n on b equals the twist about -n on a, unchanged
      } else {
        shear_displacement[k] = -shear_displacement[k];  // of b relative to a
      }
    }
    slot_a[k] = sa;
    slot_b[k] = sb;
    if (k > 0 && (slot_a[k - 1] > sa || (slot_a[k - 1] == sa && slot_b[k - 1] > sb)))
      sorted = false;
  }
  if (sorted) return;
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) {
    return slot_a[x] != slot_a[y] ? slot_a[x] < slot_a[y] : slot_b[x] < slot_b[y];
  });
  for_each_column([&order](const char*, auto& v) { gather(v, order); });
}

BondParams BondStore::params(std::size_t k) const {
  BondParams p;
  p.model = model;
  p.radius = radius[k];
  p.kn = kn[k];
  p.ks = ks[k];
  p.tensile_strength = tensile_strength[k];
  p.shear_strength = shear_strength[k];
  p.type = type[k];
  if (model == BondModel::kSoftening) {
    p.kn_soft = kn_soft[k];
    p.ks_soft = ks_soft[k];
    p.contact_shear = contact_shear[k] != 0;
  }
  return p;
}

void BondStore::add_copy(const BondStore& src, std::size_t k, std::uint32_t a, std::uint32_t b,
                         const Vec3& d, const BondParams* params) {
  if (params && params->model != src.model)
    throw std::invalid_argument("a bond copied with new properties keeps its model");
  add(a, b, params ? *params : src.params(k), d);
  const std::size_t n = size() - 1;
  normal[n] = src.normal[k];
  if (model == BondModel::kSoftening) {
    damage[n] = src.damage[k];
    shear_damage[n] = src.shear_damage[k];
    opening[n] = src.opening[k];
    shear_displacement[n] = src.shear_displacement[k];
  } else {
    rest_length[n] = src.rest_length[k];
    fn[n] = src.fn[k];
    mn[n] = src.mn[k];
    fs[n] = src.fs[k];
    ms[n] = src.ms[k];
  }
}

}  // namespace fragdem::world
