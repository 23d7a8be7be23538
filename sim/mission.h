// The mission a scenario asks the vehicle to fly: where it takes off, the waypoints, and how fast.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace nodlab::sim {

struct MissionConfig {
  // Take-off and landing spot on the floor, world frame [m]. The vehicle starts resting here.
  // The floor there is the first surface below z = takeoff_height_m.
  Eigen::Vector2d takeoff_xy_m{0.0, 0.0};
  // Heading at take-off, about world z from +x [rad].
  double takeoff_yaw_rad = 0.0;
  // Height of the body origin above the floor at the take-off spot for cruise [m].
  double takeoff_height_m = 1.5;
  // Cruise speed along each straight leg [m/s].
  double speed_mps = 1.0;
  // Heading rate of the in-place turn that faces each new leg [rad/s].
  double turn_rate_radps = 1.0;
  // Acceleration and deceleration at each end of a leg [m/s^2].
  double accel_mps2 = 1.5;
  // Angular acceleration at each end of a turn [rad/s^2].
  double turn_accel_radps2 = 3.0;
  // Vertical speed of the climb after take-off [m/s].
  double climb_speed_mps = 0.5;
  // Vertical speed of the final descent onto the take-off spot [m/s].
  double land_speed_mps = 0.3;
  // Hover before and after each turn, letting the airframe settle [s].
  double settle_s = 0.5;
  // Waypoints in the world frame [m], flown in order after the climb; the vehicle then returns to
  // the take-off spot at take-off height and lands.
  std::vector<Eigen::Vector3d> waypoints_m;
};

}  // namespace nodlab::sim
