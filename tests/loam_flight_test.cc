// LOAM with the IMU compensator on a flown mission, against the simulator's ground truth: the
// room-turn mission (sharp 90-180 degree turns at 1 rad/s in a 7 m x 6 m room) must end within
// a few decimetres of the truth, from sensors with every error switched on.
#include <catch2/catch.hpp>

#include "cli/prepared_run.h"
#include "sensors/sensor_rig.h"
#include "slam/loam.h"
#include "tests/test_support.h"

using namespace nodlab;

TEST_CASE("LOAM ends the room-turn mission within 0.6 m of the truth", "[slam]") {
  cli::PreparedRun run = cli::PrepareRun(test::SourcePath("scenarios/room_turn.yaml"), {});
  sim::Simulation& sim = *run.simulation;
  sensors::SensorRig rig(sim, run.scenario.sensors, run.scenario.seed);
  slam::Pose3 start = slam::Pose3::Identity();
  start.linear() = sim.body_pose().q_world_body.toRotationMatrix();
  start.translation() = sim.body_pose().p_world_m;
  slam::Loam loam(scenario::ResolvedSlamConfig(run.scenario), rig.mount(), start);
  std::vector<slam::PoseEstimate> poses;
  while (sim.running()) {
    sim.Step();
    rig.Observe(sim);
    sensors::SensorStreams s = rig.Drain();
    for (const auto& x : s.imu) loam.AddImu(x);
    for (const auto& x : s.servo) loam.AddServo(x);
    for (const auto& x : s.scans) loam.AddScan(x);
    for (const auto& p : loam.TakePoses()) poses.push_back(p);
  }
  loam.Finish();
  for (const auto& p : loam.TakePoses()) poses.push_back(p);
  REQUIRE(sim.status() == sim::FlightStatus::kLanded);
  REQUIRE(poses.size() > 100);
  const double end_error =
      (poses.back().T_world_body.translation() - sim.body_pose().p_world_m).norm();
  INFO("end-point error " << end_error << " m after " << sim.stats().path_length_m << " m");
  CHECK(end_error < 0.6);
  // Poses go forward in time, one sweep per half-nod.
  for (size_t k = 1; k < poses.size(); ++k) CHECK(poses[k].t_s > poses[k - 1].t_s);
  CHECK(loam.stats().sweeps == Approx(sim.time_s()).margin(2));
  CHECK(loam.mapping().plane_map().size() > 10000u);
}
