// `nodlab scan` and `nodlab bench rays` as a user runs them: the printed scan against analytic
// distances, the angle convention, the pose convention, and bad input.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

#include "tests/test_support.h"

using namespace nodlab;
using Catch::Matchers::Contains;

namespace {

struct Line {
  int step;
  double angle_rad, range_m;
  unsigned intensity;
};

std::vector<Line> Parse(const std::string& out) {
  std::vector<Line> lines;
  std::istringstream in(out);
  Line l;
  while (in >> l.step >> l.angle_rad >> l.range_m >> l.intensity) lines.push_back(l);
  return lines;
}

}  // namespace

TEST_CASE("nodlab scan prints 1081 steps that match the room's analytic distances", "[sensors]") {
  test::TempDir dir;
  const std::string room = dir.Write("room.xml", test::BoxRoomWorld(8.0, 3.0));
  const test::CliResult r = test::RunNodlab(
      {"scan", room, "--lidar-pose", "0.5", "0.2", "1.5", "0", "0", "0.3", "--no-noise"});
  REQUIRE(r.exit_code == 0);
  const std::vector<Line> lines = Parse(r.out);
  REQUIRE(lines.size() == 1081);
  for (const Line& l : lines) {
    CHECK(l.angle_rad == Approx((l.step - 540) * 0.25 * M_PI / 180.0).margin(1e-6));
    CHECK(l.range_m ==
          Approx(test::BoxRoomDistance(8.0, 3.0, 0.5, 0.2, 0.3 + l.angle_rad)).margin(6e-4));
  }
  // Pitch tilts the beam down (R = Rz Ry Rx): step 540 meets the floor 1.5 / sin(0.3) away.
  const test::CliResult pitched = test::RunNodlab(
      {"scan", room, "--lidar-pose", "0.5", "0.2", "1.5", "0", "0.3", "0", "--no-noise"});
  REQUIRE(pitched.exit_code == 0);
  CHECK(Parse(pitched.out).at(540).range_m == Approx(1.5 / std::sin(0.3)).margin(6e-4));
  // Roll turns the scan plane about the beam: rolled by 90 degrees, step 900 (+90) looks up.
  const test::CliResult rolled = test::RunNodlab({"scan", room, "--lidar-pose", "0.5", "0.2", "1.5",
                                                  "1.5707963267948966", "0", "0", "--no-noise"});
  REQUIRE(rolled.exit_code == 0);
  CHECK(Parse(rolled.out).at(900).range_m == Approx(1.5).margin(6e-4));  // ceiling at 3 m
}

TEST_CASE("nodlab scan adds noise unless told not to, and a seed repeats it", "[sensors]") {
  test::TempDir dir;
  const std::string room = dir.Write("room.xml", test::BoxRoomWorld(4.0, 3.0));
  const std::vector<std::string> base = {"scan", room, "--lidar-pose", "0", "0", "1.5", "0",
                                         "0",    "0"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    return test::RunNodlab(args).out;
  };
  CHECK(with({"--seed", "3"}) == with({"--seed", "3"}));
  CHECK(with({"--seed", "3"}) != with({"--seed", "4"}));
  CHECK(with({"--no-noise", "--seed", "3"}) == with({"--no-noise", "--seed", "4"}));
}

TEST_CASE("nodlab scan refuses a missing world or a bad pose with one line and exit code 2",
          "[sensors]") {
  const test::CliResult r =
      test::RunNodlab({"scan", "/no/such/world.xml", "--lidar-pose", "0", "0", "1", "0", "0", "0"});
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Contains("/no/such/world.xml"));
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  // A pose that is no number, or one far outside any building, which the ray caster aborts on.
  for (const char* z : {"nan", "1e300"}) {
    const test::CliResult pose =
        test::RunNodlab({"scan", test::SourcePath("sim/worlds/closed_room.xml"), "--lidar-pose",
                         "0", "0", z, "0", "0", "0"});
    CHECK(pose.exit_code == 2);
    CHECK(pose.out.empty());
    CHECK(pose.err == "nodlab: --lidar-pose: '" + std::string(z) +
                          "' is not a finite number within +-100000 (see --help)\n");
  }
}

TEST_CASE("nodlab bench rays --json reports rays_per_s", "[sensors]") {
  const test::CliResult r = test::RunNodlab({"bench", "rays", "--duration", "0.5", "--json"});
  REQUIRE(r.exit_code == 0);
  for (const char* key : {"\"rays_per_s\"", "\"pose_record_ns_per_physics_step\"",
                          "\"sensor_core_pct\"", "\"scans\":20"}) {
    CHECK_THAT(r.out, Contains(key));
  }
}
