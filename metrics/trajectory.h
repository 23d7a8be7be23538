// A trajectory: poses of the body frame in the world frame at strictly increasing times, and the
// pose between two of them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace nodlab::metrics {

struct StampedPose {
  double t_s = 0.0;
  Eigen::Vector3d p_world_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_world_body = Eigen::Quaterniond::Identity();  // unit

  Eigen::Isometry3d T_world_body() const;
};

struct Trajectory {
  std::string source;              // the file it was read from, for error messages
  std::vector<StampedPose> poses;  // times strictly increasing
};

// The pose at t_s: position linear and orientation slerp between the poses either side.
// Nothing outside [first, last] time: no extrapolation.
std::optional<StampedPose> InterpolatePose(const Trajectory& trajectory, double t_s);

// Heading of the body x axis in the world x-y plane [rad], in (-pi, pi].
double Heading(const Eigen::Matrix3d& R_world_body);

// An angle wrapped to (-pi, pi].
double WrapAngle(double angle_rad);

}  // namespace nodlab::metrics
