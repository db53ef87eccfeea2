#include "fragdem/measure/grain_stress.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

namespace fragdem::measure {

double GrainStress::octahedral_shear() const {
  const double a = principal[0] - principal[1];
  const double b = principal[1] - principal[2];
  const double c = principal[0] - principal[2];
  return std::sqrt(a * a + b * b + c * c) / 3.0;
}

GrainStress grain_stress(const Vec3& centroid, double volume,
                         std::span<const GrainContact> contacts) {
  if (!(volume > 0)) throw std::invalid_argument("grain_stress: volume must be > 0");
  GrainStress s;
  Mat3 sum = Mat3::Zero();
  double fn_sum = 0;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const Vec3 arm = contacts[c].point - centroid;
    const Vec3& f = contacts[c].force;
    if (f.squaredNorm() == 0) continue;
    sum -= arm * f.transpose();  // seed eq. 2.16 with compression positive
    ++s.coordination;
    const double len = arm.norm();
    const double fn = len > 0 ? -f.dot(arm) / len : 0.0;
    fn_sum += fn;
    if (fn > s.max_normal_force) {
      s.max_normal_force = fn;
      s.max_force_contact = static_cast<int>(c);
    }
  }
  s.sigma = 0.5 * (sum + sum.transpose()) / volume;
  s.mean_normal_force = s.coordination > 0 ? fn_sum / s.coordination : 0.0;
  // Eigen returns ascending eigenvalues; principal stresses are listed descending.
  Eigen::SelfAdjointEigenSolver<Mat3> eig(s.sigma);
  for (int k = 0; k < 3; ++k) {
    s.principal[k] = eig.eigenvalues()[2 - k];
    s.directions.col(k) = eig.eigenvectors().col(2 - k);
  }
  return s;
}

}  // namespace fragdem::measure
