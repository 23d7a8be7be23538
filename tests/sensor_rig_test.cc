// The sensors attached to a flying simulation: streams at their rates and instants, the IMU
// against MuJoCo's own acceleration of the airframe, the encoder against the servo's true angle,
// self-returns from the airframe, and byte-identical streams for one seed.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

#include "cli/prepared_run.h"
#include "sensors/sensor_rig.h"
#include "tests/test_support.h"

using namespace nodlab;
using Eigen::Vector3d;

namespace {

cli::PreparedRun RoomTurn(const std::vector<std::string>& overrides = {}) {
  return cli::PrepareRun(test::SourcePath("scenarios/room_turn.yaml"), overrides);
}

sensors::SensorStreams Fly(cli::PreparedRun& run, double duration_s) {
  sensors::SensorRig rig(*run.simulation, run.scenario.sensors, run.scenario.seed);
  sensors::SensorStreams all;
  while (run.simulation->running() && run.simulation->time_s() < duration_s - 1e-9) {
    run.simulation->Step();
    rig.Observe(*run.simulation);
    sensors::SensorStreams s = rig.Drain();
    all.scans.insert(all.scans.end(), s.scans.begin(), s.scans.end());
    all.servo.insert(all.servo.end(), s.servo.begin(), s.servo.end());
    all.imu.insert(all.imu.end(), s.imu.begin(), s.imu.end());
  }
  return all;
}

// Field by field, since a struct's padding bytes are not part of its value.
bool SameImu(const std::vector<sensors::ImuSample>& a, const std::vector<sensors::ImuSample>& b) {
  if (a.size() != b.size()) return false;
  for (size_t k = 0; k < a.size(); ++k) {
    if (a[k].t_s != b[k].t_s || a[k].gyro_radps != b[k].gyro_radps ||
        a[k].accel_mps2 != b[k].accel_mps2 ||
        a[k].q_world_body.coeffs() != b[k].q_world_body.coeffs()) {
      return false;
    }
  }
  return true;
}

template <typename T>
bool SameBytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

}  // namespace

TEST_CASE("each sensor stream comes at its rate, at its own instants", "[sensors]") {
  cli::PreparedRun run = RoomTurn();
  const sensors::SensorStreams s = Fly(run, 2.0);
  // A scan is emitted once its last step (18.75 ms after its first) has been simulated.
  REQUIRE(s.scans.size() == 80);
  for (size_t k = 0; k < s.scans.size(); ++k) CHECK(s.scans[k].t_s == Approx(0.025 * k));
  REQUIRE(s.servo.size() == 201);
  for (size_t k = 0; k < s.servo.size(); ++k) CHECK(s.servo[k].t_s == Approx(0.01 * k + 0.002));
  REQUIRE(s.imu.size() == 300);
  for (size_t k = 0; k < s.imu.size(); ++k) CHECK(s.imu[k].t_s == Approx((k + 1) / 150.0));
}

TEST_CASE("the encoder reports the servo's true angle at the latch, quantised to ticks",
          "[sensors]") {
  cli::PreparedRun run = RoomTurn({"encoder.jitter_ticks=0"});
  sensors::SensorRig rig(*run.simulation, run.scenario.sensors, 1);
  std::map<int64_t, double> angle_at_step{{0, run.simulation->servo_angle_rad()}};
  std::vector<sensors::ServoSample> samples;
  while (run.simulation->time_s() < 3.0) {
    run.simulation->Step();
    angle_at_step[run.simulation->step_count()] = run.simulation->servo_angle_rad();
    rig.Observe(*run.simulation);
    for (const auto& sample : rig.Drain().servo) samples.push_back(sample);
  }
  int lo = 1023, hi = 0;
  for (const sensors::ServoSample& sample : samples) {
    const int64_t latch_step = std::llround((sample.t_s - 0.002) * 1000.0);
    const double truth = angle_at_step.at(latch_step);
    CHECK(sample.position_tick == sensors::AngleToTick(truth));
    CHECK(std::abs(sensors::Ax18a::TickToRad(sample.position_tick) - truth) <=
          0.5 * sensors::Ax18a::kRadPerTick + 1e-12);
    lo = std::min<int>(lo, sample.position_tick);
    hi = std::max<int>(hi, sample.position_tick);
  }
  // +-90 degrees is +-307 ticks of 300/1024 degrees about the centre tick 512.
  CHECK(lo <= 512 - 300);
  CHECK(hi >= 512 + 300);
}

TEST_CASE("the IMU's specific force and rate match MuJoCo's own acceleration of the airframe",
          "[sensors]") {
  // 200 Hz: five physics steps per sample, so each sample's truth is a plain mean.
  cli::PreparedRun run =
      RoomTurn({"imu.rate_hz=200", "imu.white_noise=false", "imu.bias=false",
                "imu.attitude_error=false", "imu.gyro_scale_error=0", "imu.vibration=false"});
  const mjModel* m = run.simulation->model();
  const int imu_site = run.simulation->vehicle().imu_site_id;
  sensors::SensorRig rig(*run.simulation, run.scenario.sensors, 1);
  mjData* d = mj_makeData(m);
  Vector3d accel_sum = Vector3d::Zero(), gyro_sum = Vector3d::Zero();
  int steps = 0, compared = 0;
  double worst_accel = 0.0, worst_gyro = 0.0;
  while (run.simulation->time_s() < 4.0) {
    run.simulation->Step();
    // After mj_step the kinematics and qacc are those of the step's start: the acceleration
    // Euler applied over the step. MuJoCo's accelerometer computation gives it independently.
    mj_copyData(d, m, run.simulation->data());
    mj_rnePostConstraint(m, d);
    mjtNum acc[6];
    // At the IMU site, whose axes are the body's (a body's own local frame is its inertial one).
    mj_objectAcceleration(m, d, mjOBJ_SITE, imu_site, acc, 1);
    accel_sum += Vector3d(acc + 3);
    gyro_sum +=
        Vector3d(run.simulation->data()->qvel + run.simulation->vehicle().root_qvel_adr + 3);
    ++steps;
    rig.Observe(*run.simulation);
    for (const sensors::ImuSample& s : rig.Drain().imu) {
      REQUIRE(steps == 5);
      worst_accel = std::max(worst_accel, (s.accel_mps2 - accel_sum / steps).norm());
      worst_gyro = std::max(worst_gyro, (s.gyro_radps - gyro_sum / steps).norm());
      accel_sum.setZero();
      gyro_sum.setZero();
      steps = 0;
      ++compared;
    }
  }
  mj_deleteData(d);
  INFO("worst accel " << worst_accel << " m/s^2, gyro " << worst_gyro << " rad/s over "
                      << compared);
  CHECK(compared == 800);
  CHECK(worst_accel < 0.01);  // the mid-step attitude against the step start's
  CHECK(worst_gyro < 1e-9);
}

TEST_CASE("each nod reversal adds a burst of the configured size to the accelerometer",
          "[sensors]") {
  const std::vector<std::string> quiet = {"imu.rate_hz=200", "imu.white_noise=false",
                                          "imu.bias=false", "imu.attitude_error=false",
                                          "imu.gyro_scale_error=0"};
  std::vector<std::string> shaken = quiet;
  shaken.push_back("imu.vibration=true");
  std::vector<std::string> still = quiet;
  still.push_back("imu.vibration=false");
  cli::PreparedRun a = RoomTurn(shaken), b = RoomTurn(still);
  const sensors::SensorStreams with = Fly(a, 4.0), without = Fly(b, 4.0);
  REQUIRE(with.imu.size() == without.imu.size());
  // The nod starts level and rising: reversals at 0.5, 1.5, 2.5 and 3.5 s.
  std::vector<double> peak(4, 0.0);
  double elsewhere = 0.0;
  const Vector3d direction = Vector3d(0.6, 0.0, 0.8).normalized();
  for (size_t k = 0; k < with.imu.size(); ++k) {
    const Vector3d shake = with.imu[k].accel_mps2 - without.imu[k].accel_mps2;
    CHECK(shake.cross(direction).norm() < 1e-6 + 1e-3 * shake.norm());
    const double t = with.imu[k].t_s;
    const int reversal = static_cast<int>(std::floor(t - 0.5 + 0.25));
    if (reversal >= 0 && reversal < 4 && std::abs(t - (0.5 + reversal)) < 0.25) {
      peak[reversal] = std::max(peak[reversal], shake.norm());
    } else if (t > 0.2) {
      elsewhere = std::max(elsewhere, shake.norm());
    }
  }
  // The servo turns at pi rad/s each way, so each reversal changes its rate by about 2 pi.
  const double expected = a.scenario.sensors.vibration.gain_mps2_per_radps * 2.0 * M_PI;
  for (double p : peak) {
    INFO("burst peak " << p << " m/s^2, impulse response " << expected);
    CHECK(p > 0.5 * expected);
    CHECK(p < 1.1 * expected);
  }
  CHECK(elsewhere < 0.2 * expected);
}

TEST_CASE("the LiDAR sees the airframe's own parts unless told not to", "[sensors]") {
  auto close_returns = [](bool sees) {
    cli::PreparedRun run =
        RoomTurn({std::string("lidar.sees_airframe=") + (sees ? "true" : "false")});
    int n = 0;
    for (const sensors::LidarScan& scan : Fly(run, 6.0).scans) {
      if (scan.t_s < 4.0) continue;  // airborne, far from the floor
      for (float r : scan.range_m) n += r > 0.0f && r < 0.45f;
    }
    return n;
  };
  CHECK(close_returns(false) == 0);
  CHECK(close_returns(true) > 100);
}

TEST_CASE("scans, encoder and IMU streams are byte-identical for one seed", "[sensors]") {
  cli::PreparedRun a = RoomTurn(), b = RoomTurn(), c = RoomTurn({"seed=2"});
  const sensors::SensorStreams sa = Fly(a, 1.5), sb = Fly(b, 1.5), sc = Fly(c, 1.5);
  REQUIRE(sa.scans.size() == sb.scans.size());
  for (size_t k = 0; k < sa.scans.size(); ++k) {
    CHECK(SameBytes(sa.scans[k].range_m, sb.scans[k].range_m));
    CHECK(sa.scans[k].intensity == sb.scans[k].intensity);
  }
  REQUIRE(sa.servo.size() == sb.servo.size());
  for (size_t k = 0; k < sa.servo.size(); ++k) {
    CHECK(sa.servo[k].t_s == sb.servo[k].t_s);
    CHECK(sa.servo[k].position_tick == sb.servo[k].position_tick);
  }
  CHECK(SameImu(sa.imu, sb.imu));
  CHECK(sa.scans[20].range_m != sc.scans[20].range_m);
  CHECK(!SameImu(sa.imu, sc.imu));
}

TEST_CASE("on the turning mount the scan plane rolls about the beam's forward axis", "[sensors]") {
  // Nodding turns the plane about the sensor's y axis, so the beam at +90 degrees (step 900)
  // always looks sideways; turning about x swings that beam up and down instead. During the
  // vertical climb from the room's centre the side wall stays put while floor and ceiling move.
  // Between the 10th and 90th percentile, so a rare mixed pixel at the servo mount's edge does
  // not count.
  auto spread_of_step = [](const std::string& axis, int step) {
    cli::PreparedRun run = RoomTurn({"servo.axis=" + axis, "lidar.noise=false"});
    std::vector<float> ranges;
    for (const sensors::LidarScan& scan : Fly(run, 2.5).scans) {
      // Beyond the airframe's own parts (the servo mount, seen when nodded far down).
      if (scan.t_s >= 0.5 && scan.Range(step) > 0.45f) ranges.push_back(scan.Range(step));
    }
    REQUIRE(ranges.size() > 40);
    std::sort(ranges.begin(), ranges.end());
    return ranges[ranges.size() * 9 / 10] - ranges[ranges.size() / 10];
  };
  const double nod_side = spread_of_step("nod", 900), turn_side = spread_of_step("turn", 900);
  INFO("range spread of step 900: nod " << nod_side << " m, turn " << turn_side << " m");
  CHECK(nod_side < 0.1);   // the wall beside the climbing vehicle
  CHECK(turn_side > 1.0);  // ceiling, wall and floor in turn
}
