// Touching (or nearly touching) pairs of a sphere set: the contacts that become parallel bonds when
// a cluster is built (seed sec. 3.2.2: bonded balls in contact), and the "balls in contact" of
// the flaw rules (seed sec. 3.4.3).
#pragma once
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "fragdem/core/vec3.hpp"

namespace fragdem::genesis {

// All pairs (i < j) whose surfaces are within `gap` [m] of touching:
//   |x_i - x_j| <= r_i + r_j + gap.
// A uniform cell hash with cells >= 2 max(r) + gap makes this O(N). Output sorted by (i, j).
// Throws std::invalid_argument if x and r differ in length, a radius is negative or not finite,
// a coordinate is not finite, or there are more than 2^32 - 1 spheres.
std::vector<std::pair<std::uint32_t, std::uint32_t>> touching_pairs(std::span<const Vec3> x,
                                                                    std::span<const double> r,
                                                                    double gap);

}  // namespace fragdem::genesis
