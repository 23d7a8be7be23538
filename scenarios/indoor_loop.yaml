# Indoor SLAM loop on one building floor (~116 m): take-off in the open hall, east along corridor_south
# with a detour through room S3 (in by door_room_s3_west, out by door_room_s3_east), north up
# corridor_east, west along corridor_north with a detour through conference room N2 (door_room_n2_east
# -> door_room_n2_west), then south straight through room W (door_room_w_north -> door_room_w_south)
# and back along corridor_south to the hall to land. Tests LiDAR odometry in 2.0-2.4 m corridors, 1.0 m
# doorway transits, in-place turns at every waypoint and loop closure on revisited corridor segments.
world: ../sim/worlds/building_floor.xml
environment: indoor
seed: 1
mission:
  takeoff_xy_m: [-10.0, -1.0]
  takeoff_height_m: 1.5
  speed_mps: 1.0
  turn_rate_radps: 1.0
  waypoints_m:
    - [-10.0, -5.0, 1.5]   # corridor_south, via the hall's south opening
    - [1.0, -5.0, 1.5]
    - [1.0, -9.0, 1.5]     # through door_room_s3_west into room S3
    - [8.0, -9.0, 1.5]
    - [8.0, -5.0, 1.5]     # out through door_room_s3_east
    - [18.8, -5.0, 1.5]    # east end of corridor_south
    - [18.8, 5.1, 1.5]     # up corridor_east
    - [-2.0, 5.1, 1.5]     # west along corridor_north
    - [-2.0, 9.3, 1.5]     # through door_room_n2_east into room N2
    - [-7.0, 9.3, 1.5]
    - [-7.0, 5.1, 1.5]     # out through door_room_n2_west
    - [-17.0, 5.1, 1.5]
    - [-17.0, -5.0, 1.5]   # through room W: door_room_w_north then door_room_w_south
    - [-10.0, -5.0, 1.5]   # then back north through the hall opening to the take-off point
