# CI gate: the paper's hardest indoor claim on a shortened leg of the default loop (~52 m of the
# building floor at 2 m/s with 1 rad/s turns): down the south corridor, through room S3's two
# doors and back west along the corridor to the take-off point. The budgets sit between what the SLAM achieves
# (README, "Scenario gates") and the paper's 1% target, so a regression in the sensors or the
# SLAM fails CI before it costs the target.
world: ../../sim/worlds/building_floor.xml
environment: indoor
seed: 1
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
  max_drift_pct: 0.5         # half the paper's target; seeds 1-21 gave 0.01-0.07%
  max_ate_m: 0.12            # seeds 1-21: 0.042-0.077 m (the paper's high-pass, earlier: 0.145-0.327)
  max_map_error_p95_m: 0.2   # seeds 1-21: 0.02-0.08 m
