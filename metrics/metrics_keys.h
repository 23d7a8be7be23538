// The keys of metrics.json, named once for its writer and its reader (RunMetricsJson and
// RunMetricsFromJson, metrics_json.cc), so a renamed key cannot leave the reader looking for the
// old one. What each figure is and its unit: run_metrics.h and trajectory_metrics.h.
#pragma once

namespace nodlab::metrics::keys {

// The trajectory part (TrajectoryMetrics).
inline constexpr char kEnvironment[] = "environment";
inline constexpr char kMatchedPoses[] = "matched_poses";
inline constexpr char kTStartS[] = "t_start_s";
inline constexpr char kTEndS[] = "t_end_s";
inline constexpr char kPathLengthM[] = "path_length_m";
inline constexpr char kEndErrorM[] = "end_error_m";
inline constexpr char kLoopClosureDriftPct[] = "loop_closure_drift_pct";
inline constexpr char kDriftTargetPct[] = "drift_target_pct";
inline constexpr char kPass[] = "pass";
inline constexpr char kAteRmseM[] = "ate_rmse_m";
inline constexpr char kAteRmseAlignedM[] = "ate_rmse_aligned_m";
inline constexpr char kRpeTransPct[] = "rpe_trans_pct";
inline constexpr char kRpeRotDegPerM[] = "rpe_rot_deg_per_m";
inline constexpr char kYawDriftDeg[] = "yaw_drift_deg";
// An array of objects, one per segment length, with these keys.
inline constexpr char kSegments[] = "segments";
inline constexpr char kSegmentLengthM[] = "length_m";
inline constexpr char kSegmentTransPct[] = "trans_pct";
inline constexpr char kSegmentRotDegPerM[] = "rot_deg_per_m";
inline constexpr char kSegmentCount[] = "count";
// An object of two equally long arrays.
inline constexpr char kErrorVsDistance[] = "error_vs_distance";
inline constexpr char kDistanceM[] = "distance_m";
inline constexpr char kErrorM[] = "error_m";

// The flight figures (FlightFigures).
inline constexpr char kMaxSpeedMps[] = "max_speed_mps";
inline constexpr char kMaxTurnRateRadps[] = "max_turn_rate_radps";

// The map scores (MapScores).
inline constexpr char kMapErrorMeanM[] = "map_error_mean_m";
inline constexpr char kMapErrorP95M[] = "map_error_p95_m";
inline constexpr char kOctomapPrecision[] = "octomap_precision";
inline constexpr char kOctomapRecall[] = "octomap_recall";

// The run's cost (RunCost).
inline constexpr char kSimTimeS[] = "sim_time_s";
inline constexpr char kWallTimeS[] = "wall_time_s";
inline constexpr char kRealtimeFactor[] = "realtime_factor";
inline constexpr char kSlamCpuS[] = "slam_cpu_s";
inline constexpr char kPeakRssMb[] = "peak_rss_mb";

}  // namespace nodlab::metrics::keys
