# CI gate: the mission of scenarios/room_turn.yaml with regression budgets.
# Sharp heading-turn test in one closed 7 m x 6 m x 3 m room (~14.7 m): from the room centre fly a 3 m
# square (corners at +-1.5 m) with 135 and 90 degree in-place turns and height changes between 1.2 and
# 1.5 m, then a 180 degree reversal and a return to the centre. Tests LiDAR odometry and mapping under
# fast yaw changes with short ranges (1-4 m) to walls and furniture.
world: ../../sim/worlds/closed_room.xml
environment: indoor
seed: 1
mission:
  takeoff_xy_m: [0.0, 0.0]
  takeoff_height_m: 1.2
  speed_mps: 1.0
  turn_rate_radps: 1.0
  waypoints_m:
    - [1.5, -1.5, 1.2]
    - [1.5, 1.5, 1.5]      # 135 degree turn before this leg
    - [-1.5, 1.5, 1.5]     # 90 degrees
    - [-1.5, -1.5, 1.2]    # 90 degrees
    - [-1.5, 0.5, 1.2]     # 180 degree reversal, then ~108 degrees back toward the centre
gate:
  max_drift_pct: 0.5         # half the paper's target; seeds 1-4 gave 0.02-0.13%
  max_ate_m: 0.1             # seeds 1-4: 0.042-0.045 m
  max_map_error_p95_m: 0.1   # seeds 1-4: 0.02-0.03 m
