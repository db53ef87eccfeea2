// Vector and matrix aliases used everywhere in fragdem (SI units throughout).
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace fragdem {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

}  // namespace fragdem
