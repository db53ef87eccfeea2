#include "fragdem/genesis/void_spheres.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "fragdem/core/random.hpp"

namespace fragdem::genesis {

VoidSpheres void_spheres(std::span<const double> radii, std::span<const std::int32_t> labels,
                         double target_volume, std::uint64_t seed,
                         std::span<const std::uint8_t> spared) {
  if (radii.size() != labels.size())
    throw std::invalid_argument("void_spheres: radii and labels differ in length");
  if (!spared.empty() && spared.size() != radii.size())
    throw std::invalid_argument("void_spheres: radii and spared flags differ in length");
  if (!(target_volume >= 0) || !std::isfinite(target_volume))
    throw std::invalid_argument("void_spheres: target volume must be finite and >= 0");
  VoidSpheres out;
  out.target_volume = target_volume;
  out.is_deleted.assign(radii.size(), 0);
  std::vector<std::uint32_t> mortar;
  double mortar_volume = 0;
  const auto volume = [&](std::size_t i) {
    return 4.0 / 3.0 * std::numbers::pi * std::pow(radii[i], 3);
  };
  for (std::size_t i = 0; i < radii.size(); ++i) {
    if (labels[i] >= 0 || (!spared.empty() && spared[i])) continue;
    mortar.push_back(static_cast<std::uint32_t>(i));
    mortar_volume += volume(i);
  }
  if (mortar_volume < target_volume)
    throw std::runtime_error(
        "voids: the mortar spheres that may be deleted (not spared by a void clearance) hold " +
        std::to_string(mortar_volume) + " m^3, less than the void target " +
        std::to_string(target_volume) + " m^3");
  auto rng = random_stream(seed, "voids");
  const std::size_t n = mortar.size();
  for (std::size_t i = 0; i < n && out.deleted_volume < target_volume; ++i) {
    const auto j =
        i +
        std::min(static_cast<std::size_t>(uniform01(rng) * static_cast<double>(n - i)), n - i - 1);
    std::swap(mortar[i], mortar[j]);
    const double v = volume(mortar[i]);
    if (out.deleted_volume + v > target_volume &&
        out.deleted_volume + v - target_volume > target_volume - out.deleted_volume)
      break;
    out.deleted.push_back(mortar[i]);
    out.is_deleted[mortar[i]] = 1;
    out.deleted_volume += v;
  }
  return out;
}

}  // namespace fragdem::genesis
