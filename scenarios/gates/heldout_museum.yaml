# CI gate on a held-out floor (README, "Held-out floors"): once round the museum's ring gallery
# (~70 m at 1 m/s) from the entrance hall and back. Its walls are curved throughout, and a
# 100 degree arc of them is plain, where the walls fit a turn about the gallery's centre as well as
# the truth: only the autopilot's heading tells how far each sweep turned. With the heading held
# no tighter than the tilt, the run lost about 20 degrees about the centre on the plain arc: on
# this seed 10.3 % drift, ATE 3.84 m; with only the start's heading held, 7.7 %, 2.95 m; with only
# the motion's, 7.0 %, 2.73 m; with both (slam/README.md), 0.03 %, 0.085 m, map error p95
# 0.052 m. Seeds 1-8 then gave 0.02-0.04 % and ATE 0.085-0.22 m. With a plane's faces told apart
# as well (slam/README.md), this seed gives 0.03 %, 0.126 m, 0.060 m; with the gyro's scale drawn
# and learnt, 0.03 %, 0.137 m, 0.061 m, and seeds 1-4 0.097-0.164 m; with the map's lines kept
# to a feature's side of parallel edges (the defaults since), 0.03 %, 0.093 m, 0.054 m, and
# seeds 1-4 0.093-0.176 m.
world: ../../sim/worlds/museum_rotunda.xml
environment: indoor
seed: 3
mission:
  takeoff_xy_m: [0.0, -16.0]
  takeoff_yaw_rad: 1.5708
  takeoff_height_m: 1.5
  speed_mps: 1.0
  turn_rate_radps: 1.0
  waypoints_m:
    - [0.0, -9.75, 1.5]     # north through the opening into the gallery
    - [3.731, -9.008, 1.5]   # once round anticlockwise: the plain arc is 30-130 degrees
    - [6.894, -6.894, 1.5]
    - [9.008, -3.731, 1.5]
    - [9.75, 0.0, 1.5]
    - [9.008, 3.731, 1.5]
    - [6.894, 6.894, 1.5]
    - [3.731, 9.008, 1.5]
    - [0.0, 9.75, 1.5]
    - [-3.731, 9.008, 1.5]
    - [-6.894, 6.894, 1.5]
    - [-9.008, 3.731, 1.5]
    - [-9.75, 0.0, 1.5]
    - [-9.008, -3.731, 1.5]
    - [-6.894, -6.894, 1.5]
    - [-3.731, -9.008, 1.5]
    - [0.0, -9.75, 1.5]
gate:
  max_drift_pct: 0.5
  max_ate_m: 0.2
  max_map_error_p95_m: 0.1
