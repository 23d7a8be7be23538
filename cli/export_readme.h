// The README.md written into DIR/export/: the conventions travel with the data.
#pragma once

namespace nodlab::cli {

inline constexpr char kExportReadme[] = R"(# nodlab sensor export

The data the nodlab SLAM core saw during this run (`../scenario.yaml` repeats it), for running
another SLAM system (KISS-ICP, FAST-LIO2, ...) on exactly the same data, with the true poses.

## Frames (right-handed; `T_a_b` maps b coordinates to a: `p_a = T_a_b * p_b`)
- `world`: fixed, z up, gravity along -z, floor at z = 0 (the simulator's world frame).
- `body`: the airframe, x forward, y left, z up; origin at the Pixhawk IMU: the IMU frame.
- `lidar_base`: the UTM-30LX optical frame at servo angle 0 (scan plane = its x-y plane, x
  along the middle beam), rigidly fixed on the body: `T_body_lidar_base` in `extrinsics.json`.
  The servo turns the real optical frame away from it by the servo angle about the servo axis
  (`extrinsics.json` servo_axis: direction and a point on it, in lidar_base and body
  coordinates). The sweep points already include that turn, from the measured encoder angle,
  so a sweep reads as a scan from a 3D LiDAR fixed at lidar_base; the beams leave from the
  turning optical centre, a few cm from lidar_base's origin.

## Time
Seconds of simulated time since the run's start, the stamps the SLAM core used.
- `sweeps.csv`: one row per sweep (one half-nod between two servo reversals, the SLAM's own
  sweeps): `t_start_s` is step 0 of the sweep's first scan, `t_end_s` the last step of its last
  scan; `slam_t0_s`, `slam_t1_s` are the SLAM's boundaries (the reversals; `estimate.tum` has a
  pose at each `slam_t1_s`). A scan joins the sweep its middle step falls in, so points may
  begin up to 9.4 ms before `slam_t0_s` and end that much after `slam_t1_s`.
- `sweeps/NNNNNN.pcd`: binary PCD, float32 fields `x y z intensity t`: each return in
  lidar_base [m], its intensity (18-bit, unitless), and `t` = its instant minus the sweep's
  `t_start_s` [s], 0 <= t <= t_end_s - t_start_s, non-decreasing. Raw: no motion compensation.
  Returns from the airframe itself (inside the SLAM's self box on the body) and returns under
  0.3 m are dropped as the SLAM drops them: they move with the sensor and would pin an ICP.
- `imu.csv`: `t_s` ends the interval each sample's means cover (`imu.rate_hz` in
  `extrinsics.json`, 150 Hz by default); gyro = mean angular rate [rad/s] and accel = mean
  specific force [m/s^2] (+9.81 on z at rest), both in the body frame; `qw,qx,qy,qz` = the autopilot's attitude estimate, world from body, scalar FIRST.
- `servo.csv`: `t_s` = when the host received the reading, `t_latched_s` = t_s - latency = when
  the position was measured, `angle_rad` = (position_tick - 512) * 300/1024 degrees.
- `lidar_poses_true.tum` (and `_end.tum`): the true `T_world_lidar_base` at each sweep's
  `t_start_s` (`t_end_s`), TUM rows `t x y z qx qy qz qw`, scalar LAST. `../ground_truth.tum`
  has `T_world_body` at 200 Hz (same format): `T_world_lidar_base(t) = T_world_body(t) *
  T_body_lidar_base`.

## Reproducing a sweep in the world
With the true motion, point by point: `p_world = T_world_lidar_base(t_start_s + t) * p`, the
pose interpolated from `../ground_truth.tum`. If the vehicle were still during the sweep:
`p_world = T_world_lidar_base(t_start_s) * p`, the sweep's row of `lidar_poses_true.tum`.
The first lands the points on the true surfaces to within the range noise (10 mm) and the
encoder's angle error (about 3 mrad times the range). An odometry's poses of lidar_base can be
compared with `lidar_poses_true.tum` directly (e.g. `evo_ape tum lidar_poses_true.tum
yours.tum -a`); FAST-LIO2's LiDAR-to-IMU extrinsic is `T_body_lidar_base`.
)";

}  // namespace nodlab::cli
