# Held-out validation (a floor the SLAM was not developed on): the office floor with one long,
# narrow corridor (~113 m). Take off in office W, fly the whole 40.85 m x 1.8 m corridor east, where
# the walls are plain and parallel, into office E, circle its central desk block and fly the
# corridor back west to land. Tests LiDAR odometry where the structure constrains the motion along
# the corridor only through its ends, two side doors and a fire-hose cabinet.
world: ../../sim/worlds/office_long_corridor.xml
environment: indoor
seed: 1
mission:
  takeoff_xy_m: [-2.5, 0.0]
  takeoff_height_m: 1.5
  speed_mps: 1.0
  turn_rate_radps: 1.0
  waypoints_m:
    - [43.5, 0.0, 1.5]     # the whole corridor east, into office E
    - [43.5, 2.4, 1.5]     # round the desk block in office E
    - [49.2, 2.4, 1.5]
    - [49.2, -2.4, 1.5]
    - [43.5, -2.4, 1.5]
    - [43.5, 0.0, 1.5]     # then the whole corridor back west to the take-off point
