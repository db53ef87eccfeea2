#include "fragdem/lab/random_fill_generator.hpp"

#include <fmt/format.h>

#include <string>

#include "fragdem/core/random.hpp"
#include "fragdem/genesis/random_fill.hpp"

namespace fragdem::lab {

std::optional<ScenarioIssue> add_random_fill(world::World& w, const io::RandomFillGenerator& g,
                                             std::uint64_t seed, int index) {
  // One stream per entry, as for the lattice jitter: two fills of one scenario are independent,
  // and a fill does not change when entries after it are added.
  const std::uint64_t entry_seed = mix_seed(seed ^ hash_name("generate." + std::to_string(index)));
  // The reader validated region, sizes, target and options, so this does not throw.
  const genesis::RandomFillResult fill =
      genesis::random_fill(g.region, g.sizes, g.target, g.options, entry_seed);
  const std::string key = fmt::format("generate[{}]", index);
  if (fill.failed > 0) {
    const std::size_t drawn = fill.centres.size() + fill.failed;
    return ScenarioIssue{
        g.where, key,
        fmt::format("random fill placed {} of {} grains: {} found no free position in {} tries "
                    "each (solid fraction reached {:.3f} of the region); expected every grain to "
                    "fit: make the region taller, ask for fewer grains (count or solid_fraction), "
                    "or raise max_attempts",
                    fill.centres.size(), drawn, fill.failed, g.options.max_attempts,
                    fill.solid_fraction)};
  }
  const int mat = w.material_index(g.material);
  const double density = w.materials[static_cast<std::size_t>(mat)].density;
  for (std::size_t i = 0; i < fill.centres.size(); ++i)
    w.particles.add(
        {fill.radii[i], fill.centres[i], g.velocity, Vec3::Zero(), mat, false, density});
  return std::nullopt;
}

}  // namespace fragdem::lab
