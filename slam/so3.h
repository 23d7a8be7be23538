// The few rotation-group formulas the registration needs: hat, exponential map and its right
// Jacobian (d(Exp(w) p)/dw = -Exp(w) [p]x Jr(w)).
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace nodlab::slam {

inline Eigen::Matrix3d Hat(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

// The row vector v^T [p]x, i.e. (v x p)^T: a Jacobian row through a rotated point's hat.
inline Eigen::RowVector3d RowTimesHat(const Eigen::RowVector3d& v, const Eigen::Vector3d& p) {
  return v.transpose().cross(p).transpose();
}

inline Eigen::Matrix3d Exp(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  if (angle < 1e-12) return Eigen::Matrix3d::Identity() + Hat(w);
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

inline Eigen::Matrix3d RightJacobian(const Eigen::Vector3d& w) {
  const double a = w.norm();
  const Eigen::Matrix3d W = Hat(w);
  if (a < 1e-6) return Eigen::Matrix3d::Identity() - 0.5 * W;
  return Eigen::Matrix3d::Identity() - (1.0 - std::cos(a)) / (a * a) * W +
         (a - std::sin(a)) / (a * a * a) * W * W;
}

// Exp(w) and Jr(w) together, sharing one sine and cosine (the residuals need both per point).
inline void ExpAndRightJacobian(const Eigen::Vector3d& w, Eigen::Matrix3d* R, Eigen::Matrix3d* Jr) {
  const double a2 = w.squaredNorm();
  const Eigen::Matrix3d W = Hat(w);
  // [w]x^2 = w w^T - |w|^2 I, without the matrix product.
  const Eigen::Matrix3d W2 = w * w.transpose() - a2 * Eigen::Matrix3d::Identity();
  if (a2 < 1e-12) {
    *R = Eigen::Matrix3d::Identity() + W + 0.5 * W2;
    *Jr = Eigen::Matrix3d::Identity() - 0.5 * W + W2 / 6.0;
    return;
  }
  const double a = std::sqrt(a2);
  const double s = std::sin(a), c = std::cos(a);
  const double k1 = (1.0 - c) / a2;
  *R = Eigen::Matrix3d::Identity() + (s / a) * W + k1 * W2;
  *Jr = Eigen::Matrix3d::Identity() - k1 * W + ((a - s) / (a2 * a)) * W2;
}

}  // namespace nodlab::slam
