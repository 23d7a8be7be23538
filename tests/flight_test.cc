// Flying the shipped scenarios: the controller tracks, the vehicle reaches the commanded speed and
// turn rate, flies the mission's length and lands on its take-off point; touching anything else
// stops the run.
#include <catch2/catch.hpp>

#include "cli/prepared_run.h"
#include "tests/test_support.h"

using namespace nodlab;

namespace {
sim::Simulation& Fly(cli::PreparedRun& run) {
  while (run.simulation->running()) run.simulation->Step();
  return *run.simulation;
}
}  // namespace

TEST_CASE("the default indoor mission flies over 100 m and lands within 0.2 m of take-off") {
  cli::PreparedRun run = cli::PrepareRun(test::SourcePath("scenarios/indoor_loop.yaml"), {});
  const sim::Simulation& sim = Fly(run);
  REQUIRE(sim.status() == sim::FlightStatus::kLanded);
  CHECK(sim.stats().path_length_m >= 100.0);
  CHECK(sim.stats().landing_error_m < 0.2);
  CHECK(sim.stats().max_tracking_error_m < 0.10);
  CHECK(sim.stats().max_speed_mps == Approx(1.0).epsilon(0.2));
}

TEST_CASE("the room turn reaches the commanded 1 rad/s") {
  cli::PreparedRun run = cli::PrepareRun(test::SourcePath("scenarios/room_turn.yaml"), {});
  const sim::Simulation& sim = Fly(run);
  REQUIRE(sim.status() == sim::FlightStatus::kLanded);
  CHECK(sim.stats().max_turn_rate_radps == Approx(1.0).epsilon(0.15));
  CHECK(sim.stats().landing_error_m < 0.2);
}

TEST_CASE("3 m/s and 2 rad/s are reachable outdoors") {
  cli::PreparedRun run = cli::PrepareRun(test::SourcePath("scenarios/outdoor_courtyard.yaml"),
                                         {"mission.speed_mps=3", "mission.turn_rate_radps=2"});
  const sim::Simulation& sim = Fly(run);
  REQUIRE(sim.status() == sim::FlightStatus::kLanded);
  CHECK(sim.stats().max_speed_mps >= 2.9);
  CHECK(sim.stats().max_turn_rate_radps >= 1.9);
  CHECK(sim.stats().max_tracking_error_m < 0.2);
  CHECK(sim.stats().landing_error_m < 0.2);
}

TEST_CASE("touching anything but the landing spot ends the run, naming the geom") {
  // A 2 cm pole 15 cm beside the leg's axis slips between the route check's rays but not past the
  // props.
  test::TempDir dir;
  const std::string world = dir.Write(
      "room.xml", test::BoxRoomWorld(4, 3,
                                     "    <geom name=\"pole\" type=\"cylinder\" size=\"0.01 1.5\" "
                                     "pos=\"1.5 0.15 1.5\"/>\n"));
  dir.Write("pole.yaml",
            "world: room.xml\nmission:\n  takeoff_xy_m: [-2, 0]\n"
            "  waypoints_m: [[3, 0, 1.5]]\n");
  cli::PreparedRun run = cli::PrepareRun(dir.File("pole.yaml"), {});
  const sim::Simulation& sim = Fly(run);
  REQUIRE(sim.status() == sim::FlightStatus::kCrashed);
  REQUIRE(sim.crash());
  CHECK(sim.crash()->world_geom == "pole");
  CHECK(sim.crash()->vehicle_geom.rfind("uav_prop", 0) == 0);
  CHECK(sim.crash()->position_m.x() == Approx(1.5).margin(0.1));
}
