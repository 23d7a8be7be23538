# Held-out validation (a floor the SLAM was not developed on): once round a school floor's ring
# corridor (~100 m). Take off in the stair hall, fly east into the corridor's west leg, south, then
# the whole ring anticlockwise (south leg east past the lockers, east leg north past the fire door,
# north leg west along the plain courtyard wall, west leg south) and back west into the stair hall
# to land. Tests LiDAR odometry in a 2.4 m corridor whose 30 m legs are held along their axis only
# by doors every 7.5 m, window reveals on one side and the corners.
world: ../../sim/worlds/school_ring.xml
environment: indoor
seed: 1
mission:
  takeoff_xy_m: [-4.0, 8.0]
  takeoff_height_m: 1.5
  speed_mps: 1.0
  turn_rate_radps: 1.0
  waypoints_m:
    - [0.0, 8.0, 1.5]      # east through the stair hall's opening into the west leg
    - [0.0, 0.0, 1.5]      # south to the ring's south-west corner
    - [30.0, 0.0, 1.5]     # the south leg east
    - [30.0, 16.0, 1.5]    # the east leg north
    - [0.0, 16.0, 1.5]     # the north leg west
    - [0.0, 8.0, 1.5]      # the west leg south
    - [-4.0, 8.0, 1.5]     # back into the stair hall to the take-off point
