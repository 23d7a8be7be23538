#include "metrics/absolute_error.h"

#include <cmath>

#include <Eigen/Geometry>

namespace nodlab::metrics {
namespace {

double Rms(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  return std::sqrt((a - b).colwise().squaredNorm().mean());
}

void Positions(const MatchedTrajectories& matched, Eigen::Matrix3Xd* gt, Eigen::Matrix3Xd* est) {
  const size_t n = matched.poses.size();
  gt->resize(3, static_cast<Eigen::Index>(n));
  est->resize(3, static_cast<Eigen::Index>(n));
  for (size_t k = 0; k < n; ++k) {
    gt->col(static_cast<Eigen::Index>(k)) = matched.poses[k].T_gt.translation();
    est->col(static_cast<Eigen::Index>(k)) = matched.poses[k].T_est.translation();
  }
}

}  // namespace

double AteRmse(const MatchedTrajectories& matched) {
  Eigen::Matrix3Xd gt, est;
  Positions(matched, &gt, &est);
  return Rms(gt, est);
}

double AlignedAteRmse(const MatchedTrajectories& matched) {
  Eigen::Matrix3Xd gt, est;
  Positions(matched, &gt, &est);
  const Eigen::Matrix4d T_gt_est = Eigen::umeyama(est, gt, /*with_scaling=*/false);
  const Eigen::Matrix3Xd aligned =
      (T_gt_est.topLeftCorner<3, 3>() * est).colwise() + T_gt_est.topRightCorner<3, 1>();
  return Rms(gt, aligned);
}

}  // namespace nodlab::metrics
