// `nodlab run --export` end to end: the files a user feeds another SLAM system, their
// determinism, the sweep count against the SLAM's own, and the real check: each exported point,
// moved by the true pose at its own instant (ground_truth.tum, interpolated) and the exported
// extrinsic, lies on the world's true surfaces (sensors::SurfaceDistance).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <octomap/OcTree.h>
#include <nlohmann/json.hpp>

#include "cli/map_accuracy.h"
#include "scenarios/scenario.h"
#include "sensors/surface_distance.h"
#include "sim/world_model.h"
#include "tests/test_support.h"

using namespace nodlab;
using Eigen::Vector3d;

namespace fs = std::filesystem;

namespace {

struct StampedPose {
  double t_s;
  Vector3d p;
  Eigen::Quaterniond q;
};

std::vector<StampedPose> ReadTum(const std::string& path) {
  std::vector<StampedPose> poses;
  std::istringstream lines(test::ReadFile(path));
  StampedPose s;
  double qx, qy, qz, qw;
  while (lines >> s.t_s >> s.p.x() >> s.p.y() >> s.p.z() >> qx >> qy >> qz >> qw) {
    s.q = Eigen::Quaterniond(qw, qx, qy, qz);
    poses.push_back(s);
  }
  return poses;
}

Eigen::Isometry3d Interpolate(const std::vector<StampedPose>& poses, double t_s) {
  const auto after = std::lower_bound(poses.begin(), poses.end(), t_s,
                                      [](const StampedPose& p, double t) { return p.t_s < t; });
  REQUIRE(after != poses.end());
  const StampedPose& b = *after;
  const StampedPose& a = after == poses.begin() ? b : *(after - 1);
  const double w = b.t_s > a.t_s ? (t_s - a.t_s) / (b.t_s - a.t_s) : 0.0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = a.q.slerp(w, b.q).toRotationMatrix();
  T.translation() = a.p + w * (b.p - a.p);
  return T;
}

Eigen::Isometry3d PoseFromJson(const nlohmann::json& j) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const std::vector<double> q = j["quaternion_wxyz"], p = j["translation_m"];
  T.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  T.translation() = Vector3d(p[0], p[1], p[2]);
  return T;
}

struct Pcd {
  std::string header;
  int points = -1;
  std::vector<float> values;  // x y z intensity t per point
};

// Our own reader of the binary PCD, independent of PCL.
Pcd ReadPcd(const std::string& path) {
  const std::string bytes = test::ReadFile(path);
  Pcd pcd;
  const size_t data = bytes.find("DATA binary\n");
  REQUIRE(data != std::string::npos);
  pcd.header = bytes.substr(0, data);
  std::istringstream header(pcd.header);
  std::string line;
  while (std::getline(header, line)) {
    if (line.rfind("POINTS ", 0) == 0) pcd.points = std::stoi(line.substr(7));
  }
  const size_t begin = data + std::strlen("DATA binary\n");
  REQUIRE(bytes.size() - begin == static_cast<size_t>(pcd.points) * 5 * sizeof(float));
  pcd.values.resize(pcd.points * 5);
  std::memcpy(pcd.values.data(), bytes.data() + begin, bytes.size() - begin);
  return pcd;
}

struct SweepRow {
  int index, points;
  std::string file;
  double t_start_s, t_end_s, slam_t0_s, slam_t1_s;
};

std::vector<SweepRow> ReadSweeps(const std::string& path) {
  std::istringstream lines(test::ReadFile(path));
  std::string line;
  std::getline(lines, line);
  CHECK(line == "index,file,t_start_s,t_end_s,points,slam_t0_s,slam_t1_s");
  std::vector<SweepRow> rows;
  while (std::getline(lines, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream row(line);
    SweepRow r;
    REQUIRE(static_cast<bool>(row >> r.index >> r.file >> r.t_start_s >> r.t_end_s >> r.points >>
                              r.slam_t0_s >> r.slam_t1_s));
    rows.push_back(r);
  }
  return rows;
}

double Percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * (v.size() - 1))];
}

}  // namespace

TEST_CASE("run --export writes the SLAM's sweeps raw, and the true poses put them on the walls",
          "[export]") {
  test::TempDir dir;
  const std::string room = test::SourcePath("scenarios/room_turn.yaml");
  // Out 1.5 m with a 135 degree turn first, back and land: about 14 s of flight.
  const std::vector<std::string> args = {
      "run", room, "--export", "--set", "mission.waypoints_m=[[1.0, -1.0, 1.2]]", "--out"};
  std::vector<std::string> a = args, b = args;
  a.push_back(dir.File("a"));
  b.push_back(dir.File("b"));
  const test::CliResult ra = test::RunNodlab(a);
  REQUIRE(ra.exit_code == 0);
  REQUIRE(test::RunNodlab(b).exit_code == 0);
  CHECK_THAT(ra.out, Catch::Matchers::Contains("export/"));

  const std::string ex = dir.File("a/export/");
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(ex)) {
    if (e.is_regular_file()) files.push_back(fs::relative(e.path(), ex).string());
  }
  for (const char* f : {"sweeps.csv", "lidar_poses_true.tum", "lidar_poses_true_end.tum", "imu.csv",
                        "servo.csv", "extrinsics.json", "README.md"}) {
    CHECK(std::count(files.begin(), files.end(), f) == 1);
  }
  for (const std::string& f : files) {
    CHECK(f.find(".tmp-") == std::string::npos);  // every file renamed into place
    CHECK(test::ReadFile(ex + f) == test::ReadFile(dir.File("b/export/") + f));
  }
  CHECK(test::ReadFile(ex + "imu.csv").rfind("t_s,gyro_x_radps,", 0) == 0);
  CHECK(test::ReadFile(ex + "servo.csv").rfind("t_s,t_latched_s,position_tick,angle_rad\n", 0) ==
        0);

  const std::vector<SweepRow> sweeps = ReadSweeps(ex + "sweeps.csv");
  const nlohmann::json slam = nlohmann::json::parse(test::ReadFile(dir.File("a/slam.json")));
  CHECK(static_cast<int>(sweeps.size()) == slam["sweeps"].get<int>());
  REQUIRE(sweeps.size() > 10);
  // The boundaries are the SLAM's: estimate.tum has a pose at each sweep's end.
  const std::vector<StampedPose> estimate = ReadTum(dir.File("a/estimate.tum"));
  for (size_t k = 0; k < sweeps.size(); ++k) {
    const double t1 = sweeps[k].slam_t1_s;
    CHECK(std::any_of(estimate.begin(), estimate.end(),
                      [t1](const StampedPose& p) { return std::abs(p.t_s - t1) < 1e-6; }));
    if (k > 0) CHECK(sweeps[k].slam_t0_s == sweeps[k - 1].slam_t1_s);
  }
  const std::vector<StampedPose> starts = ReadTum(ex + "lidar_poses_true.tum");
  REQUIRE(starts.size() == sweeps.size());

  const nlohmann::json extrinsics = nlohmann::json::parse(test::ReadFile(ex + "extrinsics.json"));
  const Eigen::Isometry3d T_body_base = PoseFromJson(extrinsics["T_body_lidar_base"]);
  const std::vector<StampedPose> truth = ReadTum(dir.File("a/ground_truth.tum"));
  const sim::WorldModel world =
      sim::WorldModel::Load(test::SourcePath("sim/worlds/closed_room.xml"),
                            test::SourcePath("sim/uav_hframe/hframe.xml"));
  const sensors::SurfaceDistance surfaces(world.model());

  std::vector<double> moving, still;
  octomap::OcTree true_map(0.1);  // the exported points placed by the true motion
  bool time_ordered = true, within_sweep = true;
  for (size_t k = 0; k < sweeps.size(); ++k) {
    const SweepRow& s = sweeps[k];
    CHECK(s.index == static_cast<int>(k));
    CHECK(starts[k].t_s == Approx(s.t_start_s).margin(1e-9));
    // The exported start pose is the ground truth's, composed with the extrinsic.
    const Eigen::Isometry3d T_start = Interpolate(truth, s.t_start_s) * T_body_base;
    CHECK((T_start.translation() - starts[k].p).norm() < 1e-3);
    Eigen::Isometry3d T_still = Eigen::Isometry3d::Identity();
    T_still.linear() = starts[k].q.toRotationMatrix();
    T_still.translation() = starts[k].p;
    const Pcd pcd = ReadPcd(ex + s.file);
    CHECK(pcd.header.find("FIELDS x y z intensity t\nSIZE 4 4 4 4 4\nTYPE F F F F F\n") !=
          std::string::npos);
    REQUIRE(pcd.points == s.points);
    float last_t = 0.0f;
    for (int i = 0; i < pcd.points; ++i) {
      const float* v = &pcd.values[5 * i];
      time_ordered = time_ordered && v[4] >= last_t;
      last_t = v[4];
      if (i % 7 != 0) continue;  // a sample is plenty
      const Vector3d p(v[0], v[1], v[2]);
      const Vector3d p_world = Interpolate(truth, s.t_start_s + v[4]) * T_body_base * p;
      moving.push_back(surfaces.Distance(p_world));
      still.push_back(surfaces.Distance(T_still * p));
      true_map.updateNode(octomap::point3d(p_world.x(), p_world.y(), p_world.z()), true);
    }
    within_sweep = within_sweep && last_t <= s.t_end_s - s.t_start_s + 1e-6;
  }
  CHECK(time_ordered);
  CHECK(within_sweep);
  REQUIRE(moving.size() > 10000);
  INFO("per-point truth: median " << Percentile(moving, 0.5) << " m, p95 "
                                  << Percentile(moving, 0.95) << " m; vehicle still: p95 "
                                  << Percentile(still, 0.95) << " m");
  CHECK(Percentile(moving, 0.5) < 0.015);
  CHECK(Percentile(moving, 0.95) < 0.05);
  // The time field matters: ignoring the motion within a sweep misplaces the points.
  CHECK(Percentile(still, 0.95) > 2.0 * Percentile(moving, 0.95));
  // Occupied voxels of the truly placed points lie on the true surfaces.
  REQUIRE(true_map.writeBinary(dir.File("true_map.bt")));
  const cli::OccupancyScores true_scores = cli::ScoreOctoMap(surfaces, dir.File("true_map.bt"));
  INFO("true-pose OctoMap precision " << true_scores.precision);
  CHECK(true_scores.precision > 0.97);

  // The same run's maps scored against the same truth.
  const scenario::Scenario scenario = scenario::LoadScenario(dir.File("a/scenario.yaml"), {});
  const cli::MapAccuracy scores = cli::ScoreRunMaps(scenario::LoadWorld(scenario), dir.File("a"));
  REQUIRE(scores.map_error);
  CHECK(scores.map_error->count == static_cast<uint64_t>(slam["map_edge_points"].get<int>() +
                                                         slam["map_plane_points"].get<int>()));
  CHECK(scores.map_error->mean_m < 0.15);
  REQUIRE(scores.octomap);
  CHECK(scores.octomap->precision > 0.5);
  CHECK(scores.octomap->recall > 0.3);
}

TEST_CASE("run --export without the SLAM is refused before anything is written", "[export]") {
  test::TempDir dir;
  const test::CliResult r =
      test::RunNodlab({"run", test::SourcePath("scenarios/room_turn.yaml"), "--export", "--set",
                       "slam.enabled=false", "--out", dir.File("out")});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Matchers::Contains("output.export"));
  CHECK(!fs::exists(dir.File("out")));
}
