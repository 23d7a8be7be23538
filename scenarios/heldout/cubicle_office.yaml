# Held-out validation (a floor the SLAM was not developed on): an open-plan office of cubicles
# (~88 m). Take off in the main aisle, fly east along it between the columns, down the east
# perimeter, west along the window wall, north up the cross aisle, west along the main aisle, up
# the west wall and along the north wall, south down the aisle by the lift core and back to the
# take-off point to land. Tests LiDAR odometry and mapping where most planes below head height are
# desk partitions 4 cm thick, seen from both sides, their two faces often within one map voxel.
world: ../../sim/worlds/cubicle_office.xml
environment: indoor
seed: 1
mission:
  takeoff_xy_m: [2.5, 8.0]
  takeoff_yaw_rad: 0.0
  takeoff_height_m: 1.5
  speed_mps: 1.0
  turn_rate_radps: 1.0
  waypoints_m:
    - [23.1, 8.0, 1.5]     # east along the main aisle between the columns
    - [23.1, 0.9, 1.5]     # south down the east perimeter
    - [12.0, 0.9, 1.5]     # west along the window wall
    - [12.0, 8.0, 1.5]     # north up the cross aisle
    - [0.9, 8.0, 1.5]      # west along the main aisle
    - [0.9, 15.1, 1.5]     # north along the west wall
    - [8.4, 15.1, 1.5]     # east along the north wall
    - [8.4, 8.0, 1.5]      # south down the aisle by the lift core
    - [2.5, 8.0, 1.5]      # west to the take-off point to land
