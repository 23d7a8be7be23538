// `nodlab run --record` and `nodlab replay` end to end. The independent truth is the live run:
// its SLAM files are what a replay of its log must give byte for byte, and a live run with other
// SLAM settings is what a replay under those settings must give. Then every kind of bad input.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <regex>

#include <nlohmann/json.hpp>

#include "io/sensor_log_reader.h"
#include "io/sensor_log_writer.h"
#include "metrics/metrics_json.h"
#include "tests/test_support.h"

using namespace nodlab;
using Catch::Matchers::Contains;

namespace fs = std::filesystem;

namespace {

// Out 1.5 m with a 135 degree turn first, back and land: about 14 s of flight.
std::vector<std::string> ShortRun(const std::string& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {"run", test::SourcePath("scenarios/room_turn.yaml"), "--set",
                                   "mission.waypoints_m=[[1.0, -1.0, 1.2]]"};
  args.insert(args.end(), extra.begin(), extra.end());
  args.insert(args.end(), {"--out", out});
  return args;
}

nlohmann::json MetricsWithoutCost(const std::string& path) {
  nlohmann::json m = nlohmann::json::parse(test::ReadFile(path));
  for (const std::string& key : metrics::RunCostVaryingKeys()) m.erase(key);
  return m;
}

// A copy of a log whose recorded scenario is edited: every record else as it was.
void CopyLogWithScenario(const std::string& from, const std::string& to,
                         const std::function<std::string(const std::string&)>& edit) {
  io::SensorLogReader reader(from);
  io::SensorLogHeader header = reader.header();
  header.scenario_yaml = edit(header.scenario_yaml);
  io::SensorLogWriter writer(to, header);
  while (const auto record = reader.Next()) {
    sensors::SensorStreams one;
    if (const auto* s = std::get_if<sensors::ImuSample>(&*record)) one.imu = {*s};
    if (const auto* s = std::get_if<sensors::ServoSample>(&*record)) one.servo = {*s};
    if (const auto* s = std::get_if<sensors::LidarScan>(&*record)) one.scans = {*s};
    writer.Add(one);
  }
  writer.Finish();
}

}  // namespace

TEST_CASE("a recorded run replays to the same bytes without the simulator, and --set acts as live",
          "[replay]") {
  test::TempDir dir;
  const test::CliResult live = test::RunNodlab(ShortRun(dir.File("a"), {"--record"}));
  REQUIRE(live.exit_code == 0);
  CHECK_THAT(live.out, Contains("sensors.nlog"));
  const std::string log = dir.File("a/sensors.nlog");

  const test::CliResult replay = test::RunNodlab({"replay", log});
  REQUIRE(replay.exit_code == 0);
  CHECK_THAT(replay.out, Contains("replayed"));
  CHECK_THAT(replay.out, Contains("loop-closure drift"));
  for (const char* file : {"estimate.tum", "slam.json", "map.pcd", "map.bt", "ground_truth.tum"}) {
    INFO(file);
    CHECK(test::ReadFile(dir.File("a/replay/") + file) == test::ReadFile(dir.File("a/") + file));
  }
  nlohmann::json want = MetricsWithoutCost(dir.File("a/metrics.json"));
  nlohmann::json got = MetricsWithoutCost(dir.File("a/replay/metrics.json"));
  // The run's sim time ends with its last physics step, the replay's with its last sample.
  CHECK(std::abs(got["sim_time_s"].get<double>() - want["sim_time_s"].get<double>()) < 0.01);
  want.erase("sim_time_s");
  got.erase("sim_time_s");
  CHECK(got == want);
  CHECK(fs::is_regular_file(dir.File("a/replay/report.html")));

  // Without the accelerometer: the replay under the setting is the live run under it.
  const std::vector<std::string> setting = {"--set", "slam.imu_acceleration=false"};
  REQUIRE(test::RunNodlab(ShortRun(dir.File("b"), setting)).exit_code == 0);
  std::vector<std::string> args = {"replay", log, "--out", dir.File("r")};
  args.insert(args.end(), setting.begin(), setting.end());
  REQUIRE(test::RunNodlab(args).exit_code == 0);
  const std::string estimate = test::ReadFile(dir.File("r/estimate.tum"));
  CHECK(estimate == test::ReadFile(dir.File("b/estimate.tum")));
  CHECK(estimate != test::ReadFile(dir.File("a/estimate.tum")));
  CHECK_THAT(test::ReadFile(dir.File("r/scenario.yaml")), Contains("imu_acceleration: false"));

  // Where the recorded world is not on this machine, the SLAM replays all the same.
  const std::string moved = dir.File("moved.nlog");
  CopyLogWithScenario(log, moved, [](const std::string& yaml) {
    return std::regex_replace(yaml, std::regex("(^|\n)world: [^\n]*"), "$1world: /gone/world.xml");
  });
  const test::CliResult elsewhere = test::RunNodlab(
      {"replay", moved, "--truth", dir.File("a/ground_truth.tum"), "--out", dir.File("m")});
  REQUIRE(elsewhere.exit_code == 0);
  CHECK_THAT(elsewhere.out, Contains("the recorded world /gone/world.xml is not on this machine"));
  CHECK(test::ReadFile(dir.File("m/estimate.tum")) == test::ReadFile(dir.File("a/estimate.tum")));
  CHECK_THAT(test::ReadFile(dir.File("m/scenario.yaml")), Contains("world: /gone/world.xml"));

  // And where it is here but does not load: the maps go unscored, said on stderr.
  const std::string broken_world = dir.Write("broken.xml", "<mujoco><worldbody>");
  const std::string broken = dir.File("broken.nlog");
  CopyLogWithScenario(log, broken, [&](const std::string& yaml) {
    return std::regex_replace(yaml, std::regex("(^|\n)world: [^\n]*"), "$1world: " + broken_world);
  });
  const test::CliResult unloadable = test::RunNodlab(
      {"replay", broken, "--truth", dir.File("a/ground_truth.tum"), "--out", dir.File("w")});
  REQUIRE(unloadable.exit_code == 0);
  CHECK_THAT(unloadable.err, Contains("maps not scored, no report.html"));
  CHECK(test::ReadFile(dir.File("w/estimate.tum")) == test::ReadFile(dir.File("a/estimate.tum")));
  CHECK_FALSE(fs::exists(dir.File("w/report.html")));
}

TEST_CASE("a damaged log is refused at its byte with nothing written; a cut one replays to the cut",
          "[replay]") {
  test::TempDir dir;
  REQUIRE(test::RunNodlab(ShortRun(dir.File("a"), {"--record"})).exit_code == 0);
  const std::string good = test::ReadFile(dir.File("a/sensors.nlog"));

  SECTION("one byte changed") {
    std::string bad = good;
    bad[bad.size() / 2] ^= 0x01;
    const std::string log = dir.Write("bad.nlog", bad);
    const test::CliResult r = test::RunNodlab({"replay", log, "--out", dir.File("out")});
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("bad.nlog: byte "));
    CHECK_THAT(r.err, Contains("checksum does not match"));
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_FALSE(fs::exists(dir.File("out")));
  }
  SECTION("cut in half: the first half's estimate, unscored, exit 3") {
    const std::string log = dir.Write("cut.nlog", good.substr(0, good.size() / 2));
    const test::CliResult r = test::RunNodlab(
        {"replay", log, "--truth", dir.File("a/ground_truth.tum"), "--out", dir.File("out")});
    CHECK(r.exit_code == 3);
    CHECK_THAT(r.err, Contains("the recording stopped early"));
    CHECK_THAT(r.out, Contains("trajectory not scored: the log was not replayed to its end"));
    const std::string part = test::ReadFile(dir.File("out/estimate.tum"));
    const std::string whole = test::ReadFile(dir.File("a/estimate.tum"));
    REQUIRE(part.size() > 1000);
    CHECK(part.size() < whole.size() * 3 / 4);
    // Up to its last sweep the part is the whole run's, row for row.
    const std::string settled = part.substr(0, part.rfind('\n', part.size() / 2) + 1);
    CHECK(whole.compare(0, settled.size(), settled) == 0);
    const nlohmann::json m = nlohmann::json::parse(test::ReadFile(dir.File("out/metrics.json")));
    CHECK(m["loop_closure_drift_pct"].is_null());
  }
  SECTION("settings the log fixes, an --out that holds the log, a missing truth, no log") {
    const std::string log = dir.File("a/sensors.nlog");
    for (const auto& [args, what] : std::vector<std::pair<std::vector<std::string>, std::string>>{
             {{"replay", log, "--set", "sensors.lidar.noise=false"}, "--set sensors.lidar.noise"},
             {{"replay", log, "--set", "slam.enabled=false"}, "--set slam.enabled"},
             {{"replay", log, "--out", dir.File("a")}, "which the replay reads"},
             {{"replay", log, "--truth", dir.File("none.tum")}, "none.tum: no such file"},
             {{"replay", dir.File("a/scenario.yaml")}, "not a nodlab sensor log"},
             {{"run", test::SourcePath("scenarios/room_turn.yaml"), "--record", "--set",
               "slam.enabled=false", "--out", dir.File("x")},
              "output.record"}}) {
      INFO(args[1]);
      const test::CliResult r = test::RunNodlab(args);
      CHECK(r.exit_code == 2);
      CHECK_THAT(r.err, Contains(what));
    }
    CHECK(test::ReadFile(log) == good);
    CHECK_FALSE(fs::exists(dir.File("a/replay")));
    CHECK_FALSE(fs::exists(dir.File("x")));
  }
}

TEST_CASE("bench slam --log times the stream of the scenario that recorded it", "[replay]") {
  test::TempDir dir;
  REQUIRE(test::RunNodlab(ShortRun(dir.File("a"), {"--record"})).exit_code == 0);
  const test::CliResult live =
      test::RunNodlab({"bench", "slam", "--scenario", dir.File("a/scenario.yaml"), "--json"});
  const test::CliResult logged =
      test::RunNodlab({"bench", "slam", "--log", dir.File("a/sensors.nlog"), "--json"});
  REQUIRE(live.exit_code == 0);
  REQUIRE(logged.exit_code == 0);
  const nlohmann::json a = nlohmann::json::parse(live.out), b = nlohmann::json::parse(logged.out);
  CHECK(b["sweeps"] == a["sweeps"]);
  CHECK(b["map_points"] == a["map_points"]);
  CHECK(b["sensor_time_s"].get<double>() == Approx(a["sensor_time_s"].get<double>()).margin(0.01));
  CHECK(b["passes_identical"] == true);

  const test::CliResult both =
      test::RunNodlab({"bench", "slam", "--log", dir.File("a/sensors.nlog"), "--scenario",
                       dir.File("a/scenario.yaml")});
  CHECK(both.exit_code == 2);
  CHECK_THAT(both.err, Contains("--scenario and --log"));
}
