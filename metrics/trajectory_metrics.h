// How well an estimate follows the ground truth: the paper's loop-closure drift against LOAM's
// published targets, absolute and relative errors, and series for the report. Computed only from
// the two trajectories, so `nodlab metrics` on a run's TUM files and the run's own metrics.json
// agree exactly.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "metrics/flight_figures.h"
#include "metrics/relative_error.h"
#include "metrics/trajectory.h"

namespace nodlab::metrics {

struct MetricsConfig {
  // "indoor" or "outdoor": selects the drift target.
  std::string environment = "indoor";
  // Loop-closure drift targets [% of path length]: LOAM's published figures.
  double indoor_drift_target_pct = 1.0;
  double outdoor_drift_target_pct = 2.5;
  // Relative-error segment lengths [m], increasing: KITTI's 100..800 m scaled to a building
  // floor. Used as they are on paths of at least path_per_longest_segment x 50 m = 100 m, shrunk
  // in proportion on shorter ones (SegmentLengths).
  std::vector<double> segment_lengths_m = {10.0, 20.0, 30.0, 40.0, 50.0};
  double path_per_longest_segment = 2.0;
  // Below this ground-truth path length [m] drift and relative errors are not defined (a hover).
  double min_path_length_m = 1.0;
};

// Throws std::invalid_argument for an environment other than indoor or outdoor.
double DriftTargetPct(const MetricsConfig& config);

// Position error against distance travelled, after the start offset is removed.
struct ErrorSeries {
  std::vector<double> distance_m;  // ground-truth path length since the first matched pose
  std::vector<double> error_m;
};

struct TrajectoryMetrics {
  std::string environment;
  int matched_poses = 0;
  double t_start_s = 0.0, t_end_s = 0.0;  // the matched span
  double path_length_m = 0.0;             // ground truth over the matched span
  // The estimate with its start offset removed, T_gt(t0) T_est(t0)^-1 T_est(t), at the last
  // matched time: position error [m], heading error [deg, (-180, 180]] (estimate minus truth).
  double end_error_m = 0.0;
  double yaw_drift_deg = 0.0;
  // end_error_m / path_length_m x 100; absent on paths shorter than min_path_length_m.
  std::optional<double> loop_closure_drift_pct;
  double drift_target_pct = 0.0;
  bool pass = false;                // drift within its target
  double ate_rmse_m = 0.0;          // no alignment
  double ate_rmse_aligned_m = 0.0;  // after SE(3) Umeyama alignment
  // KITTI-style means over all segments; absent when no segment fits in the path.
  std::optional<double> rpe_trans_pct;
  std::optional<double> rpe_rot_deg_per_m;
  std::vector<SegmentError> segments;  // per length
  FlightFigures flight;                // from the whole ground truth
  ErrorSeries error_vs_distance;       // one entry per matched pose
};

// Throws TrajectoryError (naming both files) when they cannot be matched (MatchByTime).
TrajectoryMetrics ComputeTrajectoryMetrics(const Trajectory& ground_truth,
                                           const Trajectory& estimate, const MetricsConfig& config);

// ReadTum on both files, then ComputeTrajectoryMetrics: the one path `nodlab metrics` and
// `nodlab run` share.
TrajectoryMetrics EvaluateTumFiles(const std::string& ground_truth_path,
                                   const std::string& estimate_path, const MetricsConfig& config);

}  // namespace nodlab::metrics
