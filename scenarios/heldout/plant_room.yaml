# Held-out validation (a floor the SLAM was not developed on): a building's plant room (~75 m).
# Take off by the west door, fly the aisle between two rows of tanks under the pipe runs, round
# the east end past the electrical panels, back along the north and south sides between the tanks
# and the walls, and to the take-off point to land. Tests LiDAR odometry where most of what is
# seen is curved (tanks, pipes) or thin (pipes of 0.12-0.4 m), and the planes are the floor, the
# roof and the walls behind them.
world: ../../sim/worlds/plant_room.xml
environment: indoor
seed: 1
mission:
  takeoff_xy_m: [1.8, 6.0]
  takeoff_yaw_rad: 0.0
  takeoff_height_m: 1.5
  speed_mps: 1.0
  turn_rate_radps: 1.0
  waypoints_m:
    - [14.3, 6.0, 1.5]     # east along the aisle under the pipe runs
    - [14.3, 11.35, 1.5]   # north past the panels
    - [1.5, 11.35, 1.5]    # west between the north tanks and the wall, under the duct
    - [1.5, 6.0, 1.5]
    - [1.5, 0.65, 1.5]     # south along the west wall
    - [14.3, 0.65, 1.5]    # east between the south tanks and the wall
    - [14.3, 6.0, 1.5]
    - [8.0, 6.0, 1.5]      # back west along the aisle to the take-off point to land
