// The loading stage of the platen tests (grain crushing, Brazilian, uniaxial): the top platen
// moves down and the bottom one up (or stays, bottom_fixed) until the first fragmentation.
// The caller adds what its test measures the stop by (split, then, max_displacement).
#pragma once
#include "fragdem/io/scenario.hpp"

namespace fragdem::lab {

inline void load_until_fragmentation(io::StageConfig& stage, const io::PlatenLoading& platens,
                                     const io::FragmentationStop& stop, SourcePosition at) {
  const double v = platens.platen_velocity;
  stage.set.push_back({"wall.top.velocity", io::SetValue(Vec3(0, 0, -v)), at});
  stage.set.push_back(
      {"wall.bottom.velocity", io::SetValue(Vec3(0, 0, platens.bottom_fixed ? 0.0 : v)), at});
  stage.until.kind = io::StopKind::kFragmentation;
  stage.until.wall = "top";
  stage.until.base_wall = "bottom";
  stage.until.drop = stop.force_drop;
}

}  // namespace fragdem::lab
