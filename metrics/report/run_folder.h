// The files of a finished `nodlab run` that the drift report reads, loaded into plain structs.
// Only ground_truth.tum and scenario.yaml are required; every other file may be missing (SLAM
// off, metrics not computed) and the report then says "not available".
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "metrics/run_metrics.h"
#include "metrics/trajectory.h"

namespace nodlab::metrics::report {

// A required file is missing or a file is malformed; the message names the file.
class ReportInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunFolder {
  std::string dir;
  std::string name;  // the folder's own name: runs/<scenario name> unless --out chose another
  std::string scenario_yaml_path;
  std::vector<StampedPose> ground_truth;
  std::vector<StampedPose> estimate;              // empty without estimate.tum
  std::vector<Eigen::Vector3f> map_points_world;  // empty without map.pcd
  bool has_map = false;
  std::optional<RunMetrics> metrics;  // metrics.json (RunMetricsFromJson); nullopt without it
  std::optional<std::string> flight_status;            // flight.json "status"
  std::optional<double> slam_sweeps, slam_degenerate;  // slam.json counts
  // What the SLAM learnt of its IMU (slam.json): the gyro's heading scale error and its sigma
  // [fraction], the sigma 0 when not learnt; the accelerometer's bias [m/s^2], body frame.
  std::optional<double> heading_scale_error, heading_scale_sigma;
  std::optional<Eigen::Vector3d> accel_bias_mps2;
};

// metrics.json's trajectory part: null without the file or without a trajectory (SLAM off, the
// flight did not land).
const TrajectoryMetrics* TrajectoryOf(const std::optional<RunMetrics>& metrics);
// metrics.json's drift target [%]: nullopt without the file or when it is null.
std::optional<double> DriftTargetOf(const std::optional<RunMetrics>& metrics);

// Throws ReportInputError naming the folder or file when the folder, ground_truth.tum or
// scenario.yaml is missing, or when a file present is malformed (a TUM file: ReadTum's message,
// naming the file and line; metrics.json: the file and the key).
RunFolder LoadRunFolder(const std::string& dir);

}  // namespace nodlab::metrics::report
