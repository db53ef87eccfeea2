#include "fragdem/genesis/flaws.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "fragdem/core/random.hpp"
#include "fragdem/genesis/cell_hash.hpp"

namespace fragdem::genesis {

namespace {

constexpr double kTouchTolerance = 1e-6;  // relative to 2r, see flaws.hpp

// Uniform integer in [0, n), n > 0, without modulo bias: reject the 2^64 mod n lowest raw values
// so that the accepted range is a whole multiple of n. Depends only on the engine's output,
// which the standard fixes for mt19937_64.
std::uint64_t draw_below(std::mt19937_64& rng, std::uint64_t n) {
  const std::uint64_t reject_below = (std::uint64_t{0} - n) % n;  // 2^64 mod n
  for (;;) {
    const std::uint64_t v = rng();
    if (v >= reject_below) return v % n;
  }
}

std::vector<std::uint32_t> iota_indices(std::size_t n) {
  std::vector<std::uint32_t> idx(n);
  std::iota(idx.begin(), idx.end(), std::uint32_t{0});
  return idx;
}

FlawResult porosity_flaws(std::size_t n, const PorosityFlaws& spec, std::mt19937_64& rng) {
  if (!(spec.porosity >= 0 && spec.porosity < 1)) {
    throw std::invalid_argument("make_flaws: porosity " + std::to_string(spec.porosity) +
                                " outside [0, 1)");
  }
  const auto k = static_cast<std::size_t>(std::llround(spec.porosity * static_cast<double>(n)));
  // Partial Fisher-Yates shuffle: the first k entries are a uniform k-subset.
  std::vector<std::uint32_t> idx = iota_indices(n);
  for (std::size_t t = 0; t < k; ++t) std::swap(idx[t], idx[t + draw_below(rng, n - t)]);
  idx.resize(k);
  std::sort(idx.begin(), idx.end());
  return {std::move(idx), 0.0};
}

// The balls of a cluster not yet removed, with O(1) random pick and removal.
class RemainingBalls {
 public:
  explicit RemainingBalls(std::size_t n) : pool_(iota_indices(n)), slot_(iota_indices(n)) {}
  [[nodiscard]] bool has(std::uint32_t i) const { return slot_[i] != kGone; }
  [[nodiscard]] std::uint32_t pick(std::mt19937_64& rng) const {
    return pool_[draw_below(rng, pool_.size())];
  }
  void remove(std::uint32_t i) {
    const std::uint32_t last = pool_.back();
    pool_[slot_[i]] = last;
    slot_[last] = slot_[i];
    pool_.pop_back();
    slot_[i] = kGone;
  }

 private:
  static constexpr std::uint32_t kGone = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> pool_;  // remaining indices, in no particular order
  std::vector<std::uint32_t> slot_;  // position of each index in pool_, or kGone
};

// The k remaining balls nearest p, nearest first, equal distances by lower index. Grows the
// searched cube ring by ring until no unvisited ball can be nearer than the k-th found
// (a spherical control volume grown until it holds k balls, seed sec. 3.4.3).
std::vector<std::uint32_t> nearest_remaining(const CellHash& hash, std::span<const Vec3> x,
                                             const RemainingBalls& left, const Vec3& p,
                                             std::size_t k) {
  std::vector<std::pair<double, std::uint32_t>> found;  // (squared distance, index)
  const auto c = hash.coords(p);
  const int last = hash.last_ring(c);
  for (int m = 0; m <= last; ++m) {
    hash.visit_ring(c, m, [&](std::uint32_t j) {
      if (left.has(j)) found.emplace_back((x[j] - p).squaredNorm(), j);
    });
    if (found.size() < k) continue;
    std::partial_sort(found.begin(), found.begin() + static_cast<std::ptrdiff_t>(k), found.end());
    // Unvisited balls are >= m cells away; the small factor covers rounding at cell faces.
    const double safe = m * hash.cell_size() * (1 - 1e-9);
    if (found[k - 1].first < safe * safe) break;
  }
  std::vector<std::uint32_t> out;
  for (std::size_t t = 0; t < std::min(k, found.size()); ++t) out.push_back(found[t].second);
  return out;
}

FlawResult clustered_flaws(std::span<const Vec3> x, double r, const ClusteredFlaws& spec,
                           std::mt19937_64& rng) {
  if (spec.count < 0) throw std::invalid_argument("make_flaws: flaw count must be >= 0");
  if (spec.balls_per_flaw < 1)
    throw std::invalid_argument("make_flaws: balls_per_flaw must be >= 1");
  if (!(r > 0) || !std::isfinite(r)) {
    throw std::invalid_argument("make_flaws: ball_radius must be finite and > 0");
  }
  const auto n = static_cast<std::size_t>(spec.balls_per_flaw);
  const auto total = static_cast<std::uint64_t>(spec.count) * n;
  if (total > x.size()) {
    throw std::invalid_argument("make_flaws: " + std::to_string(spec.count) + " flaws of " +
                                std::to_string(n) + " balls need " + std::to_string(total) +
                                " balls but there are only " + std::to_string(x.size()));
  }
  const double touch = 2 * r * (1 + kTouchTolerance);
  const CellHash hash(x, touch);  // touching balls lie in the 27 cells around a ball's cell
  RemainingBalls left(x.size());
  std::vector<std::uint32_t> removed;
  removed.reserve(total);
  auto take = [&](std::uint32_t i) {
    left.remove(i);
    removed.push_back(i);
  };

  for (int f = 0; f < spec.count; ++f) {
    const std::uint32_t centre = left.pick(rng);
    take(centre);
    std::size_t need = n - 1;
    if (n <= 10 && need > 0) {
      std::vector<std::uint32_t> touching;
      const auto c = hash.coords(x[centre]);
      for (int ring = 0; ring <= 1; ++ring) {
        hash.visit_ring(c, ring, [&](std::uint32_t j) {
          if (left.has(j) && (x[j] - x[centre]).squaredNorm() <= touch * touch) {
            touching.push_back(j);
          }
        });
      }
      std::sort(touching.begin(), touching.end());  // draws must not depend on cell visit order
      const std::size_t k = std::min(need, touching.size());
      for (std::size_t t = 0; t < k; ++t) {
        std::swap(touching[t], touching[t + draw_below(rng, touching.size() - t)]);
        take(touching[t]);
      }
      need -= k;
    }
    if (need > 0) {
      for (std::uint32_t j : nearest_remaining(hash, x, left, x[centre], need)) take(j);
    }
  }
  std::sort(removed.begin(), removed.end());
  return {std::move(removed), 0.0};
}

}  // namespace

FlawResult make_flaws(std::span<const Vec3> x, double ball_radius, const FlawSpec& spec,
                      std::uint64_t seed) {
  if (x.size() > std::numeric_limits<std::uint32_t>::max() - 1) {
    throw std::invalid_argument("make_flaws: more than 2^32 - 2 balls");
  }
  std::mt19937_64 rng = random_stream(seed, "genesis.flaws");
  FlawResult result = std::visit(
      [&](const auto& s) -> FlawResult {
        if constexpr (std::is_same_v<std::decay_t<decltype(s)>, PorosityFlaws>) {
          return porosity_flaws(x.size(), s, rng);
        } else {
          return clustered_flaws(x, ball_radius, s, rng);
        }
      },
      spec);
  result.porosity =
      x.empty() ? 0.0 : static_cast<double>(result.removed.size()) / static_cast<double>(x.size());
  return result;
}

std::vector<Vec3> remove_indices(std::span<const Vec3> x,
                                 std::span<const std::uint32_t> removed_sorted) {
  for (std::size_t t = 0; t < removed_sorted.size(); ++t) {
    if (removed_sorted[t] >= x.size() || (t > 0 && removed_sorted[t] <= removed_sorted[t - 1])) {
      throw std::invalid_argument(
          "remove_indices: removed indices must be strictly increasing and below " +
          std::to_string(x.size()));
    }
  }
  std::vector<Vec3> kept;
  kept.reserve(x.size() - removed_sorted.size());
  std::size_t t = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (t < removed_sorted.size() && removed_sorted[t] == i) {
      ++t;
    } else {
      kept.push_back(x[i]);
    }
  }
  return kept;
}

}  // namespace fragdem::genesis
