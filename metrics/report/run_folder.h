// The files of a finished `nodlab run` that the drift report reads, loaded into plain structs.
// Only ground_truth.tum and scenario.yaml are required; every other file may be missing (SLAM
// off, metrics not computed) and the report then says "not available".
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "metrics/trajectory.h"

namespace nodlab::metrics::report {

// A required file is missing or a file is malformed; the message names the file.
class ReportInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SegmentError {
  double length_m = 0.0;
  std::optional<double> trans_pct, rot_deg_per_m;
  std::optional<double> count;
};

// metrics.json. Numbers that are null or absent are absent from `values`.
struct RunMetrics {
  bool file_present = false;
  std::map<std::string, double> values;
  std::optional<bool> pass;
  std::optional<std::string> environment;
  std::vector<SegmentError> segments;
  std::vector<double> distance_m, error_m;  // position error against distance travelled

  std::optional<double> Get(const std::string& key) const;
};

struct RunFolder {
  std::string dir;
  std::string name;  // the folder's own name: runs/<scenario name> unless --out chose another
  std::string scenario_yaml_path;
  std::vector<StampedPose> ground_truth;
  std::vector<StampedPose> estimate;              // empty without estimate.tum
  std::vector<Eigen::Vector3f> map_points_world;  // empty without map.pcd
  bool has_map = false;
  RunMetrics metrics;
  std::optional<std::string> flight_status;            // flight.json "status"
  std::optional<double> slam_sweeps, slam_degenerate;  // slam.json counts
};

// Throws ReportInputError naming the folder or file when the folder, ground_truth.tum or
// scenario.yaml is missing, or when a file present is malformed (a TUM file: ReadTum's message,
// naming the file and line).
RunFolder LoadRunFolder(const std::string& dir);

}  // namespace nodlab::metrics::report
