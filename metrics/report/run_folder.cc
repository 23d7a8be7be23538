#include "metrics/report/run_folder.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "io/point_cloud_file.h"
#include "metrics/metrics_json.h"
#include "metrics/trajectory_error.h"
#include "metrics/tum_trajectory.h"

namespace nodlab::metrics::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::optional<double> NumberAt(const json& object, const std::string& key) {
  const auto it = object.find(key);
  if (it == object.end() || !it->is_number()) return std::nullopt;
  return it->get<double>();
}

// Three numbers in an array, or nothing.
std::optional<Eigen::Vector3d> Vector3At(const json& object, const std::string& key) {
  const auto it = object.find(key);
  if (it == object.end() || !it->is_array() || it->size() != 3) return std::nullopt;
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    if (!(*it)[i].is_number()) return std::nullopt;
    v[i] = (*it)[i].get<double>();
  }
  return v;
}

std::optional<json> ReadJson(const fs::path& path) {
  if (!fs::exists(path)) return std::nullopt;
  std::ifstream in(path);
  try {
    json j = json::parse(in);
    if (!j.is_object()) throw ReportInputError(path.string() + ": expected a JSON object");
    return j;
  } catch (const json::parse_error& e) {
    // The parser's own message less its "[json.exception.parse_error.101] " tag.
    const std::string what = e.what();
    const size_t tag_end = what.find("] ");
    throw ReportInputError(path.string() + ": " +
                           (tag_end == std::string::npos ? what : what.substr(tag_end + 2)));
  }
}

// The poses of a TUM file, read as `nodlab metrics` reads them; its one-line error in the report's
// type.
std::vector<StampedPose> ReadPoses(const fs::path& path) {
  try {
    return ReadTum(path.string()).poses;
  } catch (const TrajectoryError& e) {
    throw ReportInputError(e.what());
  }
}

// map.pcd's points as the figures draw them (float, as the file stores them).
std::vector<Eigen::Vector3f> ReadMapPoints(const std::string& path) {
  std::vector<Eigen::Vector3d> points;
  try {
    points = io::ReadPcd(path);
  } catch (const std::runtime_error& e) {
    throw ReportInputError(e.what());
  }
  std::vector<Eigen::Vector3f> points_f;
  points_f.reserve(points.size());
  for (const Eigen::Vector3d& p : points) points_f.push_back(p.cast<float>());
  return points_f;
}

RunMetrics ReadMetrics(const json& j, const std::string& path) {
  try {
    return RunMetricsFromJson(j);
  } catch (const MetricsJsonError& e) {
    throw ReportInputError(path + ": " + e.what());
  }
}

}  // namespace

const TrajectoryMetrics* TrajectoryOf(const std::optional<RunMetrics>& metrics) {
  return metrics && metrics->trajectory ? &*metrics->trajectory : nullptr;
}

std::optional<double> DriftTargetOf(const std::optional<RunMetrics>& metrics) {
  if (!metrics || !std::isfinite(metrics->drift_target_pct)) return std::nullopt;
  return metrics->drift_target_pct;
}

RunFolder LoadRunFolder(const std::string& dir) {
  const fs::path root(dir);
  if (!fs::is_directory(root)) throw ReportInputError(dir + ": no such run folder");
  for (const char* required : {"scenario.yaml", "ground_truth.tum"}) {
    if (!fs::is_regular_file(root / required)) {
      throw ReportInputError((root / required).string() + ": missing (not a finished run?)");
    }
  }
  RunFolder run;
  run.dir = dir;
  run.name = fs::weakly_canonical(root).filename().string();
  run.scenario_yaml_path = (root / "scenario.yaml").string();
  run.ground_truth = ReadPoses(root / "ground_truth.tum");
  // A run stopped before its first estimate reached the disk leaves estimate.tum empty: the
  // report then shows the truth alone, as without the file.
  if (fs::exists(root / "estimate.tum") && fs::file_size(root / "estimate.tum") > 0) {
    run.estimate = ReadPoses(root / "estimate.tum");
  }
  if (fs::exists(root / "map.pcd")) {
    run.map_points_world = ReadMapPoints((root / "map.pcd").string());
    run.has_map = true;
  }
  if (const std::optional<json> m = ReadJson(root / "metrics.json")) {
    run.metrics = ReadMetrics(*m, (root / "metrics.json").string());
  }
  if (const std::optional<json> f = ReadJson(root / "flight.json")) {
    if (f->contains("status") && (*f)["status"].is_string()) {
      run.flight_status = (*f)["status"].get<std::string>();
    }
  }
  if (const std::optional<json> s = ReadJson(root / "slam.json")) {
    run.slam_sweeps = NumberAt(*s, "sweeps");
    double degenerate = 0.0;
    bool any = false;
    for (const char* key : {"odometry_degenerate", "odometry_unmatched", "mapping_degenerate",
                            "mapping_unregistered"}) {
      if (const std::optional<double> n = NumberAt(*s, key)) {
        degenerate += *n;
        any = true;
      }
    }
    if (any) run.slam_degenerate = degenerate;
    run.heading_scale_error = NumberAt(*s, "heading_scale_error");
    run.heading_scale_sigma = NumberAt(*s, "heading_scale_sigma");
    run.accel_bias_mps2 = Vector3At(*s, "accel_bias_mps2");
  }
  return run;
}

}  // namespace nodlab::metrics::report
