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

template <class... Lists>
std::vector<Param<world::Material>> concatenate(const Lists&... lists) {
  std::vector<Param<world::Material>> out;
  (out.insert(out.end(), std::begin(lists), std::end(lists)), ...);
  return out;
}

template <std::size_t... I>
std::vector<Param<world::Material>> rolling_params(std::index_sequence<I...>) {
  std::vector<Param<world::Material>> out;
  (out.insert(out.end(), std::variant_alternative_t<I, RollingModels>::params.begin(),
              std::variant_alternative_t<I, RollingModels>::params.end()),
   ...);
  return out;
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
  static const std::vector<Param<world::Material>> all = [] {
    auto out = concatenate(kDensity, kHertzMindlinParams, kLinearParams, kCoulombSpringParams,
                           kViscousDampingParams);
    const auto rolling =
        rolling_params(std::make_index_sequence<std::variant_size_v<RollingModels>>());
    out.insert(out.end(), rolling.begin(), rolling.end());
    out.insert(out.end(), std::begin(kLocalDamping), std::end(kLocalDamping));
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

std::size_t history_stride(const PairTable& table) {
  return std::visit([](auto r) { return ContactModel<MixedLaw, decltype(r)>::history_size; },
                    choose_rolling(table));
}

void mix_submodels(const world::Material& a, const world::Material& b, PairParams& p) {
  ViscousDamping::mix(p);
  mix_rolling(a, b, p, std::make_index_sequence<std::variant_size_v<RollingModels>>());
}

}  // namespace fragdem::contact
