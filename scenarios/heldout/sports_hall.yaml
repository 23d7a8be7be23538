# Held-out validation (a floor the SLAM was not developed on): laps of a sports hall (~105 m).
# Take off 4 m from the west wall, fly north, the length of the hall east along the wall bars, south
# past the east backboard, back west along the bleachers, then climb diagonally across the hall's
# middle to 3.5 m and descend back to the take-off point to land. Tests LiDAR odometry in a large,
# sparsely furnished space where most surfaces are 8-20 m away and the floor is the nearest one.
world: ../../sim/worlds/sports_hall.xml
environment: indoor
seed: 1
mission:
  takeoff_xy_m: [4.0, 10.0]
  takeoff_height_m: 1.5
  speed_mps: 1.0
  turn_rate_radps: 1.0
  waypoints_m:
    - [4.0, 16.0, 1.5]     # north
    - [32.0, 16.0, 1.5]    # east along the wall bars
    - [32.0, 7.0, 1.5]     # south past the east backboard
    - [4.0, 7.0, 1.5]      # west along the bleachers
    - [18.0, 12.0, 3.5]    # climb diagonally across the middle
    - [4.0, 10.0, 1.5]     # descend back to the take-off point
