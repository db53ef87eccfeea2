// Uniform cell hash over a fixed point set, for the genesis module's proximity queries
// (touching pairs, touching neighbours, k nearest remaining balls).
// genesis may not depend on fragdem_neighbor (sibling module, ARCHITECTURE.md), and these queries
// run once per specimen, so this is a small self-contained grid rather than the engine's one.
// Cells are at least `min_cell` wide; their number is capped at ~4 per point (the cell grows
// instead), so sparse or far-flung sets cost memory proportional to N, never to the box volume.
// Within a cell, points are kept in increasing index order, so every visit order is reproducible.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include "fragdem/core/vec3.hpp"

namespace fragdem::genesis {

class CellHash {
 public:
  CellHash(std::span<const Vec3> x, double min_cell) {
    lo_ = Vec3::Zero();
    Vec3 hi = Vec3::Zero();
    if (!x.empty()) {
      lo_ = x[0];
      hi = x[0];
      for (const Vec3& p : x) {
        lo_ = lo_.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
    }
    const Vec3 extent = hi - lo_;
    // A non-positive request (all radii zero) still needs a finite cell; any cell at least as
    // wide as the cut-off is correct, wider ones only cost time.
    h_ = min_cell > 0 ? min_cell : std::max(extent.maxCoeff(), 1.0);
    const double max_cells = 4.0 * static_cast<double>(x.size()) + 64.0;
    if (!extent.allFinite() || !std::isfinite(h_)) {
      throw std::invalid_argument("genesis: point coordinates and cell size must be finite");
    }
    for (;;) {
      std::array<double, 3> n{};
      for (int a = 0; a < 3; ++a) n[a] = std::floor(extent[a] / h_) + 1.0;
      if (n[0] * n[1] * n[2] <= max_cells) {
        for (int a = 0; a < 3; ++a) dims_[a] = static_cast<int>(n[a]);
        break;
      }
      h_ *= 1.26;  // ~2^(1/3): halves the cell count per step
    }
    const std::size_t ncells = static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2];
    start_.assign(ncells + 1, 0);
    std::vector<std::size_t> cell_of(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      cell_of[i] = linear(coords(x[i]));
      ++start_[cell_of[i] + 1];
    }
    for (std::size_t c = 0; c < ncells; ++c) start_[c + 1] += start_[c];
    members_.resize(x.size());
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < x.size(); ++i) {
      members_[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);  // ascending i per cell
    }
  }

  [[nodiscard]] double cell_size() const { return h_; }

  // Cell coordinates of p, clamped into the grid (p is expected inside the set's bounding box).
  [[nodiscard]] std::array<int, 3> coords(const Vec3& p) const {
    std::array<int, 3> c{};
    for (int a = 0; a < 3; ++a) {
      const double f = std::floor((p[a] - lo_[a]) / h_);
      c[a] = static_cast<int>(std::clamp(f, 0.0, static_cast<double>(dims_[a] - 1)));
    }
    return c;
  }

  // Largest ring around cell c that still holds grid cells: rings beyond it are empty.
  [[nodiscard]] int last_ring(const std::array<int, 3>& c) const {
    int m = 0;
    for (int a = 0; a < 3; ++a) m = std::max({m, c[a], dims_[a] - 1 - c[a]});
    return m;
  }

  // Calls f(index) for every point in the cells at Chebyshev cell distance exactly `ring` from
  // cell c. After rings 0..m have been visited, every unvisited point is at least m * cell_size()
  // away from any point of cell c (it differs by >= m + 1 cells along some axis).
  template <class F>
  void visit_ring(const std::array<int, 3>& c, int ring, F&& f) const {
    for (int dz = -ring; dz <= ring; ++dz) {
      for (int dy = -ring; dy <= ring; ++dy) {
        const bool face = std::abs(dz) == ring || std::abs(dy) == ring;
        // On the ring's faces every dx counts; inside, only the two end caps dx = +-ring.
        const int step = (face || ring == 0) ? 1 : 2 * ring;
        for (int dx = -ring; dx <= ring; dx += step) {
          const std::array<int, 3> q{c[0] + dx, c[1] + dy, c[2] + dz};
          if (!inside(q)) continue;
          const std::size_t l = linear(q);
          for (std::size_t s = start_[l]; s < start_[l + 1]; ++s) f(members_[s]);
        }
      }
    }
  }

 private:
  [[nodiscard]] bool inside(const std::array<int, 3>& q) const {
    for (int a = 0; a < 3; ++a) {
      if (q[a] < 0 || q[a] >= dims_[a]) return false;
    }
    return true;
  }
  [[nodiscard]] std::size_t linear(const std::array<int, 3>& q) const {
    return (static_cast<std::size_t>(q[2]) * dims_[1] + static_cast<std::size_t>(q[1])) * dims_[0] +
           static_cast<std::size_t>(q[0]);
  }

  Vec3 lo_;
  double h_ = 1;
  std::array<int, 3> dims_{1, 1, 1};
  std::vector<std::size_t> start_;      // size ncells + 1: members_ offsets per cell
  std::vector<std::uint32_t> members_;  // point indices grouped by cell
};

}  // namespace fragdem::genesis
