// Uniform cell grid over the particles' bounding box, filled by a counting sort.
// Cells are at least `cell_size` wide; the number of cells is capped (at ~2 per particle) so a
// particle flying far away costs memory proportional to N, not to the box volume.
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "fragdem/core/vec3.hpp"

namespace fragdem::neighbor {

class CellGrid {
 public:
  void build(std::span<const Vec3> x, double cell_size);

  [[nodiscard]] std::array<int, 3> cell_coords(const Vec3& p) const;
  [[nodiscard]] std::size_t linear_index(int ix, int iy, int iz) const {
    return (static_cast<std::size_t>(iz) * dims_[1] + static_cast<std::size_t>(iy)) * dims_[0] +
           static_cast<std::size_t>(ix);
  }
  // Particles of one cell, as slots.
  [[nodiscard]] std::span<const std::uint32_t> cell(std::size_t c) const {
    return {members_.data() + start_[c], members_.data() + start_[c + 1]};
  }
  [[nodiscard]] const std::array<int, 3>& dims() const { return dims_; }
  [[nodiscard]] double cell_size() const { return h_; }
  [[nodiscard]] const Vec3& lower() const { return lo_; }
  // Cell index of each particle (for spatial sorting).
  [[nodiscard]] const std::vector<std::uint32_t>& particle_cells() const { return cell_of_; }

 private:
  Vec3 lo_ = Vec3::Zero();
  double h_ = 1;
  std::array<int, 3> dims_{1, 1, 1};
  std::vector<std::uint32_t> start_;    // size ncells + 1
  std::vector<std::uint32_t> members_;  // slots, grouped by cell
  std::vector<std::uint32_t> cell_of_;  // cell of each slot
};

}  // namespace fragdem::neighbor
