# Held-out validation (a floor the SLAM was not developed on): a museum's round hall and ring gallery
# (~130 m). Take off in the entrance hall, fly north into the ring gallery, once round it anticlockwise
# (curved walls throughout, paintings and display cases but for a plain 100 degree arc), on through a door
# into the rotunda and half round it clockwise between its columns and wall, out through the other door and
# back through the gallery to the take-off point to land. Tests LiDAR odometry where no wall is flat for
# more than a metre: a curved corridor is unconstrained in rotation about its centre bar what is on its walls.
world: ../../sim/worlds/museum_rotunda.xml
environment: indoor
seed: 1
mission:
  takeoff_xy_m: [0.0, -16.0]
  takeoff_yaw_rad: 1.5708
  takeoff_height_m: 1.5
  speed_mps: 1.0
  turn_rate_radps: 1.0
  waypoints_m:
    - [0.0, -9.75, 1.5]   # north through the opening into the gallery
    - [3.731, -9.008, 1.5]   # the whole gallery anticlockwise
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
    - [3.731, -9.008, 1.5]
    - [6.894, -6.894, 1.5]
    - [4.773, -4.773, 1.5]   # through the door into the rotunda, between the columns and the wall
    - [2.583, -6.236, 1.5]   # half round the rotunda clockwise
    - [0.0, -6.75, 1.5]
    - [-2.583, -6.236, 1.5]
    - [-4.773, -4.773, 1.5]
    - [-6.236, -2.583, 1.5]
    - [-6.75, 0.0, 1.5]
    - [-6.236, 2.583, 1.5]
    - [-4.773, 4.773, 1.5]
    - [-6.894, 6.894, 1.5]   # out through the door at 135 degrees into the gallery
    - [-9.008, 3.731, 1.5]   # the gallery anticlockwise past the paintings to the opening
    - [-9.75, 0.0, 1.5]
    - [-9.008, -3.731, 1.5]
    - [-6.894, -6.894, 1.5]
    - [-3.731, -9.008, 1.5]
    - [0.0, -9.75, 1.5]
