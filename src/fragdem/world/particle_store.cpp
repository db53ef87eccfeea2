#include "fragdem/world/particle_store.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace fragdem::world {

double ParticleStore::solid_volume() const {
  double v = 0;
  for (double r : radius) v += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  return v;
}

void ParticleStore::reserve(std::size_t n) {
  id.reserve(n);
  x.reserve(n);
  v.reserve(n);
  w.reserve(n);
  f.reserve(n);
  torque.reserve(n);
  f_contact.reserve(n);
  radius.reserve(n);
  mass.reserve(n);
  inv_mass.reserve(n);
  inv_inertia.reserve(n);
  material.reserve(n);
  fixed.reserve(n);
  cluster.reserve(n);
  generation.reserve(n);
}

std::uint32_t ParticleStore::add(const ParticleInit& p) {
  const std::uint32_t new_id = next_id_++;
  id.push_back(new_id);
  x.push_back(p.position);
  v.push_back(p.velocity);
  w.push_back(p.angular_velocity);
  f.push_back(Vec3::Zero());
  torque.push_back(Vec3::Zero());
  f_contact.push_back(Vec3::Zero());
  radius.push_back(p.radius);
  mass.push_back(0);
  inv_mass.push_back(0);
  inv_inertia.push_back(0);
  material.push_back(p.material);
  fixed.push_back(p.fixed ? 1 : 0);
  cluster.push_back(-1);
  generation.push_back(0);
  set_mass_from_density(size() - 1, p.density);
  slot_.resize(next_id_, std::numeric_limits<std::uint32_t>::max());
  slot_[new_id] = static_cast<std::uint32_t>(size() - 1);
  return new_id;
}

void ParticleStore::set_mass_from_density(std::size_t i, double density) {
  const double r = radius[i];
  const double m = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  mass[i] = m;
  inv_mass[i] = fixed[i] ? 0.0 : 1.0 / m;
  inv_inertia[i] = fixed[i] ? 0.0 : 1.0 / (0.4 * m * r * r);
}

template <class T>
static void apply_order(std::vector<T>& a, std::span<const std::uint32_t> order) {
  std::vector<T> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = a[order[k]];
  a.swap(out);
}

void ParticleStore::permute(std::span<const std::uint32_t> order) {
  apply_order(id, order);
  apply_order(x, order);
  apply_order(v, order);
  apply_order(w, order);
  apply_order(f, order);
  apply_order(torque, order);
  apply_order(f_contact, order);
  apply_order(radius, order);
  apply_order(mass, order);
  apply_order(inv_mass, order);
  apply_order(inv_inertia, order);
  apply_order(material, order);
  apply_order(fixed, order);
  apply_order(cluster, order);
  apply_order(generation, order);
  rebuild_slot_map();
}

std::size_t ParticleStore::remove(std::span<const std::uint8_t> flag) {
  std::vector<std::uint32_t> keep;
  keep.reserve(size());
  for (std::uint32_t k = 0; k < size(); ++k)
    if (!flag[k]) keep.push_back(k);
  const std::size_t removed = size() - keep.size();
  if (removed > 0) permute(keep);  // a gather of the kept slots; rebuilds the slot map
  return removed;
}

void ParticleStore::restore_slot_map(std::uint32_t next_id) {
  next_id_ = next_id;
  slot_.assign(next_id_, std::numeric_limits<std::uint32_t>::max());
  rebuild_slot_map();
}

void ParticleStore::rebuild_slot_map() {
  std::fill(slot_.begin(), slot_.end(), std::numeric_limits<std::uint32_t>::max());
  for (std::size_t k = 0; k < id.size(); ++k) slot_[id[k]] = static_cast<std::uint32_t>(k);
}

}  // namespace fragdem::world
