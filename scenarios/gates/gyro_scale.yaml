# CI gate: the shortened indoor loop of gates/indoor_short.yaml (~52 m at 2 m/s with 1 rad/s
# turns) flown with a gyro whose scale is off by 5 % about z on this seed (imu.gyro_scale_error
# 0.03 per axis; the MPU-6000's tolerance is +-3 %), the SLAM learning that scale from the map's
# turns (slam.heading_scale). Held to the autopilot's heading without learning it, this seed is
# lost (5.3 % drift, 1.46 m ATE); tests/scenario_gates_test.cc checks that too.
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
  max_drift_pct: 0.5         # seeds 1-8 with the scale learnt: 0.01-0.04 %; seed 4 unlearnt 5.3 %
  max_ate_m: 0.12            # seeds 1-8: 0.046-0.097 m (seed 4: 0.097)
  max_map_error_p95_m: 0.2   # seeds 1-8: 0.05-0.11 m
