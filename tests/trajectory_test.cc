// The reference generator: trapezoid moves by hand calculation, and the mission's shape.
#include <catch2/catch.hpp>

#include <cmath>

#include "sim/trajectory.h"
#include "sim/trapezoid_profile.h"

using namespace nodlab::sim;

TEST_CASE("a trapezoid move ramps, cruises and stops where hand calculation says") {
  const TrapezoidProfile p(10.0, 2.0, 1.0);  // 2 s ramps covering 2 m each, 3 s cruise
  CHECK(p.duration_s() == Approx(7.0));
  CHECK(p.peak_rate() == Approx(2.0));
  CHECK(p.Sample(1.0).s == Approx(0.5));
  CHECK(p.Sample(1.0).v == Approx(1.0));
  CHECK(p.Sample(1.0).a == Approx(1.0));
  CHECK(p.Sample(3.5).s == Approx(5.0));
  CHECK(p.Sample(3.5).a == 0.0);
  CHECK(p.Sample(6.0).s == Approx(9.5));
  CHECK(p.Sample(6.0).v == Approx(1.0));
  CHECK(p.Sample(100.0).s == Approx(10.0));
  CHECK(p.Sample(100.0).v == 0.0);

  const TrapezoidProfile triangle(1.0, 10.0, 1.0);  // too short to cruise
  CHECK(triangle.peak_rate() == Approx(1.0));
  CHECK(triangle.duration_s() == Approx(2.0));
  CHECK(triangle.Sample(1.0).s == Approx(0.5));
}

TEST_CASE("angles wrap into the half-open interval from -pi to pi") {
  CHECK(WrapAngle(M_PI) == Approx(M_PI));
  CHECK(WrapAngle(-M_PI) == Approx(M_PI));
  CHECK(WrapAngle(3 * M_PI / 2) == Approx(-M_PI / 2));
  CHECK(WrapAngle(0.1 - 4 * M_PI) == Approx(0.1));
}

TEST_CASE("the mission climbs, faces each leg by the shorter turn, flies it and lands") {
  MissionConfig mission;
  mission.takeoff_height_m = 1.5;
  mission.speed_mps = 2.0;
  mission.turn_rate_radps = 1.0;
  mission.waypoints_m = {{-3, 3, 1.5}, {-3, 0, 1.5}};
  const Eigen::Vector3d rest(0, 0, 0.127);
  const Trajectory traj(mission, rest, 0.0, 0.0);
  // rest, top, two waypoints, top again, rest
  REQUIRE(traj.route_m().size() == 6);
  CHECK(traj.route_length_m() == Approx(2 * 1.373 + std::hypot(3, 3) + 3 + 3).epsilon(1e-6));

  double t = 0.0, max_speed = 0.0, max_yaw_rate = 0.0, first_turn_sign = 0.0;
  Eigen::Vector3d last = traj.Sample(0.0).p_m;
  bool seen_cruise = false;
  for (; t < traj.duration_s() + 1.0; t += 0.001) {
    const Reference r = traj.Sample(t);
    CHECK((r.p_m - last).norm() <= 2.0 * 0.001 + 1e-9);  // no jumps
    last = r.p_m;
    max_speed = std::max(max_speed, r.v_mps.norm());
    max_yaw_rate = std::max(max_yaw_rate, std::abs(r.yaw_rate_radps));
    if (r.phase == FlightPhase::kTurn && first_turn_sign == 0.0) first_turn_sign = r.yaw_rate_radps;
    if (r.phase == FlightPhase::kCruise && !seen_cruise) seen_cruise = true;
  }
  CHECK(seen_cruise);
  CHECK(max_speed == Approx(2.0));
  CHECK(max_yaw_rate == Approx(1.0));
  CHECK(first_turn_sign > 0.0);  // from 0 to 135 degrees: counter-clockwise
  const Reference end = traj.Sample(traj.duration_s() + 5.0);
  CHECK(end.phase == FlightPhase::kDescend);
  CHECK((end.p_m - (rest - Eigen::Vector3d(0, 0, 0.05))).norm() < 1e-9);
  CHECK(end.v_mps.norm() == 0.0);
}

TEST_CASE("a turn past 180 degrees goes the other way round") {
  MissionConfig mission;
  mission.waypoints_m = {{-1, -1, 1.5}};  // heading -135 degrees from yaw 0: clockwise
  const Trajectory traj(mission, Eigen::Vector3d(0, 0, 0.127), 0.0, 0.0);
  for (double t = 0.0; t < traj.duration_s(); t += 0.01) {
    const Reference r = traj.Sample(t);
    if (r.phase == FlightPhase::kTurn && r.yaw_rate_radps != 0.0) {
      CHECK(r.yaw_rate_radps < 0.0);
      return;
    }
  }
  FAIL("no turn found");
}
