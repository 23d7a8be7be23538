#include "metrics/trajectory_metrics.h"

#include <cmath>
#include <stdexcept>

#include "metrics/absolute_error.h"
#include "metrics/pose_matching.h"
#include "metrics/tum_trajectory.h"

namespace nodlab::metrics {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

// The estimate moved onto the ground truth's first matched pose: T_gt(t0) T_est(t0)^-1 T_est(t).
std::vector<Eigen::Isometry3d> WithoutStartOffset(const MatchedTrajectories& matched) {
  const MatchedPose& first = matched.poses.front();
  const Eigen::Isometry3d T_offset = first.T_gt * first.T_est.inverse();
  std::vector<Eigen::Isometry3d> poses;
  poses.reserve(matched.poses.size());
  for (const MatchedPose& m : matched.poses) poses.push_back(T_offset * m.T_est);
  return poses;
}

ErrorSeries ErrorVsDistance(const MatchedTrajectories& matched,
                            const std::vector<Eigen::Isometry3d>& est) {
  ErrorSeries series;
  for (size_t k = 0; k < matched.poses.size(); ++k) {
    series.distance_m.push_back(matched.poses[k].distance_m);
    series.error_m.push_back((est[k].translation() - matched.poses[k].T_gt.translation()).norm());
  }
  return series;
}

}  // namespace

double DriftTargetPct(const MetricsConfig& config) {
  if (config.environment == "indoor") return config.indoor_drift_target_pct;
  if (config.environment == "outdoor") return config.outdoor_drift_target_pct;
  throw std::invalid_argument("environment '" + config.environment +
                              "': expected indoor or outdoor");
}

TrajectoryMetrics ComputeTrajectoryMetrics(const Trajectory& ground_truth,
                                           const Trajectory& estimate,
                                           const MetricsConfig& config) {
  TrajectoryMetrics m;
  m.environment = config.environment;
  m.drift_target_pct = DriftTargetPct(config);
  const MatchedTrajectories matched = MatchByTime(ground_truth, estimate);
  m.matched_poses = static_cast<int>(matched.poses.size());
  m.t_start_s = matched.poses.front().t_s;
  m.t_end_s = matched.poses.back().t_s;
  m.path_length_m = matched.path_length_m;

  const std::vector<Eigen::Isometry3d> est = WithoutStartOffset(matched);
  const Eigen::Isometry3d& T_gt_end = matched.poses.back().T_gt;
  m.end_error_m = (est.back().translation() - T_gt_end.translation()).norm();
  m.yaw_drift_deg =
      kDegPerRad * WrapAngle(Heading(est.back().linear()) - Heading(T_gt_end.linear()));
  if (m.path_length_m >= config.min_path_length_m) {
    m.loop_closure_drift_pct = 100.0 * m.end_error_m / m.path_length_m;
    m.pass = *m.loop_closure_drift_pct <= m.drift_target_pct;
  }
  m.ate_rmse_m = AteRmse(matched);
  m.ate_rmse_aligned_m = AlignedAteRmse(matched);

  if (m.path_length_m >= config.min_path_length_m) {
    const RelativeError rpe = MeasureRelativeError(
        matched,
        SegmentLengths(config.segment_lengths_m, m.path_length_m, config.path_per_longest_segment));
    m.segments = rpe.by_length;
    if (rpe.count > 0) {
      m.rpe_trans_pct = rpe.trans_pct;
      m.rpe_rot_deg_per_m = rpe.rot_deg_per_m;
    }
  }
  m.flight = MeasureFlight(ground_truth);
  m.error_vs_distance = ErrorVsDistance(matched, est);
  return m;
}

TrajectoryMetrics EvaluateTumFiles(const std::string& ground_truth_path,
                                   const std::string& estimate_path, const MetricsConfig& config) {
  return ComputeTrajectoryMetrics(ReadTum(ground_truth_path), ReadTum(estimate_path), config);
}

}  // namespace nodlab::metrics
