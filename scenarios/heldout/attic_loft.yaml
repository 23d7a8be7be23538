# Held-out validation (a floor the SLAM was not developed on): a loft under a pitched roof (~69 m).
# Take off at the west gable, fly east under the ridge, back west along the south slope past the
# chimney breast, east along the north slope to the water tank, and back under the ridge to the
# take-off point to land. Tests LiDAR odometry and mapping where, but for the floor and the two
# gables, every plane is sloped at 40 degrees, and the rafters repeat every 0.6 m along the
# flight axis.
world: ../../sim/worlds/attic_loft.xml
environment: indoor
seed: 1
mission:
  takeoff_xy_m: [2.0, 4.0]
  takeoff_yaw_rad: 0.0
  takeoff_height_m: 1.6
  speed_mps: 1.0
  turn_rate_radps: 1.0
  waypoints_m:
    - [18.0, 4.0, 1.6]     # east under the ridge
    - [18.0, 2.3, 1.6]
    - [2.0, 2.3, 1.6]      # west along the south slope, past the chimney breast
    - [2.0, 5.7, 1.6]
    - [15.5, 5.7, 1.6]     # east along the north slope to the water tank
    - [15.5, 4.0, 1.6]
    - [2.0, 4.0, 1.6]      # west under the ridge to the take-off point to land
