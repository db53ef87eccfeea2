#include "fragdem/engine/contact_snapshot.hpp"

#include <stdexcept>

#include "fragdem/bond/bond_state.hpp"

namespace fragdem::engine {

ParticleContacts gather_particle_contacts(const Engine& engine,
                                          std::span<const std::uint8_t> include) {
  if (!engine.contact_forces_current())
    throw std::logic_error("gather_particle_contacts: the last step did not record contact forces");
  const auto& world = engine.world();
  const auto& p = world.particles;
  const std::size_t n = p.size();
  auto wanted = [&](std::size_t i) { return include.empty() || include[i] != 0; };
  const auto& pl = engine.neighbors().pairs;
  const auto& wl = engine.neighbors().wall_pairs;
  const auto& pf = engine.pair_force();
  const auto& wf = engine.wall_force();
  const auto& b = world.bonds;

  // Two passes: count, then fill (no per-contact allocation).
  std::vector<std::uint32_t> count(n + 1, 0);
  for (std::size_t i = 0; i + 1 < pl.offset.size(); ++i)
    for (std::uint32_t k = pl.offset[i]; k < pl.offset[i + 1]; ++k) {
      if (pf[k].squaredNorm() == 0) continue;
      const std::uint32_t j = pl.partner[k];
      if (wanted(i)) ++count[i];
      if (wanted(j)) ++count[j];
    }
  for (std::size_t k = 0; k < wl.size(); ++k)
    if (wf[k].squaredNorm() != 0 && wanted(wl.particle[k])) ++count[wl.particle[k]];
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (wanted(b.slot_a[k])) ++count[b.slot_a[k]];
    if (wanted(b.slot_b[k])) ++count[b.slot_b[k]];
  }
  ParticleContacts out;
  out.offset.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) out.offset[i + 1] = out.offset[i] + count[i];
  out.contacts.resize(out.offset[n]);
  std::vector<std::uint32_t> fill(out.offset.begin(), out.offset.end() - 1);

  for (std::size_t i = 0; i + 1 < pl.offset.size(); ++i)
    for (std::uint32_t k = pl.offset[i]; k < pl.offset[i + 1]; ++k) {
      if (pf[k].squaredNorm() == 0) continue;
      const std::uint32_t j = pl.partner[k];
      const Vec3 d = p.x[j] - p.x[i];
      const double dist = d.norm();
      const double overlap = p.radius[i] + p.radius[j] - dist;
      const Vec3 nrm = d / dist;
      const Vec3 point = p.x[i] + (p.radius[i] - 0.5 * overlap) * nrm;
      if (wanted(i)) out.contacts[fill[i]++] = {point, -pf[k]};
      if (wanted(j)) out.contacts[fill[j]++] = {point, pf[k]};
    }
  for (std::size_t k = 0; k < wl.size(); ++k) {
    const std::uint32_t i = wl.particle[k];
    if (wf[k].squaredNorm() == 0 || !wanted(i)) continue;
    const auto geo = world.walls[wl.wall[k]].probe(p.x[i], p.radius[i], 0.0);
    const Vec3 point =
        geo ? Vec3(p.x[i] - (p.radius[i] - 0.5 * geo->overlap) * geo->normal) : p.x[i];
    out.contacts[fill[i]++] = {point, wf[k]};
  }
  for (std::size_t k = 0; k < b.size(); ++k) {
    const std::uint32_t i = b.slot_a[k], j = b.slot_b[k];
    const Vec3 nrm = b.normal[k];
    const double dist = (p.x[j] - p.x[i]).norm();
    const Vec3 point = p.x[i] + 0.5 * (dist + p.radius[i] - p.radius[j]) * nrm;
    const Vec3 force_b = bond::force_on_b(b, k);
    if (wanted(i)) out.contacts[fill[i]++] = {point, -force_b};
    if (wanted(j)) out.contacts[fill[j]++] = {point, force_b};
  }
  return out;
}

}  // namespace fragdem::engine
