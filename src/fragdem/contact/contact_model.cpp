#include "fragdem/contact/contact_model.hpp"

#include <array>
#include <vector>

#include "fragdem/contact/coulomb_spring.hpp"

namespace fragdem::contact {

namespace {

// The material's own parameter, and its body damping (engine.cpp, body_forces).
constexpr Param<world::Material> kDensity[] = {
    {"density",
     &world::Material::density,
     dimension::kDensity,
     interval::kPositive,
     "Solid density.",
     {},
     true},
};
constexpr Param<world::Material> kLocalDamping[] = {
    {"local_damping",
     &world::Material::local_damping,
     dimension::kDimensionless,
     interval::kUnitClosedOpen,
     "Cundall's local non-viscous damping coefficient.",
     {},
     false,
     true},
};

using ParamVector = std::vector<Param<world::Material>>;

void append(ParamVector& out, ParamList<world::Material> list) {
  for (const auto& p : list) out.push_back(p);
}

template <std::size_t... I>
void append_rolling(ParamVector& out, std::index_sequence<I...>) {
  (append(out, std::variant_alternative_t<I, RollingModels>::params), ...);
}

template <std::size_t I = 1>
RollingModels first_used_rolling(const PairTable& table) {
  if constexpr (I == std::variant_size_v<RollingModels>) {
    return NoRolling{};
  } else {
    using R = std::variant_alternative_t<I, RollingModels>;
    for (int a = 0; a < table.size(); ++a)
      for (int b = 0; b < table.size(); ++b)
        if (R::used_by(table(a, b))) return R{};
    return first_used_rolling<I + 1>(table);
  }
}

template <std::size_t... I>
void mix_rolling(const world::Material& a, const world::Material& b, PairParams& p,
                 std::index_sequence<I...>) {
  (std::variant_alternative_t<I, RollingModels>::mix(a, b, p), ...);
}

}  // namespace

ParamList<world::Material> material_params() {
  static const ParamVector all = [] {
    ParamVector out;
    for (ParamList<world::Material> list :
         {ParamList<world::Material>(kDensity), ParamList<world::Material>(kHertzMindlinParams),
          ParamList<world::Material>(kLinearParams),
          ParamList<world::Material>(kCoulombSpringParams),
          ParamList<world::Material>(kViscousDampingParams)})
      append(out, list);
    append_rolling(out, std::make_index_sequence<std::variant_size_v<RollingModels>>());
    append(out, kLocalDamping);
    return out;
  }();
  return all;
}

LawModels choose_law(const PairTable& table, bool mixed) {
  world::LawKind law{};
  if (mixed || !table.uniform_law(&law)) return MixedLaw{};
  if (law == world::LawKind::kLinear) return Linear{};
  return HertzMindlin{};
}

RollingModels choose_rolling(const PairTable& table) { return first_used_rolling(table); }

std::size_t history_stride(const RollingModels& rolling) {
  return std::visit([](auto r) { return ContactModel<MixedLaw, decltype(r)>::history_size; },
                    rolling);
}

void mix_submodels(const world::Material& a, const world::Material& b, PairParams& p) {
  ViscousDamping::mix(p);
  mix_rolling(a, b, p, std::make_index_sequence<std::variant_size_v<RollingModels>>());
}

}  // namespace fragdem::contact
