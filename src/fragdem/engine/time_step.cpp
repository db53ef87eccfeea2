#include "fragdem/engine/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "fragdem/bond/parallel_bond.hpp"
#include "fragdem/contact/contact_model.hpp"

namespace fragdem::engine {

template <class Rolling>
static double rolling_step_ratio(Rolling, const contact::PairParams& pp) {
  if constexpr (Rolling::active) {
    return Rolling::critical_step_ratio(pp);
  } else {
    return 1.0;
  }
}

double critical_step(const world::World& world, const contact::PairTable& table) {
  const auto rolling = contact::choose_rolling(table);
  const auto& p = world.particles;
  const int nmat = table.size();
  // Materials that particles or walls can meet.
  std::vector<char> present(static_cast<std::size_t>(nmat), 0);
  for (int m : p.material) present[static_cast<std::size_t>(m)] = 1;
  for (const auto& w : world.walls) present[static_cast<std::size_t>(w.material)] = 1;
  double best = std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.fixed[i]) continue;
    const int mi = p.material[i];
    const auto& mat = world.materials[static_cast<std::size_t>(mi)];
    for (int mj = 0; mj < nmat; ++mj) {
      if (!present[static_cast<std::size_t>(mj)]) continue;
      const auto& pp = table(mi, mj);
      // The law's bound, shortened by a rolling spring stiffer than the normal one.
      const double t = contact::MixedLaw::critical_step(mat, p.radius[i], p.mass[i], pp);
      best = std::min(best,
                      t * std::visit([&](auto r) { return rolling_step_ratio(r, pp); }, rolling));
    }
  }
  // Bonds act in parallel with the contact of their two balls: sqrt(m / k) with the summed
  // normal stiffness for translation, and sqrt(I / k_rot) for rotation, where the bond's
  // bending stiffness kn I and its shear force's lever arm ks A a^2 resist a ball's spin
  // (a softening bond: k_nl, k_sl at the contact point, no moment).
  const auto& b = world.bonds;
  const bool softening = b.model == world::BondModel::kSoftening;
  for (std::size_t k = 0; k < b.size(); ++k) {
    const std::uint32_t i = p.slot_of(b.id_a[k]), j = p.slot_of(b.id_b[k]);
    const auto sec = softening ? bond::ParallelBondSection{1.0, 0.0, 0.0}
                               : bond::ParallelBondSection::of(b.radius[k]);
    const auto& pp = table(p.material[i], p.material[j]);
    const double r_eff = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
    const double k_contact =
        pp.law == world::LawKind::kLinear
            ? std::max(pp.kn + pp.kn_per_radius * r_eff, pp.ks + pp.ks_per_radius * r_eff)
            : 0.0;
    for (std::uint32_t s : {i, j}) {
      if (p.fixed[s]) continue;
      const double a = p.radius[s];
      const double kt = std::max(b.kn[k], b.ks[k]) * sec.area + k_contact;
      const double kr = b.ks[k] * sec.area * a * a + b.kn[k] * sec.inertia + b.ks[k] * sec.polar;
      best = std::min(best, std::sqrt(p.mass[s] / kt));
      if (kr > 0) best = std::min(best, std::sqrt(0.4 * p.mass[s] * a * a / kr));
    }
  }
  return best == std::numeric_limits<double>::max() ? 1e-6 : best;
}

}  // namespace fragdem::engine
