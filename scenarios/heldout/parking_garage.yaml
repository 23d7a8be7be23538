# Held-out validation (a floor the SLAM was not developed on): once round the car park level's
# driving lanes (~124 m). Take off in the cross aisle through the central parking row, fly south
# into the south lane, east past the stair and lift core, north up the east cross lane, west along
# the whole north lane past the foot of the ramp, south down the west cross lane and east along the
# south lane back to the cross aisle to land. Tests LiDAR odometry under a low slab with downstand
# beams, between columns repeated every 8 m in both directions and rows of parked cars.
world: ../../sim/worlds/parking_garage.xml
environment: indoor
seed: 1
mission:
  takeoff_xy_m: [-4.0, -2.0]
  takeoff_height_m: 1.5
  speed_mps: 1.0
  turn_rate_radps: 1.0
  waypoints_m:
    - [-4.0, -8.0, 1.5]    # south out of the cross aisle into the south lane
    - [20.0, -8.0, 1.5]    # east along the south lane
    - [20.0, 8.0, 1.5]     # north up the east cross lane
    - [-20.0, 8.0, 1.5]    # west along the north lane, past the foot of the ramp
    - [-20.0, -8.0, 1.5]   # south down the west cross lane
    - [-4.0, -8.0, 1.5]    # east along the south lane, then north to the take-off point
