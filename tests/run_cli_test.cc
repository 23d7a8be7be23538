// `nodlab run` end to end, as a user runs it: determinism of the files it writes, the resolved
// scenario that repeats a run, and every kind of bad input refused with one line, exit code 2 and
// nothing written.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "metrics/metrics_json.h"
#include "metrics/tum_trajectory.h"
#include "tests/test_support.h"

using namespace nodlab;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace fs = std::filesystem;

namespace {

// Every key metrics.json must hold, as the README lists them.
const char* const kMetricsKeys[] = {"environment",
                                    "path_length_m",
                                    "end_error_m",
                                    "loop_closure_drift_pct",
                                    "drift_target_pct",
                                    "pass",
                                    "ate_rmse_m",
                                    "ate_rmse_aligned_m",
                                    "rpe_trans_pct",
                                    "rpe_rot_deg_per_m",
                                    "yaw_drift_deg",
                                    "max_speed_mps",
                                    "max_turn_rate_radps",
                                    "map_error_mean_m",
                                    "map_error_p95_m",
                                    "octomap_precision",
                                    "octomap_recall",
                                    "sim_time_s",
                                    "wall_time_s",
                                    "realtime_factor",
                                    "slam_cpu_s",
                                    "peak_rss_mb",
                                    "segments",
                                    "error_vs_distance"};

nlohmann::json ReadJson(const std::string& path) {
  return nlohmann::json::parse(test::ReadFile(path));
}

// metrics.json without the keys the library says measure the run's cost in wall time, CPU and
// memory.
nlohmann::json WithoutCost(nlohmann::json metrics) {
  for (const std::string& key : metrics::RunCostVaryingKeys()) {
    REQUIRE(metrics.contains(key));
    metrics.erase(key);
  }
  return metrics;
}

}  // namespace

TEST_CASE("the same scenario and seed give byte-identical files, and scenario.yaml repeats it") {
  test::TempDir dir;
  const std::string room = test::SourcePath("scenarios/room_turn.yaml");
  const test::CliResult a = test::RunNodlab({"run", room, "--out", dir.File("a"), "--seed", "5"});
  const test::CliResult b = test::RunNodlab({"run", room, "--out", dir.File("b"), "--seed", "5"});
  REQUIRE(a.exit_code == 0);
  REQUIRE(b.exit_code == 0);
  CHECK(a.err.empty());  // no progress line when stderr is not a terminal
  for (const char* file :
       {"scenario.yaml", "ground_truth.tum", "flight.json", "estimate.tum", "slam.json"}) {
    const std::string first = test::ReadFile(dir.File("a/") + file);
    CHECK(!first.empty());
    CHECK(first == test::ReadFile(dir.File("b/") + file));
  }
  const test::CliResult again =
      test::RunNodlab({"run", dir.File("a/scenario.yaml"), "--out", dir.File("c")});
  REQUIRE(again.exit_code == 0);
  CHECK(test::ReadFile(dir.File("a/ground_truth.tum")) ==
        test::ReadFile(dir.File("c/ground_truth.tum")));
  CHECK_THAT(test::ReadFile(dir.File("a/flight.json")), Contains("\"status\": \"landed\""));
  CHECK_THAT(test::ReadFile(dir.File("a/timing.json")), Contains("\"realtime_factor\""));
  // metrics.json: the same but for its cost keys.
  const nlohmann::json metrics = ReadJson(dir.File("a/metrics.json"));
  CHECK(WithoutCost(metrics) == WithoutCost(ReadJson(dir.File("b/metrics.json"))));
  CHECK(metrics["slam_cpu_s"].get<double>() > 0.1);
  CHECK(metrics["slam_cpu_s"].get<double>() < 2 * metrics["wall_time_s"].get<double>());
  CHECK(metrics["peak_rss_mb"].get<double>() > 10);
  CHECK(metrics["sim_time_s"] == ReadJson(dir.File("a/flight.json"))["sim_time_s"]);
  // The maps: PCL's PCD of the feature map and OctoMap's binary tree.
  CHECK_THAT(test::ReadFile(dir.File("a/map.pcd")), Contains("FIELDS x y z"));
  CHECK_THAT(test::ReadFile(dir.File("a/map.bt")), StartsWith("# Octomap OcTree binary file"));
  CHECK(test::ReadFile(dir.File("a/map.pcd")) == test::ReadFile(dir.File("b/map.pcd")));
  CHECK_THAT(test::ReadFile(dir.File("a/report.html")), Contains("<svg"));  // the drift report
}

TEST_CASE("without SLAM metrics.json keeps the keys, the trajectory figures null") {
  test::TempDir dir;
  // An earlier run's SLAM files in the same folder: this run writes none, so they must go, or the
  // report would draw them as this run's. A file of the user's own stays.
  for (const char* stale : {"estimate.tum", "slam.json", "map.pcd", "map.bt", "export/imu.csv"}) {
    fs::create_directories(fs::path(dir.File(stale)).parent_path());
    dir.Write(stale, "from an earlier run\n");
  }
  dir.Write("notes.txt", "mine\n");
  REQUIRE(test::RunNodlab({"run", test::SourcePath("scenarios/room_turn.yaml"), "--out", dir.path(),
                           "--set", "slam.enabled=false"})
              .exit_code == 0);
  const nlohmann::json metrics = ReadJson(dir.File("metrics.json"));
  for (const char* key : {"path_length_m", "loop_closure_drift_pct", "pass", "ate_rmse_m",
                          "segments", "error_vs_distance", "slam_cpu_s", "map_error_mean_m"}) {
    INFO(key);
    CHECK(metrics.at(key).is_null());
  }
  CHECK(metrics["environment"] == "indoor");
  CHECK(metrics["max_speed_mps"].get<double>() > 0.9);
  CHECK(metrics["sim_time_s"].get<double>() > 40);
  for (const char* stale : {"estimate.tum", "slam.json", "map.pcd", "map.bt", "export"}) {
    INFO(stale);
    CHECK_FALSE(fs::exists(dir.File(stale)));
  }
  CHECK(test::ReadFile(dir.File("notes.txt")) == "mine\n");
  CHECK(fs::exists(dir.File("report.html")));  // not stopped by the stale slam.json
  // Every file in the folder is one the run names: no temporary is left behind.
  for (const fs::directory_entry& e : fs::directory_iterator(dir.path())) {
    INFO(e.path().filename());
    CHECK(e.path().filename().string().find(".tmp") == std::string::npos);
  }
}

TEST_CASE(
    "ground_truth.tum holds the pose at 200 Hz, and metrics.json agrees with nodlab metrics") {
  test::TempDir dir;
  REQUIRE(
      test::RunNodlab({"run", test::SourcePath("scenarios/room_turn.yaml"), "--out", dir.path()})
          .exit_code == 0);
  std::istringstream lines(test::ReadFile(dir.File("ground_truth.tum")));
  std::string line;
  double last_t = -1.0;
  int rows = 0;
  while (std::getline(lines, line)) {
    std::istringstream row(line);
    double t, x, y, z, qx, qy, qz, qw;
    REQUIRE(static_cast<bool>(row >> t >> x >> y >> z >> qx >> qy >> qz >> qw));
    if (last_t >= 0.0) CHECK(t - last_t == Approx(0.005).margin(1e-7));
    CHECK(qx * qx + qy * qy + qz * qz + qw * qw == Approx(1.0).margin(1e-6));
    last_t = t;
    ++rows;
  }
  CHECK(rows > 40.0 / 0.005);
  // One flight for two checks (a run costs seconds): its metrics.json agrees exactly with
  // `nodlab metrics` on the TUM files it wrote.
  const nlohmann::json run = ReadJson(dir.File("metrics.json"));
  const test::CliResult scored = test::RunNodlab(
      {"metrics", dir.File("ground_truth.tum"), dir.File("estimate.tum"), "--json"});
  REQUIRE(scored.exit_code == 0);
  const nlohmann::json trajectory = nlohmann::json::parse(scored.out);
  for (const auto& item : trajectory.items()) {
    INFO(item.key());
    CHECK(run[item.key()] == item.value());
  }
  for (const char* key : kMetricsKeys) {
    INFO(key);
    CHECK(run.contains(key));
  }
  // The room is 17 m of path: the segment lengths shrink to 17 / 100 of 10 ... 50 m.
  const nlohmann::json flight = ReadJson(dir.File("flight.json"));
  CHECK(run["path_length_m"].get<double>() ==
        Approx(flight["path_length_m"].get<double>()).epsilon(0.01));
  CHECK(run["segments"].back()["length_m"].get<double>() ==
        Approx(run["path_length_m"].get<double>() / 2));
  // The same figures as the simulator counts, from 200 Hz samples instead of every step.
  CHECK(run["max_speed_mps"].get<double>() ==
        Approx(flight["max_speed_mps"].get<double>()).epsilon(0.01));
  CHECK(run["max_turn_rate_radps"].get<double>() ==
        Approx(flight["max_turn_rate_radps"].get<double>()).epsilon(0.01));
}

TEST_CASE("bad input gets one line naming file, key and line, exit code 2, nothing written") {
  test::TempDir dir;
  dir.Write("room.xml", test::BoxRoomWorld(3, 3));
  dir.Write("bad_mesh.xml",
            "<mujoco><asset><mesh name=\"m\" file=\"gone.stl\"/></asset>"
            "<worldbody><geom name=\"floor\" type=\"plane\" size=\"5 5 .1\"/>"
            "<geom type=\"mesh\" mesh=\"m\"/></worldbody></mujoco>");
  struct Case {
    std::string yaml;
    std::vector<std::string> extra_args;
    std::string expected;
  };
  const std::string s = dir.File("s.yaml");
  const std::vector<Case> cases = {
      {"world: room.xml\nmision: {}\n", {}, s + ":2: unknown key 'mision'"},
      {"world: room.xml\nseed: abc\n", {}, s + ":2: seed: expected a non-negative integer"},
      {"world: room.xml\nmission:\n  turn_rate_radps: 7\n",
       {},
       s + ":3: mission.turn_rate_radps: must be in"},
      {"world: nowhere.xml\n", {}, s + ":1: world: no such file"},
      {"world: bad_mesh.xml\n", {}, s + ":1: world: world '"},
      {"world: room.xml\nmission:\n  waypoints_m:\n    - [1, 1, 1.5]\n    - [3.05, 0, 1.5]\n",
       {},
       s + ":5: mission.waypoints_m[1]: the leg from"},
      {"world: room.xml\nmission:\n  takeoff_xy_m: [9, 9]\n",
       {},
       s + ":3: mission.takeoff_xy_m: no surface under the take-off spot"},
      // The spot is then found on the roof, and the first leg would fly down through it.
      {"world: room.xml\nmission:\n  takeoff_height_m: 9\n  waypoints_m:\n    - [1, 1, 1.5]\n",
       {},
       s + ":3: mission.takeoff_height_m: the climb ends 9"},
      // Below the floor, with nothing under it, the waypoint itself is wrong.
      {"world: room.xml\nmission:\n  waypoints_m:\n    - [1, 1, -1]\n",
       {},
       s + ":4: mission.waypoints_m[0]: the leg from"},
      {"world: room.xml\n",
       {"--set", "mission.speed_mps=[1]"},
       "--set: mission.speed_mps: expected a number"},
      {"world: room.xml\n", {"--speed", "-1"}, "--set: mission.speed_mps: must be in"},
      {"world: room.xml\nmission: [\n", {}, s + ":3: not valid YAML"},
      // CLI11 alone wraps a negative seed round and saturates an overlong one.
      {"world: room.xml\n", {"--seed", "-5"}, "--seed: '-5' is not a whole number"},
      {"world: room.xml\n",
       {"--seed", "99999999999999999999999"},
       "--seed: '99999999999999999999999' is not a whole number"},
  };
  for (const Case& c : cases) {
    dir.Write("s.yaml", c.yaml);
    std::vector<std::string> args = {"run", s, "--out", dir.File("out")};
    args.insert(args.end(), c.extra_args.begin(), c.extra_args.end());
    const test::CliResult r = test::RunNodlab(args);
    INFO(c.yaml << " -> " << r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, StartsWith("nodlab: " + c.expected));
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_FALSE(fs::exists(dir.File("out")));
  }
}

TEST_CASE("an --out that cannot take the run is refused before the flight, naming it") {
  test::TempDir dir;
  dir.Write("room.xml", test::BoxRoomWorld(3, 3));
  const std::string s = dir.Write("s.yaml", "world: room.xml\n");
  const std::string file = dir.Write("file", "x\n");
  fs::create_directories(dir.File("taken/map.pcd"));
  fs::create_directories(dir.File("blocked"));
  dir.Write("blocked/export", "x\n");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--out", file}, "--out " + file + ": not a folder"},
      {{"--out", file + "/sub"}, "--out " + file + "/sub: cannot create it: "},
      {{"--out", dir.File("taken")},
       "--out " + dir.File("taken") + ": " + dir.File("taken/map.pcd") +
           " is a folder, where the run writes a file"},
      {{"--out", dir.File("blocked"), "--export"},
       "--out " + dir.File("blocked") + ": " + dir.File("blocked/export") +
           " is a file, where the run writes a folder"},
  };
  for (const auto& [args, expected] : cases) {
    std::vector<std::string> all = {"run", s};
    all.insert(all.end(), args.begin(), args.end());
    const test::CliResult r = test::RunNodlab(all);
    INFO(r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, StartsWith("nodlab: " + expected));
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
  CHECK_FALSE(fs::exists(dir.File("taken/scenario.yaml")));
  CHECK_FALSE(fs::exists(dir.File("blocked/scenario.yaml")));
}

TEST_CASE("a crash stops the run with the time and the geom hit, keeping what was recorded") {
  test::TempDir dir;
  dir.Write("room.xml",
            test::BoxRoomWorld(4, 3,
                               "    <geom name=\"pole\" type=\"cylinder\" size=\"0.01 1.5\" "
                               "pos=\"1.5 0.15 1.5\"/>\n"));
  dir.Write("s.yaml",
            "world: room.xml\nmission:\n  takeoff_xy_m: [-2, 0]\n"
            "  waypoints_m: [[3, 0, 1.5]]\n");
  const test::CliResult r = test::RunNodlab({"run", dir.File("s.yaml"), "--out", dir.File("out")});
  CHECK(r.exit_code == 3);
  CHECK_THAT(r.err, StartsWith("nodlab run: crash at t="));
  CHECK_THAT(r.err, Contains("hit 'pole'"));
  CHECK(test::ReadFile(dir.File("out/ground_truth.tum")).size() > 1000);
  CHECK_THAT(test::ReadFile(dir.File("out/flight.json")), Contains("\"world_geom\": \"pole\""));
  // A crashed flight has no drift to score, but metrics.json is there with what is known.
  const nlohmann::json metrics = ReadJson(dir.File("out/metrics.json"));
  CHECK(metrics["loop_closure_drift_pct"].is_null());
  CHECK(metrics["max_speed_mps"].get<double>() > 0.5);
  CHECK(metrics["slam_cpu_s"].get<double>() > 0);
}

TEST_CASE("a run stopped by SIGTERM says so and keeps complete files of what it recorded") {
  test::TempDir dir;
  // At 0.3 m/s the default mission lasts about 400 s of sim time, many seconds of wall time.
  // The signal is sent once the flight is under way (ground_truth.tum past 100 kB, some 6 s of
  // sim time), not after a fixed wall time, which a loaded machine may spend loading the world.
  const std::string gt = dir.File("out/ground_truth.tum");
  const std::string command =
      "bash -c \"'" + std::string(NODLAB_BINARY) + "' run '" +
      test::SourcePath("scenarios/indoor_loop.yaml") + "' --speed 0.3 --out '" + dir.File("out") +
      "' >'" + dir.File("stdout") + "' 2>'" + dir.File("stderr") +
      "' </dev/null & pid=\\$!; for i in \\$(seq 600); do [ \\$(stat -c%s '" + gt +
      "' 2>/dev/null || echo 0) -gt 100000 ] && break; sleep 0.1; done; kill -TERM \\$pid; wait "
      "\\$pid; exit \\$?\"";
  const int status = std::system(command.c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 128 + SIGTERM);
  const std::string err = test::ReadFile(dir.File("stderr"));
  CHECK_THAT(err, StartsWith("nodlab run: interrupted by SIGTERM at t="));
  CHECK_THAT(err, Contains("; kept what was recorded in " + dir.File("out")));
  CHECK(std::count(err.begin(), err.end(), '\n') == 1);
  // Whole lines to the last: every pose reads back, up to the instant it stopped.
  const metrics::Trajectory truth = metrics::ReadTum(dir.File("out/ground_truth.tum"));
  REQUIRE(truth.poses.size() > 10);
  const nlohmann::json flight = ReadJson(dir.File("out/flight.json"));
  CHECK(flight["interrupted_by"] == "SIGTERM");
  CHECK(flight["status"] == "flying");
  CHECK(truth.poses.back().t_s == Approx(flight["sim_time_s"].get<double>()).margin(0.005));
  CHECK(metrics::ReadTum(dir.File("out/estimate.tum")).poses.size() > 2);
  CHECK(ReadJson(dir.File("out/metrics.json"))["loop_closure_drift_pct"].is_null());
}

TEST_CASE("help lists the subcommands and the options of run, and an unknown one is named") {
  const test::CliResult top = test::RunNodlab({"--help"});
  CHECK(top.exit_code == 0);
  for (const char* word : {"run", "bench", "metrics", "keys"}) CHECK_THAT(top.out, Contains(word));
  const test::CliResult unknown = test::RunNodlab({"bench", "bogus"});
  CHECK(unknown.exit_code == 2);
  CHECK(unknown.err == "nodlab: unknown command 'bogus' (see --help)\n");
  const test::CliResult run = test::RunNodlab({"run", "--help"});
  for (const char* word : {"--out", "--seed", "--speed", "--turn-rate", "--set"}) {
    CHECK_THAT(run.out, Contains(word));
  }
}
