# Held-out validation (a floor the SLAM was not developed on): a hotel floor's guest corridor
# (~70 m). Take off in the lift lobby, fly the whole 32 m corridor east to its dead end, turn and
# fly back to land in the lobby. Tests LiDAR odometry and mapping along a narrow corridor whose
# structure repeats every 4 m (a door alcove either side), where a match one door off fits as
# well as the true one.
world: ../../sim/worlds/hotel_corridor.xml
environment: indoor
seed: 1
mission:
  takeoff_xy_m: [-3.0, 0.0]
  takeoff_height_m: 1.5
  speed_mps: 1.0
  turn_rate_radps: 1.0
  waypoints_m:
    - [30.8, 0.0, 1.5]     # the whole corridor east, to 1.2 m short of the stair door
    - [-3.0, 0.0, 1.5]     # back west into the lobby to land
