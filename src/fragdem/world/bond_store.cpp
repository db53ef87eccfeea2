#include "fragdem/world/bond_store.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "fragdem/world/particle_store.hpp"

namespace fragdem::world {

void BondStore::reserve(std::size_t n) {
  for (auto* v : {&id_a, &id_b, &slot_a, &slot_b}) v->reserve(n);
  for (auto* v : {&radius, &kn, &ks, &tensile_strength, &shear_strength, &rest_length, &fn, &mn}) v->reserve(n);
  for (auto* v : {&fs, &ms, &normal}) v->reserve(n);
  type.reserve(n);
}

void BondStore::add(std::uint32_t a, std::uint32_t b, const ParallelBondParams& p, const Vec3& d) {
  if (a == b) throw std::invalid_argument("a bond needs two different particles");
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
  fn.push_back(0.0);
  mn.push_back(0.0);
  fs.push_back(Vec3::Zero());
  ms.push_back(Vec3::Zero());
  normal.push_back(d.normalized());
  rest_length.push_back(d.norm());
}

namespace {
// Applies a gather `order` (new k <- old order[k]) to one array.
template <class T>
void gather(std::vector<T>& v, const std::vector<std::uint32_t>& order) {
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
  gather(id_a, keep), gather(id_b, keep), gather(slot_a, keep), gather(slot_b, keep);
  gather(radius, keep), gather(kn, keep), gather(ks, keep);
  gather(tensile_strength, keep), gather(shear_strength, keep), gather(type, keep), gather(rest_length, keep);
  gather(fn, keep), gather(mn, keep), gather(fs, keep), gather(ms, keep), gather(normal, keep);
}

void BondStore::refresh_slots(const ParticleStore& p) {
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
      fs[k] = -fs[k];
      ms[k] = -ms[k];
      mn[k] = mn[k];  // a twist about n on b equals the twist about -n on a: unchanged
    }
    slot_a[k] = sa;
    slot_b[k] = sb;
    if (k > 0 && (slot_a[k - 1] > sa || (slot_a[k - 1] == sa && slot_b[k - 1] > sb))) sorted = false;
  }
  if (sorted) return;
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) {
    return slot_a[x] != slot_a[y] ? slot_a[x] < slot_a[y] : slot_b[x] < slot_b[y];
  });
  gather(id_a, order), gather(id_b, order), gather(slot_a, order), gather(slot_b, order);
  gather(radius, order), gather(kn, order), gather(ks, order);
  gather(tensile_strength, order), gather(shear_strength, order), gather(type, order), gather(rest_length, order);
  gather(fn, order), gather(mn, order), gather(fs, order), gather(ms, order), gather(normal, order);
}

}  // namespace fragdem::world
