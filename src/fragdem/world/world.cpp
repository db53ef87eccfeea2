#include "fragdem/world/world.hpp"

namespace fragdem::world {

int World::material_index(const std::string& name) const {
  for (std::size_t i = 0; i < materials.size(); ++i)
    if (materials[i].name == name) return static_cast<int>(i);
  return -1;
}

int World::wall_index(const std::string& name) const {
  for (std::size_t i = 0; i < walls.size(); ++i)
    if (walls[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace fragdem::world
