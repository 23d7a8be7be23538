# Held-out validation (a floor the SLAM was not developed on): every room of a furnished flat
# (~50 m). Take off in the entrance, fly into the 1.2 m hallway, and from it into the living room,
# the kitchen, both bedrooms and the study through 1.0 m doors, turning at 1 rad/s in rooms 3-5 m
# across, then back along the hallway to the entrance to land. Tests LiDAR odometry where almost
# everything is within 3 m, legs are short and turns many, and each door leaves a 0.2 m margin.
world: ../../sim/worlds/apartment_flat.xml
environment: indoor
seed: 1
mission:
  takeoff_xy_m: [1.5, 1.75]
  takeoff_yaw_rad: 1.5708
  takeoff_height_m: 1.4
  speed_mps: 1.0
  turn_rate_radps: 1.0
  waypoints_m:
    - [1.5, 4.1, 1.4]      # north through the entrance's door into the hallway
    - [2.5, 4.1, 1.4]
    - [2.5, 6.3, 1.4]      # into the living room
    - [4.0, 6.3, 1.4]
    - [2.5, 6.3, 1.4]
    - [2.5, 4.1, 1.4]      # back to the hallway
    - [6.5, 4.1, 1.4]
    - [6.5, 6.1, 1.4]      # into the kitchen
    - [6.5, 4.1, 1.4]
    - [7.0, 4.1, 1.4]
    - [7.0, 2.2, 1.4]      # into bedroom 2
    - [7.0, 4.1, 1.4]
    - [10.0, 4.1, 1.4]
    - [10.0, 6.3, 1.4]     # into bedroom 1
    - [10.0, 4.1, 1.4]
    - [10.5, 4.1, 1.4]
    - [10.5, 2.0, 1.4]     # into the study
    - [10.5, 4.1, 1.4]
    - [1.5, 4.1, 1.4]      # the hallway back west, then down into the entrance to land
