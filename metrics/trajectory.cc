#include "metrics/trajectory.h"

#include <algorithm>
#include <cmath>

namespace nodlab::metrics {

Eigen::Isometry3d StampedPose::T_world_body() const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q_world_body.toRotationMatrix();
  T.translation() = p_world_m;
  return T;
}

std::optional<StampedPose> InterpolatePose(const Trajectory& trajectory, double t_s) {
  const std::vector<StampedPose>& poses = trajectory.poses;
  if (poses.empty() || t_s < poses.front().t_s || t_s > poses.back().t_s) return std::nullopt;
  // The first pose later than t_s; t_s within the span, so there is one before it unless t_s is
  // the last time itself.
  const auto after = std::upper_bound(poses.begin(), poses.end(), t_s,
                                      [](double t, const StampedPose& p) { return t < p.t_s; });
  if (after == poses.end()) return poses.back();
  const StampedPose& a = *(after - 1);
  const StampedPose& b = *after;
  const double s = (t_s - a.t_s) / (b.t_s - a.t_s);
  StampedPose pose;
  pose.t_s = t_s;
  pose.p_world_m = (1.0 - s) * a.p_world_m + s * b.p_world_m;
  pose.q_world_body = a.q_world_body.slerp(s, b.q_world_body).normalized();
  return pose;
}

double Heading(const Eigen::Matrix3d& R_world_body) {
  return std::atan2(R_world_body(1, 0), R_world_body(0, 0));
}

double WrapAngle(double angle_rad) {
  const double wrapped = std::remainder(angle_rad, 2.0 * M_PI);
  return wrapped <= -M_PI ? wrapped + 2.0 * M_PI : wrapped;
}

}  // namespace nodlab::metrics
