#include "fragdem/world/wall.hpp"

#include <cmath>

namespace fragdem::world {

std::optional<WallContactGeometry> Wall::probe(const Vec3& c, double r, double reach) const {
  switch (shape) {
    case WallShape::kPlane: {
      // One-sided: particles live on the +normal side.
      const double d = (c - point).dot(normal);
      const double overlap = r - d;
      if (overlap < -reach) return std::nullopt;
      return WallContactGeometry{overlap, normal, c - d * normal};
    }
    case WallShape::kDisk: {
      // Two-sided finite disk: the nearest point of the disk to the centre.
      const double d = (c - point).dot(normal);
      Vec3 in_plane = (c - point) - d * normal;
      const double rho = in_plane.norm();
      if (one_sided && d < 0) {
        if (rho > radius) return std::nullopt;  // behind the disk and beside it: no contact
        return WallContactGeometry{r - d, normal, point + in_plane};
      }
      Vec3 nearest = point + in_plane;
      if (rho > radius) nearest = point + in_plane * (radius / rho);
      Vec3 gap = c - nearest;
      const double dist = gap.norm();
      const double overlap = r - dist;
      if (overlap < -reach || dist == 0.0) return std::nullopt;
      return WallContactGeometry{overlap, gap / dist, nearest};
    }
    case WallShape::kCylinder: {
      // Contact on the inside of the lateral surface, between the base and base + height.
      const double h = (c - point).dot(normal);
      if (h < -r - reach || h > height + r + reach) return std::nullopt;
      Vec3 radial = (c - point) - h * normal;
      const double rho = radial.norm();
      const double overlap = rho + r - radius;
      if (overlap < -reach) return std::nullopt;
      Vec3 out = rho > 0 ? Vec3(radial / rho) : Vec3(normal.unitOrthogonal());
      return WallContactGeometry{overlap, -out, point + h * normal + radius * out};
    }
  }
  return std::nullopt;
}

}  // namespace fragdem::world
