#include "fragdem/contact/pair_table.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "fragdem/contact/contact_model.hpp"

namespace fragdem::contact {

using world::LawKind;

static double series(double a, double b) { return a + b > 0 ? a * b / (a + b) : 0.0; }

static double harmonic(double a, double b) { return a + b > 0 ? 2.0 * a * b / (a + b) : 0.0; }

PairParams mix(const world::Material& a, const world::Material& b) {
  PairParams p;
  p.friction = std::min(a.friction, b.friction);
  p.restitution = std::min(a.restitution, b.restitution);
  if (a.law == LawKind::kHertzMindlin && b.law == LawKind::kHertzMindlin) {
    p.law = LawKind::kHertzMindlin;
    p.e_star =
        1.0 / ((1 - a.poisson * a.poisson) / a.young + (1 - b.poisson * b.poisson) / b.young);
    p.g_star = 1.0 / ((2 - a.poisson) / a.shear_modulus + (2 - b.poisson) / b.shear_modulus);
  } else if (a.stiffness_from_moduli && b.stiffness_from_moduli) {
    p.law = LawKind::kLinear;
    p.kn_per_radius = 4.0 * harmonic(a.young, b.young);
    p.ks_per_radius = 4.0 * harmonic(a.shear_modulus, b.shear_modulus);
  } else if (a.stiffness_from_moduli || b.stiffness_from_moduli) {
    // One side's spring depends on its radius, the other's does not: their series has no
    // per-pair constant, and a silent guess would change the physics.  Only an
    // [[interaction]] with kn and ks can define the pair (checked by PairTable).
    p.law = LawKind::kLinear;
    p.undefined = true;
  } else {
    p.law = LawKind::kLinear;
    const double kna = a.law == LawKind::kLinear ? a.kn : a.young;
    const double knb = b.law == LawKind::kLinear ? b.kn : b.young;
    const double ksa = a.law == LawKind::kLinear ? a.ks : a.shear_modulus;
    const double ksb = b.law == LawKind::kLinear ? b.ks : b.shear_modulus;
    p.kn = series(kna, knb);
    p.ks = series(ksa, ksb);
  }
  mix_submodels(a, b, p);
  return p;
}

PairTable::PairTable(const world::World& world) : n_(world.materials.size()) {
  table_.resize(n_ * n_);
  for (std::size_t i = 0; i < n_; ++i)
    for (std::size_t j = 0; j < n_; ++j)
      table_[i * n_ + j] = mix(world.materials[i], world.materials[j]);
  for (const auto& o : world.overrides) {
    for (int flip = 0; flip < 2; ++flip) {
      const std::size_t i = static_cast<std::size_t>(flip ? o.material_b : o.material_a);
      const std::size_t j = static_cast<std::size_t>(flip ? o.material_a : o.material_b);
      PairParams& p = table_[i * n_ + j];
      if (o.friction >= 0) p.friction = o.friction;
      if (o.restitution >= 0) p.restitution = o.restitution;
      if (o.kn >= 0) p.kn = o.kn, p.kn_per_radius = 0;  // < 0: not overridden
      if (o.ks >= 0) p.ks = o.ks, p.ks_per_radius = 0;
      if (o.kn >= 0 && o.ks >= 0) p.undefined = false;
      if (o.rolling_friction >= 0) p.rolling_friction = o.rolling_friction;
      if (o.rolling_damping >= 0) p.rolling_damping = o.rolling_damping;
      ViscousDamping::mix(p);
    }
  }
  for (std::size_t i = 0; i < n_; ++i)
    for (std::size_t j = i; j < n_; ++j)
      if (table_[i * n_ + j].undefined)
        throw std::invalid_argument(
            "materials \"" + world.materials[i].name + "\" and \"" + world.materials[j].name +
            "\" define their linear stiffness differently (one from `young`, the other "
            "from `kn` or the hertz-mindlin law), so their contact stiffness is undefined; "
            "give both the same form, or an [[interaction]] with kn and ks for the pair");
}

bool PairTable::uniform_law(world::LawKind* law) const {
  if (table_.empty()) return true;
  const LawKind first = table_.front().law;
  for (const auto& p : table_)
    if (p.law != first) return false;
  *law = first;
  return true;
}

}  // namespace fragdem::contact
