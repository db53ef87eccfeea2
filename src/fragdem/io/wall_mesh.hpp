// Surface meshes of walls, for drawing them (walls_*.vtp).  Contact never uses these: the
// contact geometry is exact (world/wall.hpp); the meshes only have to look right.
//   plane    -> one square patch of half-size `plane_half_size` centred on the wall point
//   disk     -> one polygon of kWallMeshSegments sides
//   cylinder -> a tube of kWallMeshSegments quads from the base centre along the axis
#pragma once
#include <cstdint>
#include <vector>

#include "fragdem/core/vec3.hpp"
#include "fragdem/world/particle_store.hpp"
#include "fragdem/world/wall.hpp"

namespace fragdem::io {

inline constexpr int kWallMeshSegments = 48;

struct WallMesh {
  std::vector<Vec3> points;                // [m]
  std::vector<std::int64_t> connectivity;  // point indices of all polygons, concatenated
  std::vector<std::int64_t> offsets;       // end of each polygon in `connectivity`
  std::vector<std::int32_t> wall_of_cell;  // index into the wall list, per polygon
};

// Appends the polygons of `wall` (index `wall_index`) to `mesh`.
void append_wall_mesh(const world::Wall& wall, std::int32_t wall_index, double plane_half_size,
                      WallMesh& mesh);

[[nodiscard]] WallMesh build_wall_mesh(const std::vector<world::Wall>& walls,
                                       double plane_half_size);

// A plane patch half-size that covers the bounding box of the particles (with their radii)
// seen from every plane wall's point, so planes are drawn as large as the specimen.
// Falls back to the extent of the bounded walls, then to 1 m, when there is nothing to cover.
[[nodiscard]] double plane_patch_half_size(const world::ParticleStore& particles,
                                           const std::vector<world::Wall>& walls);

}  // namespace fragdem::io
