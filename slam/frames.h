// Frame and time conventions shared by every part of nodlab, written once here because the flight
// core defines them.
//
// Frames (right-handed):
//   world  - fixed; z up, gravity along -z. The simulator's MuJoCo world frame.
//   body   - the airframe, FLU: x forward, y left, z up. Its origin is the Pixhawk IMU, at the
//            geometric centre of the rotor hubs, so "body" and "imu" name the same frame.
//   lidar  - the UTM-30LX optical centre; the scan plane is its x-y plane, x along step 540.
// Names carry frames: T_world_body maps body coordinates to world coordinates
// (p_world = T_world_body * p_body); q_world_body is its rotation; v_world_mps a velocity
// expressed in world axes.
//
// Time: seconds (t_s) as doubles from the start of the run (sim time); in flight, from the start
// of the log. The core never reads a clock: time arrives with the data.
#pragma once

#include <Eigen/Geometry>

namespace nodlab::slam {

using Pose3 = Eigen::Isometry3d;  // T_a_b: maps b-frame coordinates to a-frame coordinates

}  // namespace nodlab::slam
