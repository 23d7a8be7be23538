# Held-out validation (a floor the SLAM was not developed on): once round the atrium floor (~70 m).
# Take off in the lobby, fly south and west along the south gallery with a detour through office
# S1 (in by its east door, out by its west door), north up the west gallery, across the 45 degree
# chamfered corner, east along the north gallery under the bulkhead and back south through the
# lobby to land. Tests LiDAR odometry beside railings over a 7 m void (where the floor drops away
# from half the view), under ceilings of 2.4-3.4 m and past walls that are not axis-aligned.
world: ../../sim/worlds/atrium_floor.xml
environment: indoor
seed: 1
mission:
  takeoff_xy_m: [11.0, 0.0]
  takeoff_height_m: 1.5
  speed_mps: 1.0
  turn_rate_radps: 1.0
  waypoints_m:
    - [11.0, -5.85, 1.5]   # south through the lobby
    - [3.0, -5.85, 1.5]    # west along the south gallery
    - [3.0, -9.0, 1.5]     # through door_lintel_office_s1_east into office S1
    - [-1.0, -9.0, 1.5]
    - [-1.0, -5.85, 1.5]   # out through door_lintel_office_s1_west
    - [-9.25, -5.85, 1.5]
    - [-9.25, 5.0, 1.5]    # north up the west gallery
    - [-8.5, 5.85, 1.5]    # across the chamfered corner
    - [11.0, 5.85, 1.5]    # east along the north gallery, then south to the take-off point
