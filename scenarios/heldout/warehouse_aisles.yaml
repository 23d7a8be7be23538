# Held-out validation (a floor the SLAM was not developed on): a serpentine through the warehouse
# hall's racking (~107 m). Take off in the loading area, fly aisle C west through both rack blocks
# and the cross aisle, south along the west wall, aisle A east, north up the main aisle beside the
# loading area, aisle D west to the cross aisle, north through it, and back east along the north
# wall to land. Tests LiDAR odometry in 2.8 m aisles between racks 3.2-6.2 m tall (posts, beams,
# pallet loads with gaps) under a 7 m roof, and in the open loading area.
world: ../../sim/worlds/warehouse_aisles.xml
environment: indoor
seed: 1
mission:
  takeoff_xy_m: [9.5, 0.25]
  takeoff_height_m: 1.5
  speed_mps: 1.0
  turn_rate_radps: 1.0
  waypoints_m:
    - [-16.5, 0.25, 1.5]   # aisle C west, through both blocks and the cross aisle
    - [-16.5, -7.55, 1.5]  # south along the west wall
    - [6.0, -7.55, 1.5]    # aisle A east
    - [6.0, 4.15, 1.5]     # north up the main aisle between the racks and the loading area
    - [-5.0, 4.15, 1.5]    # aisle D west to the cross aisle
    - [-5.0, 9.0, 1.5]     # north through the cross aisle
    - [9.5, 9.0, 1.5]      # east along the north wall, then south to the take-off point
