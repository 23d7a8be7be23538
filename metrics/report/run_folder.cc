#include "metrics/report/run_folder.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <pcl/common/io.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <nlohmann/json.hpp>

#include "metrics/metrics_keys.h"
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

std::optional<json> ReadJson(const fs::path& path) {
  if (!fs::exists(path)) return std::nullopt;
  std::ifstream in(path);
  try {
    json j = json::parse(in);
    if (!j.is_object()) throw ReportInputError(path.string() + ": expected a JSON object");
    return j;
  } catch (const json::parse_error& e) {
    throw ReportInputError(path.string() + ": " + e.what());
  }
}

std::vector<double> Numbers(const json& array, const std::string& what) {
  std::vector<double> v;
  if (!array.is_array()) throw ReportInputError(what + ": expected an array of numbers");
  for (const json& x : array) {
    if (!x.is_number()) throw ReportInputError(what + ": expected an array of numbers");
    v.push_back(x.get<double>());
  }
  return v;
}

RunMetrics ParseMetrics(const json& j, const std::string& path) {
  RunMetrics m;
  m.file_present = true;
  for (const auto& [key, value] : j.items()) {
    if (value.is_number()) m.values[key] = value.get<double>();
  }
  if (j.contains(keys::kPass) && j[keys::kPass].is_boolean()) m.pass = j[keys::kPass].get<bool>();
  if (j.contains(keys::kEnvironment) && j[keys::kEnvironment].is_string()) {
    m.environment = j[keys::kEnvironment].get<std::string>();
  }
  if (j.contains(keys::kSegments) && j[keys::kSegments].is_array()) {
    for (const json& s : j[keys::kSegments]) {
      const std::optional<double> length =
          s.is_object() ? NumberAt(s, keys::kSegmentLengthM) : std::nullopt;
      if (!length) {
        throw ReportInputError(path + ": " + keys::kSegments + ": each needs a number " +
                               keys::kSegmentLengthM);
      }
      m.segments.push_back({*length, NumberAt(s, keys::kSegmentTransPct),
                            NumberAt(s, keys::kSegmentRotDegPerM),
                            NumberAt(s, keys::kSegmentCount)});
    }
  }
  const auto curve = j.find(keys::kErrorVsDistance);
  if (curve != j.end() && curve->is_object() && curve->contains(keys::kDistanceM) &&
      curve->contains(keys::kErrorM)) {
    const std::string where = path + ": " + keys::kErrorVsDistance;
    m.distance_m = Numbers((*curve)[keys::kDistanceM], where + "." + keys::kDistanceM);
    m.error_m = Numbers((*curve)[keys::kErrorM], where + "." + keys::kErrorM);
    if (m.distance_m.size() != m.error_m.size()) {
      throw ReportInputError(where + ": " + keys::kDistanceM + " and " + keys::kErrorM +
                             " differ in length");
    }
  }
  return m;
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

std::vector<Eigen::Vector3f> ReadPcd(const std::string& path) {
  // PCL reports its own errors on stderr; ours name the file in one line instead.
  const pcl::console::VERBOSITY_LEVEL level = pcl::console::getVerbosityLevel();
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  pcl::PCLPointCloud2 header;
  pcl::PCDReader reader;
  const bool header_ok = reader.readHeader(path, header) == 0;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  const bool empty = header_ok && header.width * header.height == 0;
  const bool ok = header_ok && (empty || reader.read(path, cloud) == 0);
  pcl::console::setVerbosityLevel(level);
  if (!ok) throw ReportInputError(path + ": not a readable PCD point cloud");
  std::vector<Eigen::Vector3f> points;
  points.reserve(cloud.size());
  for (const pcl::PointXYZ& p : cloud) {
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) {
      points.emplace_back(p.x, p.y, p.z);
    }
  }
  return points;
}

}  // namespace

std::optional<double> RunMetrics::Get(const std::string& key) const {
  const auto it = values.find(key);
  if (it == values.end()) return std::nullopt;
  return it->second;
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
    run.map_points_world = ReadPcd((root / "map.pcd").string());
    run.has_map = true;
  }
  if (const std::optional<json> m = ReadJson(root / "metrics.json")) {
    run.metrics = ParseMetrics(*m, (root / "metrics.json").string());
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
  }
  return run;
}

}  // namespace nodlab::metrics::report
