#include "fragdem/io/wall_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace fragdem::io {

namespace {

// Two unit vectors completing `n` to a right-handed orthonormal frame.  Crossing with the
// axis least aligned with n keeps the construction well conditioned for any normal.
void tangents(const Vec3& n_in, Vec3& t1, Vec3& t2) {
  const Vec3 n = n_in.normalized();
  const Vec3 a = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  t1 = n.cross(a).normalized();
  t2 = n.cross(t1);
}

void close_polygon(WallMesh& mesh, std::int32_t wall_index) {
  mesh.offsets.push_back(static_cast<std::int64_t>(mesh.connectivity.size()));
  mesh.wall_of_cell.push_back(wall_index);
}

Vec3 on_circle(const Vec3& centre, const Vec3& t1, const Vec3& t2, double r, int k) {
  const double a = 2.0 * std::numbers::pi * k / kWallMeshSegments;
  return centre + r * (std::cos(a) * t1 + std::sin(a) * t2);
}

}  // namespace

void append_wall_mesh(const world::Wall& wall, std::int32_t wall_index, double plane_half_size,
                      WallMesh& mesh) {
  Vec3 t1, t2;
  tangents(wall.normal, t1, t2);
  const auto base = static_cast<std::int64_t>(mesh.points.size());
  switch (wall.shape) {
    case world::WallShape::kPlane: {
      const double h = plane_half_size;
      mesh.points.push_back(wall.point - h * t1 - h * t2);
      mesh.points.push_back(wall.point + h * t1 - h * t2);
      mesh.points.push_back(wall.point + h * t1 + h * t2);
      mesh.points.push_back(wall.point - h * t1 + h * t2);
      for (int k = 0; k < 4; ++k) mesh.connectivity.push_back(base + k);
      close_polygon(mesh, wall_index);
      break;
    }
    case world::WallShape::kDisk: {
      for (int k = 0; k < kWallMeshSegments; ++k) {
        mesh.points.push_back(on_circle(wall.point, t1, t2, wall.radius, k));
        mesh.connectivity.push_back(base + k);
      }
      close_polygon(mesh, wall_index);
      break;
    }
    case world::WallShape::kCylinder: {
      const Vec3 top = wall.point + wall.height * wall.normal.normalized();
      for (int k = 0; k < kWallMeshSegments; ++k) {
        mesh.points.push_back(on_circle(wall.point, t1, t2, wall.radius, k));
        mesh.points.push_back(on_circle(top, t1, t2, wall.radius, k));
      }
      // Quad k joins the bottom/top pair k to the pair k+1 (wrapping round).
      for (int k = 0; k < kWallMeshSegments; ++k) {
        const std::int64_t b0 = base + 2 * k;
        const std::int64_t b1 = base + 2 * ((k + 1) % kWallMeshSegments);
        mesh.connectivity.insert(mesh.connectivity.end(), {b0, b1, b1 + 1, b0 + 1});
        close_polygon(mesh, wall_index);
      }
      break;
    }
  }
}

WallMesh build_wall_mesh(const std::vector<world::Wall>& walls, double plane_half_size) {
  WallMesh mesh;
  for (std::size_t k = 0; k < walls.size(); ++k) {
    append_wall_mesh(walls[k], static_cast<std::int32_t>(k), plane_half_size, mesh);
  }
  return mesh;
}

double plane_patch_half_size(const world::ParticleStore& particles,
                             const std::vector<world::Wall>& walls) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Vec3 lo = Vec3::Constant(kInf), hi = Vec3::Constant(-kInf);
  for (std::size_t i = 0; i < particles.size(); ++i) {
    lo = lo.cwiseMin(particles.x[i] - Vec3::Constant(particles.radius[i]));
    hi = hi.cwiseMax(particles.x[i] + Vec3::Constant(particles.radius[i]));
  }
  // Without particles, the bounded walls (platens, cells) give the scale of the setup.
  for (const auto& w : walls) {
    if (w.shape == world::WallShape::kPlane) continue;
    const Vec3 r = Vec3::Constant(w.radius);
    const Vec3 top = w.point + (w.shape == world::WallShape::kCylinder ? w.height : 0.0) * w.normal;
    lo = lo.cwiseMin(w.point - r).cwiseMin(top - r);
    hi = hi.cwiseMax(w.point + r).cwiseMax(top + r);
  }
  if (!(lo.x() <= hi.x())) return 1.0;
  // The farthest box corner from a plane's point bounds the distance of every projected
  // corner, so a square of that half-size (which contains that disk) covers the box.
  double h = 0;
  for (const auto& w : walls) {
    if (w.shape != world::WallShape::kPlane) continue;
    for (int c = 0; c < 8; ++c) {
      const Vec3 corner((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(),
                        (c & 4) ? hi.z() : lo.z());
      h = std::max(h, (corner - w.point).norm());
    }
  }
  return h > 0 ? h : std::max((hi - lo).norm(), 1e-3);
}

}  // namespace fragdem::io
