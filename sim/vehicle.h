// Where the vehicle's parts are in a compiled model and what the controller needs to know of
// them, read from the model itself so the MJCF file stays the one source of truth.
#pragma once

#include <array>
#include <string>

#include <mujoco/mujoco.h>

#include "sim/flight_controller.h"
#include "sim/rotor_mixer.h"

namespace nodlab::sim {

struct VehicleLayout {
  int body_id = -1;         // the free-flying airframe, `uav`
  int root_qpos_adr = -1;   // free joint: position (3) then quaternion w x y z (4)
  int root_qvel_adr = -1;   // free joint: world linear velocity (3) then body angular velocity (3)
  int imu_site_id = -1;     // `uav_imu`, the body origin
  int lidar_site_id = -1;   // `uav_lidar_optical`
  int servo_qpos_adr = -1;  // hinge `uav_servo`
  int servo_qvel_adr = -1;
  int servo_actuator_id = -1;
  std::array<int, 4> rotor_actuator_ids{};  // fl, fr, rl, rr
  std::array<RotorGeometry, 4> rotors{};
  double max_rotor_thrust_n = 0.0;
  RigidBodyParams rigid_body;
  // Height of the body origin above a flat floor that the vehicle rests on [m].
  double rest_height_m = 0.0;
  // Centre of mass relative to the body origin, body axes, with the servo at zero [m].
  Eigen::Vector3d com_body_m = Eigen::Vector3d::Zero();

  bool IsVehicleGeom(const mjModel* m, int geom_id) const {
    return m->body_rootid[m->geom_bodyid[geom_id]] == body_id;
  }
};

// Throws SimError if the model lacks a part the simulator drives.
VehicleLayout FindVehicle(const mjModel* m);

}  // namespace nodlab::sim
