#include "fragdem/measure/shielding_layout.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "fragdem/core/random.hpp"

namespace fragdem::measure {
namespace {

constexpr int kMaxAttemptsPerWall = 100000;

// Seed table 3.2, read column by column (increasing N1 x N2).
// clang-format off
constexpr std::array<std::pair<int, int>, 18> kTable32 = {{
    {4, 1}, {8, 1}, {10, 1}, {12, 1}, {15, 1}, {6, 3}, {8, 3}, {10, 3}, {12, 3},  // left column
    {8, 5}, {15, 3}, {10, 5}, {8, 7}, {12, 5}, {10, 7}, {15, 5}, {12, 7}, {15, 7},  // right column
}};
// clang-format on

ShieldingWall tangent_wall(const Vec3& u, double grain_radius, const Vec3& grain_center) {
  return {grain_center + grain_radius * u, -u};
}

// Angle between two directions, accurate also for nearly parallel ones (unlike acos of the dot).
double angle_between(const Vec3& p, const Vec3& q) {
  return std::atan2(p.cross(q).norm(), p.dot(q));
}

// Uniform in [-1, 1) from the top 53 bits of one draw: the same numbers on every standard library.
double uniform_pm1(std::mt19937_64& g) {
  return 2.0 * static_cast<double>(g() >> 11) * 0x1p-53 - 1.0;
}

// Marsaglia (1972): (x1, x2) uniform in the unit disk, s = x1^2 + x2^2, gives the uniform point
// (2 x1 sqrt(1 - s), 2 x2 sqrt(1 - s), 1 - 2 s) on the unit sphere.
Vec3 uniform_direction(std::mt19937_64& g) {
  for (;;) {
    const double x1 = uniform_pm1(g);
    const double x2 = uniform_pm1(g);
    const double s = x1 * x1 + x2 * x2;
    if (s >= 1.0 || s == 0.0) continue;
    const double t = 2.0 * std::sqrt(1.0 - s);
    return {x1 * t, x2 * t, 1.0 - 2.0 * s};
  }
}

void require_positive(double value, const char* what) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw std::invalid_argument(
        fmt::format("shielding layout: {} must be positive, got {}", what, value));
}

}  // namespace

double shielding_separation_angle(double wall_radius, double grain_radius) {
  return 2.0 * std::atan(wall_radius / grain_radius);
}

std::vector<ShieldingWall> symmetric_shielding(int n1, int n2, double grain_radius,
                                               Vec3 grain_center) {
  if (n1 < 1) throw std::invalid_argument(fmt::format("symmetric shielding: n1 = {} < 1", n1));
  if (n2 < 1 || n2 % 2 == 0 || n2 > 11)
    throw std::invalid_argument(
        fmt::format("symmetric shielding: n2 = {} must be odd in [1, 11] (circles 15 deg apart, "
                    "|lat| < 90 deg)",
                    n2));
  require_positive(grain_radius, "grain radius");
  std::vector<ShieldingWall> walls;
  walls.reserve(static_cast<std::size_t>(n1) * static_cast<std::size_t>(n2));
  const int half = (n2 - 1) / 2;
  for (int k = -half; k <= half; ++k) {
    const double lat = k * kShieldingLatitudeStep;
    for (int j = 0; j < n1; ++j) {
      const double lon = 2.0 * std::numbers::pi * j / n1;
      const Vec3 u(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
      walls.push_back(tangent_wall(u, grain_radius, grain_center));
    }
  }
  return walls;
}

std::span<const std::pair<int, int>> table_3_2_layouts() { return kTable32; }

bool symmetric_layout_overlaps(int n1, int n2, double wall_radius, double grain_radius) {
  require_positive(wall_radius, "wall radius");
  const auto walls = symmetric_shielding(n1, n2, grain_radius, Vec3::Zero());
  return min_normal_angle(walls) < shielding_separation_angle(wall_radius, grain_radius);
}

std::vector<ShieldingWall> random_shielding(int count, double wall_radius, double grain_radius,
                                            Vec3 grain_center, double z_limit, std::uint64_t seed) {
  if (count < 0)
    throw std::invalid_argument(fmt::format("random shielding: count = {} < 0", count));
  require_positive(wall_radius, "wall radius");
  require_positive(grain_radius, "grain radius");
  // The rim height R |sin lat| + a cos lat is smallest (= a) on the equator.
  if (count > 0 && !(z_limit > wall_radius))
    throw std::runtime_error(fmt::format(
        "random shielding: z_limit {} m does not exceed the wall radius {} m, so every disk would "
        "reach the loading platens",
        z_limit, wall_radius));
  const double min_angle = shielding_separation_angle(wall_radius, grain_radius);
  auto g = random_stream(seed, "shielding_layout");
  std::vector<Vec3> accepted;
  accepted.reserve(static_cast<std::size_t>(count));
  while (static_cast<int>(accepted.size()) < count) {
    bool placed = false;
    for (int attempt = 0; attempt < kMaxAttemptsPerWall && !placed; ++attempt) {
      const Vec3 u = uniform_direction(g);
      const double rim_top =
          grain_radius * std::abs(u.z()) + wall_radius * std::hypot(u.x(), u.y());
      if (rim_top > z_limit) continue;
      bool clear = true;
      for (const Vec3& v : accepted)
        if (angle_between(u, v) < min_angle) {
          clear = false;
          break;
        }
      if (clear) {
        accepted.push_back(u);
        placed = true;
      }
    }
    if (!placed)
      throw std::runtime_error(fmt::format(
          "random shielding: placed only {} of {} walls (radius {} m on a grain of radius {} m, "
          "|z| <= {} m): {} draws in a row overlapped a wall or reached the platens; use fewer or "
          "smaller walls",
          accepted.size(), count, wall_radius, grain_radius, z_limit, kMaxAttemptsPerWall));
  }
  std::vector<ShieldingWall> walls;
  walls.reserve(accepted.size());
  for (const Vec3& u : accepted) walls.push_back(tangent_wall(u, grain_radius, grain_center));
  return walls;
}

double min_normal_angle(std::span<const ShieldingWall> walls) {
  double smallest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < walls.size(); ++i)
    for (std::size_t j = i + 1; j < walls.size(); ++j)
      smallest = std::min(smallest, angle_between(walls[i].normal, walls[j].normal));
  return smallest;
}

}  // namespace fragdem::measure
