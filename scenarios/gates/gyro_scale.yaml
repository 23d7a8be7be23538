# CI gate: the shortened indoor loop of gates/indoor_short.yaml (~52 m at 2 m/s with 1 rad/s
# turns) flown with a gyro whose scale is off by 5 % about z on this seed (imu.gyro_scale_error
# 0.03 per axis; the MPU-6000's tolerance is +-3 %), the SLAM learning that scale from the map's
# turns (slam.heading_scale). Held to the autopilot's heading without learning it, this seed
# misses its ATE and map budgets (0.19 m ATE, map error p95 0.22 m; 0.06 % drift; before the
# mapping's lines kept to the feature's side of two parallel edges it was lost, 5.3 %, 1.46 m);
# tests/scenario_gates_test.cc checks that too.
world: ../../sim/worlds/building_floor.xml
environment: indoor
seed: 4
imu: {gyro_scale_error: 0.03}
slam: {heading_scale: true}
mission:
  takeoff_xy_m: [-10.0, -1.0]
  takeoff_height_m: 1.5
  speed_mps: 2.0
  turn_rate_radps: 1.0
  waypoints_m:
    - [-10.0, -5.0, 1.5]
    - [1.0, -5.0, 1.5]
    - [1.0, -9.0, 1.5]     # through door_room_s3_west into room S3
    - [8.0, -9.0, 1.5]
    - [8.0, -5.0, 1.5]     # out through door_room_s3_east
    - [-10.0, -5.0, 1.5]   # back west along corridor_south, then north to the take-off point
gate:
  max_drift_pct: 0.5         # seeds 1-8 with the scale learnt: 0.01-0.04 %
  max_ate_m: 0.12            # seeds 1-8: 0.041-0.080 m (seed 4: 0.080; unlearnt 0.192)
  max_map_error_p95_m: 0.2   # seeds 1-8: 0.02-0.09 m (seed 4 unlearnt: 0.216)
