# CI gate on a held-out floor (README, "Held-out floors"): once round the school ring (~100 m at
# 1 m/s), seed 2. Along the north leg the plain courtyard wall and doors 7.5 m apart leave the
# mapping degenerate along the axis on most sweeps, so one wrong odometry answer by a door stays
# in the velocity; and the ring's 100 m shows any heading drift. On this seed, before the
# odometry's planes were held by a third scan line (slam/README.md), the half-sweep solve by the
# door at x = 11.25 m came out 0.2 m short and the run ended 1.14 % off (ATE 0.59 m, map error
# p95 0.52 m); with it, 0.01 %, 0.12 m, 0.11 m; with the de-skew also taking the learnt
# accelerometer bias out, 0.01 %, 0.070 m, 0.073 m. Over seeds 1-24 the ring now gives 0.00-0.42 %
# and ATE 0.06-0.29 m; the budgets are tight on purpose, so either change undone fails here. With
# the gyro's scale drawn and learnt, this seed gives 0.01 %, 0.073 m, 0.084 m; with the map's
# lines kept to a feature's side of parallel edges (the defaults since), 0.01 %, 0.073 m, 0.094 m.
world: ../../sim/worlds/school_ring.xml
environment: indoor
seed: 2
mission:
  takeoff_xy_m: [-4.0, 8.0]
  takeoff_height_m: 1.5
  speed_mps: 1.0
  turn_rate_radps: 1.0
  waypoints_m:
    - [0.0, 8.0, 1.5]      # east through the stair hall's opening into the west leg
    - [0.0, 0.0, 1.5]      # south to the ring's south-west corner
    - [30.0, 0.0, 1.5]     # the south leg east
    - [30.0, 16.0, 1.5]    # the east leg north
    - [0.0, 16.0, 1.5]     # the north leg west
    - [0.0, 8.0, 1.5]      # the west leg south
    - [-4.0, 8.0, 1.5]     # back into the stair hall to the take-off point
gate:
  max_drift_pct: 0.5
  max_ate_m: 0.1
  max_map_error_p95_m: 0.1
