#include "fragdem/genesis/hcp_cluster.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fragdem::genesis {

namespace {

void validate(const HcpClusterSpec& s) {
  if (!(s.ball_radius > 0) || !std::isfinite(s.ball_radius)) {
    throw std::invalid_argument("hcp_cluster: ball_radius must be finite and > 0");
  }
  if (!(s.diameter > 0) || !std::isfinite(s.diameter)) {
    throw std::invalid_argument("hcp_cluster: diameter must be finite and > 0");
  }
  if (!(s.flatten >= 0 && s.flatten < 1)) {
    throw std::invalid_argument("hcp_cluster: flatten must lie in [0, 1)");
  }
  if (!std::isfinite(s.layer_angle) || !s.center.allFinite()) {
    throw std::invalid_argument("hcp_cluster: layer_angle and center must be finite");
  }
}

}  // namespace

std::vector<Vec3> hcp_cluster(const HcpClusterSpec& spec) {
  validate(spec);
  const double r = spec.ball_radius;
  const double tol = 1e-9 * r;
  // Centres may lie up to reach from the centre (ball wholly inside the sphere) and up to
  // half_height from the mid plane (ball wholly between the flattening planes).
  const double reach = spec.diameter / 2 - r + tol;
  const double half_height = (1 - spec.flatten) * spec.diameter / 2 - r + tol;
  std::vector<Vec3> out;
  if (reach < 0 || half_height < 0) return out;

  const double row = std::sqrt(3.0) * r;            // spacing of rows along y within a layer
  const double layer = 2 * r * std::sqrt(2.0 / 3);  // h: spacing of basal layers along z
  const double cos_t = std::cos(spec.layer_angle);
  const double sin_t = std::sin(spec.layer_angle);

  // Enumerate lattice sites within `reach` of the origin in the unrotated frame; the rotation
  // about x preserves that distance, so only the flattening test needs rotated coordinates.
  const int k_max = static_cast<int>(std::floor(reach / layer)) + 1;
  const int j_max = static_cast<int>(std::floor(reach / row)) + 2;
  for (int k = -k_max; k <= k_max; ++k) {
    const bool b_layer = (k % 2) != 0;
    const double off_x = b_layer ? r : 0.0;
    const double off_y = b_layer ? r / std::sqrt(3.0) : 0.0;
    const double z = k * layer;
    for (int j = -j_max; j <= j_max; ++j) {
      const double y = j * row + off_y;
      const double x0 = j * r + off_x;  // x of site i = 0 in row j
      const int i_lo = static_cast<int>(std::floor((-reach - x0) / (2 * r))) - 1;
      const int i_hi = static_cast<int>(std::ceil((reach - x0) / (2 * r))) + 1;
      for (int i = i_lo; i <= i_hi; ++i) {
        const Vec3 p(x0 + 2 * r * i, y, z);
        if (p.norm() > reach) continue;
        const Vec3 q(p.x(), cos_t * p.y() - sin_t * p.z(), sin_t * p.y() + cos_t * p.z());
        if (std::abs(q.z()) > half_height) continue;
        out.push_back(spec.center + q);
      }
    }
  }
  // Every site is distinct, so this lexicographic order is total and reproducible.
  std::sort(out.begin(), out.end(), [](const Vec3& a, const Vec3& b) {
    if (a.z() != b.z()) return a.z() < b.z();
    if (a.y() != b.y()) return a.y() < b.y();
    return a.x() < b.x();
  });
  return out;
}

}  // namespace fragdem::genesis
