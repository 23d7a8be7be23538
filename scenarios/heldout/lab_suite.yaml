# Held-out validation (a floor the SLAM was not developed on): once round the lab suite through
# nine doorways and eight rooms (~64 m). Take off in the write-up room W, fly east into the hallway,
# north into lab N1, east through labs N1 and N2 (under a suspended ceiling) into office N3, east
# into lab E, south across it, west into lab S3, west through labs S3, S2 and S1 under the ducts,
# and west into room W to land. Every doorway (1.2 m x 2.1 m) is flown straight through on its
# centre line. Tests LiDAR odometry in small rooms whose view is cut off at each doorway.
world: ../../sim/worlds/lab_suite.xml
environment: indoor
seed: 1
mission:
  takeoff_xy_m: [-3.15, 0.0]
  takeoff_height_m: 1.5
  speed_mps: 1.0
  turn_rate_radps: 1.0
  waypoints_m:
    - [3.0, 0.0, 1.5]      # east through door_lintel_w_hall and along the hallway
    - [3.0, 4.3, 1.5]      # north through door_lintel_n1 into lab N1
    - [14.8, 4.3, 1.5]     # east through door_lintel_n1_n2 and door_lintel_n2_n3 into office N3
    - [14.8, 2.1, 1.5]
    - [20.45, 2.1, 1.5]    # east through door_lintel_n3_e into lab E
    - [20.45, -2.1, 1.5]   # south across lab E
    - [14.3, -2.1, 1.5]    # west through door_lintel_e_s3 into lab S3
    - [14.3, -4.3, 1.5]
    - [2.5, -4.3, 1.5]     # west through door_lintel_s2_s3 and door_lintel_s1_s2 into lab S1
    - [2.5, -2.1, 1.5]
    - [-3.15, -2.1, 1.5]   # west through door_lintel_s1_w into room W, then north to the take-off point
