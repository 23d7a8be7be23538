# Held-out validation (a floor the SLAM was not developed on): two storeys joined by a stair hall
# (~108 m). Take off in the ground floor's lobby, fly round it, through a door into the stair hall,
# climb 3.3 m up its open well beside the dog-leg stair, through the upper door and round the upper
# floor's open-plan office, then back into the stair hall, down the well and round the rest of the
# lobby to the take-off point to land. Tests LiDAR odometry in height: on each storey the floor and
# ceiling are 1.5 m away, in the well they slide past as the vehicle climbs, and each storey is seen
# only from within it and the well.
world: ../../sim/worlds/stairwell_two_storey.xml
environment: indoor
seed: 1
mission:
  takeoff_xy_m: [2.5, 6.0]
  takeoff_yaw_rad: 1.5708
  takeoff_height_m: 1.5
  speed_mps: 1.0
  turn_rate_radps: 1.0
  waypoints_m:
    - [2.5, 10.0, 1.5]     # north along the lobby's seating
    - [14.0, 10.0, 1.5]    # east past the reception and the display case
    - [14.0, 4.0, 1.5]
    - [19.9, 4.0, 1.5]     # through the ground floor's door into the stair hall's well
    - [19.9, 4.0, 4.8]     # climb the well to the upper storey
    - [14.0, 4.0, 4.8]     # through the upper door into the office
    - [14.0, 10.3, 4.8]
    - [3.0, 10.3, 4.8]     # west along the kitchenette and desks
    - [3.0, 1.8, 4.8]      # south past the shelving
    - [14.0, 1.8, 4.8]     # east along the south desks
    - [14.0, 4.0, 4.8]
    - [19.9, 4.0, 4.8]     # back into the well
    - [19.9, 4.0, 1.5]     # down to the ground floor
    - [14.0, 4.0, 1.5]     # back into the lobby
    - [14.0, 2.0, 1.5]
    - [2.5, 2.0, 1.5]      # west along the south wall, then north to the take-off point to land
