// A contact model composed of sub-models, one per slot:
//   law        normal spring and the tangential stiffness it implies: HertzMindlin, Linear
//              (a material's `law`), or MixedLaw when a world mixes them
//   damping    ViscousDamping: dashpots set by the restitution (contact/viscous_damping.hpp)
//   tangential the Coulomb-limited spring (contact/coulomb_spring.hpp)
//   rolling    one of RollingModels: none, or a resistance to relative rotation
// The set of sub-models is closed: the engine picks the law and the rolling model once per
// step (choose_law, choose_rolling) and runs one force loop compiled for that combination,
// with no virtual call and no branch on the model per contact.
//
// A sub-model declares, beside its force:
//   params        the material parameters it reads (core/param_spec.hpp): keys, defaults, docs
//   mix           how two materials' parameters make the pair's (contact/pair_table.cpp)
//   history_size  the doubles of per-contact state it keeps (the list's history stride)
//   critical_step its bound on the time step (engine/time_step.cpp)
//   energy terms  stored energy (ledger.strain), dissipation by its limit (ledger.friction for
//                 sliding, ledger.rolling for rolling) and by its dashpots (ledger.viscous)
// How to add one: docs/architecture.md.
#pragma once
#include <cstddef>
#include <variant>

#include "fragdem/contact/contact_state.hpp"
#include "fragdem/contact/mixed_law.hpp"
#include "fragdem/contact/pair_table.hpp"
#include "fragdem/contact/rolling_resistance.hpp"
#include "fragdem/contact/rolling_slot.hpp"
#include "fragdem/contact/viscous_damping.hpp"
#include "fragdem/core/param_spec.hpp"

namespace fragdem::contact {

// The rolling sub-models, NoRolling first (the default when no pair asks for another).
using RollingModels = std::variant<NoRolling, ElasticPlasticRolling>;
using LawModels = std::variant<HertzMindlin, Linear, MixedLaw>;

template <class Law, class Rolling>
struct ContactModel {
  using law = Law;
  using rolling = Rolling;
  // History layout per contact: the tangential spring s [m], then the rolling model's state.
  static constexpr std::size_t kShear = 0;
  static constexpr std::size_t kRolling = 3;
  static constexpr std::size_t history_size = 3 + Rolling::history_size;

  [[gnu::always_inline]] static NormalResponse normal(const PairParams& p, double overlap,
                                                      double r_eff, double m_eff, double vn) {
    const ElasticResponse e = Law::elastic(p, overlap, r_eff);
    const auto d = ViscousDamping::coefficients(p, m_eff, e.stiffness);
    return {e.force, -d.eta_n * vn, e.strain_energy, e.stiffness, e.kt, d.eta_t, d.eta_n};
  }

  // The rolling model's moment; h is the contact's history, overlap - vn dt the last overlap.
  static RollingResult rolling_moment(const PairParams& p, double* h, const NormalResponse& nr,
                                      double fn, double overlap, double vn, double r_eff, double dt,
                                      const Vec3& n, const Vec3& w_rel, double inertia_eff) {
    const double before = overlap + vn * dt;
    const double s_before = before > 0 ? Law::elastic(p, before, r_eff).stiffness : 0.0;
    return Rolling::moment(
        p, h + kRolling,
        RollingInput{n, w_rel, dt, fn, r_eff, nr.stiffness, s_before, inertia_eff});
  }

  // The energy stored by the rolling spring of a contact now (read-only).
  static double rolling_strain(const PairParams& p, const double* h, const NormalResponse& nr,
                               double r_eff) {
    if constexpr (Rolling::active) {
      return Rolling::strain(p, h + kRolling, nr.stiffness, r_eff);
    } else {
      return 0.0;
    }
  }
};

// The law every pair of the table uses, or MixedLaw (also when `mixed` is asked for).
LawModels choose_law(const PairTable& table, bool mixed);

// The first rolling model after NoRolling that some pair of the table uses, else NoRolling.
RollingModels choose_rolling(const PairTable& table);

// Doubles of per-contact history a contact model with this rolling model keeps.
std::size_t history_stride(const RollingModels& rolling);

// Calls f.template operator()<ContactModel<Law, Rolling>>() for the chosen combination.
template <class F>
void visit_model(const LawModels& law, const RollingModels& rolling, F&& f) {
  std::visit(
      [&](auto l, auto r) { f.template operator()<ContactModel<decltype(l), decltype(r)>>(); }, law,
      rolling);
}

// Every numeric parameter of a [[material]], in documentation order: the density, then each
// sub-model's, then Cundall's local damping (a body force, engine.cpp).
ParamList<world::Material> material_params();

// Mixes every sub-model's parameters of two materials into `p` (after the law's).
void mix_submodels(const world::Material& a, const world::Material& b, PairParams& p);

}  // namespace fragdem::contact
