// LOAM with the IMU compensator on flown missions, against the simulator's ground truth, from
// sensors with every error switched on: the room-turn mission (sharp 90-180 degree turns at
// 1 rad/s in a 7 m x 6 m room) and the default indoor loop against the paper's 1% drift.
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "cli/prepared_run.h"
#include "sensors/sensor_rig.h"
#include "slam/loam.h"
#include "tests/test_support.h"

using namespace nodlab;

namespace {

struct FlownEstimate {
  std::vector<slam::PoseEstimate> poses;
  int sweeps = 0;
  size_t plane_map_points = 0;
  std::vector<std::pair<double, Eigen::Vector3d>> truth;  // body position at every physics step
  std::vector<Eigen::Quaterniond> truth_q;                // and its attitude, world from body
};

// Flies the mission with the sensors and LOAM attached, as `nodlab run` does.
FlownEstimate FlyWithLoam(cli::PreparedRun& run, bool threaded_mapping = false) {
  sim::Simulation& sim = *run.simulation;
  sensors::SensorRig rig(sim, run.scenario.sensors, run.scenario.seed);
  slam::Pose3 start = slam::Pose3::Identity();
  start.linear() = sim.body_pose().q_world_body.toRotationMatrix();
  start.translation() = sim.body_pose().p_world_m;
  slam::SlamConfig config = scenario::ResolvedSlamConfig(run.scenario);
  config.threaded_mapping = threaded_mapping;
  slam::Loam loam(config, rig.mount(), start);
  FlownEstimate e;
  while (sim.running()) {
    sim.Step();
    rig.Observe(sim);
    sensors::SensorStreams s = rig.Drain();
    for (const auto& x : s.imu) loam.AddImu(x);
    for (const auto& x : s.servo) loam.AddServo(x);
    for (const auto& x : s.scans) loam.AddScan(x);
    for (const auto& p : loam.TakePoses()) e.poses.push_back(p);
    e.truth.emplace_back(sim.time_s(), sim.body_pose().p_world_m);
    e.truth_q.push_back(sim.body_pose().q_world_body);
  }
  loam.Finish();
  for (const auto& p : loam.TakePoses()) e.poses.push_back(p);
  e.sweeps = loam.stats().sweeps;
  e.plane_map_points = loam.mapping().plane_map().size();
  return e;
}

// Where t_s falls among the truth's samples, searched on from *j (poses come in time order):
// between samples *j - 1 and *j, at this share of the way.
double TruthShare(const std::vector<std::pair<double, Eigen::Vector3d>>& truth, double t_s,
                  size_t* j) {
  while (*j + 1 < truth.size() && truth[*j].first < t_s) ++*j;
  const double t0 = truth[*j - 1].first, t1 = truth[*j].first;
  return std::clamp((t_s - t0) / (t1 - t0), 0.0, 1.0);
}

// The largest position error of any pose against the 200 Hz truth recorded in the flight.
double MaxError(const FlownEstimate& e,
                const std::vector<std::pair<double, Eigen::Vector3d>>& truth) {
  double worst = 0.0;
  size_t j = 1;
  for (const slam::PoseEstimate& p : e.poses) {
    const double s = TruthShare(truth, p.t_s, &j);
    const Eigen::Vector3d& a = truth[j - 1].second;
    const Eigen::Vector3d at = a + (truth[j].second - a) * s;
    worst = std::max(worst, (p.T_world_body.translation() - at).norm());
  }
  return worst;
}

// RMS over all poses of the angle between the estimated and the true body z axis [deg]: the tilt
// error, which gravity removal and the map's level both feel.
double TiltErrorRmsDeg(const FlownEstimate& e) {
  double sum = 0.0;
  size_t j = 1;
  for (const slam::PoseEstimate& p : e.poses) {
    const double s = TruthShare(e.truth, p.t_s, &j);
    const Eigen::Vector3d up_true =
        e.truth_q[j - 1].slerp(s, e.truth_q[j]) * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d up = p.T_world_body.linear() * Eigen::Vector3d::UnitZ();
    const double angle = std::atan2(up.cross(up_true).norm(), up.dot(up_true));
    sum += angle * angle;
  }
  return std::sqrt(sum / static_cast<double>(e.poses.size())) * 180.0 / M_PI;
}

double EndError(const FlownEstimate& e, const sim::Simulation& sim) {
  return (e.poses.back().T_world_body.translation() - sim.body_pose().p_world_m).norm();
}

}  // namespace

TEST_CASE("LOAM ends the room-turn mission within 0.6 m of the truth", "[slam]") {
  cli::PreparedRun run = cli::PrepareRun(test::SourcePath("scenarios/room_turn.yaml"), {});
  const FlownEstimate e = FlyWithLoam(run);
  const sim::Simulation& sim = *run.simulation;
  REQUIRE(sim.status() == sim::FlightStatus::kLanded);
  REQUIRE(e.poses.size() > 100);
  INFO("end-point error " << EndError(e, sim) << " m after " << sim.stats().path_length_m << " m");
  CHECK(EndError(e, sim) < 0.6);
  INFO("largest error of any pose " << MaxError(e, e.truth) << " m");
  CHECK(MaxError(e, e.truth) < 0.8);
  // Three poses in four come from the odometry between sweep ends; they turn as the IMU says
  // (measured 0.26 degrees RMS over all poses; 0.63 with the odometry's own rotation).
  INFO("tilt error " << TiltErrorRmsDeg(e) << " deg RMS");
  CHECK(TiltErrorRmsDeg(e) < 0.4);
  // Poses go forward in time, one sweep per half-nod.
  for (size_t k = 1; k < e.poses.size(); ++k) CHECK(e.poses[k].t_s > e.poses[k - 1].t_s);
  CHECK(e.sweeps == Approx(sim.time_s()).margin(2));
  CHECK(e.plane_map_points > 10000u);
}

TEST_CASE("LOAM closes the default indoor loop within the paper's 1% drift", "[slam]") {
  cli::PreparedRun run = cli::PrepareRun(test::SourcePath("scenarios/indoor_loop.yaml"), {});
  const FlownEstimate e = FlyWithLoam(run);
  const sim::Simulation& sim = *run.simulation;
  REQUIRE(sim.status() == sim::FlightStatus::kLanded);
  const double drift_pct = 100.0 * EndError(e, sim) / sim.stats().path_length_m;
  INFO("loop-closure drift " << drift_pct << "% over " << sim.stats().path_length_m << " m");
  CHECK(drift_pct < 1.0);
}

// The flight mode: mapping on a worker while the odometry goes on. Whenever the worker answers,
// within a sweep or only at the next sweep's end, the estimate must stay as good as in lockstep
// (measured: end 0.125 m, largest error 0.76 m in either case).
TEST_CASE("LOAM with threaded mapping ends the room-turn mission as accurately", "[slam]") {
  cli::PreparedRun run = cli::PrepareRun(test::SourcePath("scenarios/room_turn.yaml"), {});
  const FlownEstimate e = FlyWithLoam(run, /*threaded_mapping=*/true);
  const sim::Simulation& sim = *run.simulation;
  REQUIRE(sim.status() == sim::FlightStatus::kLanded);
  INFO("end-point error " << EndError(e, sim) << " m, largest " << MaxError(e, e.truth) << " m");
  CHECK(EndError(e, sim) < 0.6);
  CHECK(MaxError(e, e.truth) < 1.0);
  // The odometry's poses and the stand-in sweep-end poses turn as the IMU says (measured 0.45
  // degrees RMS over all poses; 0.79 with the odometry's own rotation).
  INFO("tilt error " << TiltErrorRmsDeg(e) << " deg RMS");
  CHECK(TiltErrorRmsDeg(e) < 0.55);
  for (size_t k = 1; k < e.poses.size(); ++k) CHECK(e.poses[k].t_s > e.poses[k - 1].t_s);
  CHECK(e.sweeps == Approx(sim.time_s()).margin(2));
  CHECK(e.plane_map_points > 10000u);
}

// Between sweep ends the poses come from the odometry, against the last sweep only; at 2 m/s its
// solve sometimes lands in a wrong minimum (measured on this leg without the gate: a pose 0.69 m
// off, the mapped ones within 0.15 m). An answer far outside the IMU's prediction is replaced by
// the prediction (SlamConfig::odometry_gate_sigma), so every pose stays near the truth.
TEST_CASE("no odometry pose of a 2 m/s leg strays far from the truth", "[slam]") {
  cli::PreparedRun run =
      cli::PrepareRun(test::SourcePath("scenarios/gates/heldout_atrium.yaml"), {});
  const FlownEstimate e = FlyWithLoam(run);
  REQUIRE(run.simulation->status() == sim::FlightStatus::kLanded);
  INFO("largest error of any pose " << MaxError(e, e.truth) << " m");
  CHECK(MaxError(e, e.truth) < 0.4);
}
