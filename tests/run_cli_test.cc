// `nodlab run` end to end, as a user runs it: determinism of the files it writes, the resolved
// scenario that repeats a run, and every kind of bad input refused with one line, exit code 2 and
// nothing written.
#include <catch2/catch.hpp>

#include <filesystem>
#include <sstream>

#include "tests/test_support.h"

using namespace nodlab;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace fs = std::filesystem;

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
  // The maps: PCL's PCD of the feature map and OctoMap's binary tree.
  CHECK_THAT(test::ReadFile(dir.File("a/map.pcd")), Contains("FIELDS x y z"));
  CHECK_THAT(test::ReadFile(dir.File("a/map.bt")), StartsWith("# Octomap OcTree binary file"));
  CHECK(test::ReadFile(dir.File("a/map.pcd")) == test::ReadFile(dir.File("b/map.pcd")));
  CHECK_THAT(test::ReadFile(dir.File("a/report.html")), Contains("<svg"));  // the drift report
}

TEST_CASE("ground_truth.tum holds the body pose at 200 Hz in TUM format") {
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
      {"world: room.xml\n",
       {"--set", "mission.speed_mps=[1]"},
       "--set: mission.speed_mps: expected a number"},
      {"world: room.xml\n", {"--speed", "-1"}, "--set: mission.speed_mps: must be in"},
      {"world: room.xml\nmission: [\n", {}, s + ":3: not valid YAML"},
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
}

TEST_CASE("help lists the subcommands and the options of run") {
  const test::CliResult top = test::RunNodlab({"--help"});
  CHECK(top.exit_code == 0);
  for (const char* word : {"run", "bench", "keys"}) CHECK_THAT(top.out, Contains(word));
  const test::CliResult run = test::RunNodlab({"run", "--help"});
  for (const char* word : {"--out", "--seed", "--speed", "--turn-rate", "--set"}) {
    CHECK_THAT(run.out, Contains(word));
  }
}
