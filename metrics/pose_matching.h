// Pairs an estimate with the ground truth by time: the ground truth (200 Hz) is interpolated at
// each estimate time (4 Hz) inside its span, so no estimate pose is moved in time.
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "metrics/trajectory.h"

namespace nodlab::metrics {

// Fewer matched poses than this and there is nothing to compare.
constexpr int kMinMatchedPoses = 2;

struct MatchedPose {
  double t_s = 0.0;
  Eigen::Isometry3d T_gt = Eigen::Isometry3d::Identity();   // ground truth T_world_body
  Eigen::Isometry3d T_est = Eigen::Isometry3d::Identity();  // estimate T_world_body
  double distance_m = 0.0;  // ground-truth path length from the first matched pose
};

struct MatchedTrajectories {
  std::vector<MatchedPose> poses;  // the estimate's times within the ground truth's span
  double path_length_m = 0.0;      // ground truth from the first to the last matched pose
};

// Throws TrajectoryError naming both files when the time spans do not overlap or fewer than
// kMinMatchedPoses estimate poses lie within the ground truth's span.
MatchedTrajectories MatchByTime(const Trajectory& ground_truth, const Trajectory& estimate);

// Distance travelled along the ground truth from its first pose to t_s, at every t_s (increasing,
// within the span): the ground truth's own samples between them are all followed.
std::vector<double> DistanceAlong(const Trajectory& ground_truth, const std::vector<double>& t_s);

}  // namespace nodlab::metrics
