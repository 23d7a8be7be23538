#include "metrics/report/run_folder.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <pcl/common/io.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <nlohmann/json.hpp>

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
  if (j.contains("pass") && j["pass"].is_boolean()) m.pass = j["pass"].get<bool>();
  if (j.contains("environment") && j["environment"].is_string()) {
    m.environment = j["environment"].get<std::string>();
  }
  if (j.contains("segments") && j["segments"].is_array()) {
    for (const json& s : j["segments"]) {
      const std::optional<double> length = s.is_object() ? NumberAt(s, "length_m") : std::nullopt;
      if (!length) throw ReportInputError(path + ": segments: each needs a number length_m");
      m.segments.push_back(
          {*length, NumberAt(s, "trans_pct"), NumberAt(s, "rot_deg_per_m"), NumberAt(s, "count")});
    }
  }
  const auto curve = j.find("error_vs_distance");
  if (curve != j.end() && curve->is_object() && curve->contains("distance_m") &&
      curve->contains("error_m")) {
    m.distance_m = Numbers((*curve)["distance_m"], path + ": error_vs_distance.distance_m");
    m.error_m = Numbers((*curve)["error_m"], path + ": error_vs_distance.error_m");
    if (m.distance_m.size() != m.error_m.size()) {
      throw ReportInputError(path + ": error_vs_distance: distance_m and error_m differ in length");
    }
  }
  return m;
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

std::vector<TrajectoryPoint> ReadTumPositions(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ReportInputError(path + ": cannot be read");
  std::vector<TrajectoryPoint> points;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    TrajectoryPoint p;
    double q[4];
    if (!(row >> p.t_s >> p.p_world_m.x() >> p.p_world_m.y() >> p.p_world_m.z() >> q[0] >> q[1] >>
          q[2] >> q[3])) {
      throw ReportInputError(path + ":" + std::to_string(number) +
                             ": expected 't x y z qx qy qz qw'");
    }
    points.push_back(p);
  }
  return points;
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
  run.ground_truth = ReadTumPositions((root / "ground_truth.tum").string());
  if (run.ground_truth.empty()) {
    throw ReportInputError((root / "ground_truth.tum").string() + ": holds no pose");
  }
  if (fs::exists(root / "estimate.tum")) {
    run.estimate = ReadTumPositions((root / "estimate.tum").string());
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
