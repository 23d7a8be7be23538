#include "slam/unseen_velocity.h"

#include <Eigen/Eigenvalues>

namespace nodlab::slam {

WeighedVelocityChange UnseenVelocityChange(const Eigen::Vector3d& dv_mps,
                                           const Eigen::Matrix3d& translation_information,
                                           const UnseenVelocityConfig& config) {
  WeighedVelocityChange out;
  out.dv_mps = dv_mps;
  if (!(config.sigma_mps > 0.0)) return out;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(translation_information);
  const double s2 = config.sigma_mps * config.sigma_mps;
  for (int k = 0; k < 3; ++k) {
    if (!(eig.eigenvalues()[k] < config.max_information)) continue;
    const Eigen::Vector3d e = eig.eigenvectors().col(k);
    const double a = e.dot(dv_mps), a2 = a * a;
    // a w(a) = a^3 / (a^2 + s^2), and its slope (a^4 + 3 a^2 s^2) / (a^2 + s^2)^2.
    const double kept = a * a2 / (a2 + s2);
    const double slope = (a2 * a2 + 3.0 * a2 * s2) / ((a2 + s2) * (a2 + s2));
    out.dv_mps -= e * (a - kept);
    out.jacobian -= (1.0 - slope) * e * e.transpose();
  }
  return out;
}

}  // namespace nodlab::slam
