# CI gate on a held-out floor (README, "Held-out floors"): from the lobby of the two-storey floor
# into the stair hall, up its well to the upper storey, a leg into the office and back, then down
# to land (~60 m at 1 m/s). The upper storey's floor lies on the slab 0.3 m above the lobby's
# ceiling, which is all the map holds there on first entering: unless the mapping tells a face
# seen from above from one seen from below (slam/README.md), the floor takes the ceiling for its
# plane and the whole storey is mapped 0.3 m low: seeds 1-4 then gave ATE 0.21-0.22 m and map
# error p95 0.28-0.29 m; telling the faces apart, 0.061-0.080 m and 0.044-0.083 m (seed 1:
# 0.02 % / 0.080 m / 0.083 m). With the gyro's scale drawn and learnt, seeds 1-4 give
# 0.060-0.083 m and 0.04-0.08 m; with the map's lines kept to a feature's side of parallel edges
# (the defaults since), 0.061-0.080 m and 0.04-0.08 m.
world: ../../sim/worlds/stairwell_two_storey.xml
environment: indoor
seed: 1
mission:
  takeoff_xy_m: [14.0, 4.0]
  takeoff_yaw_rad: 0.0
  takeoff_height_m: 1.5
  speed_mps: 1.0
  turn_rate_radps: 1.0
  waypoints_m:
    - [19.9, 4.0, 1.5]     # through the ground floor's door into the stair hall's well
    - [19.9, 4.0, 4.8]     # climb the well to the upper storey
    - [14.0, 4.0, 4.8]     # through the upper door into the office
    - [14.0, 10.3, 4.8]
    - [6.0, 10.3, 4.8]     # west along the kitchenette and desks
    - [14.0, 10.3, 4.8]
    - [14.0, 4.0, 4.8]
    - [19.9, 4.0, 4.8]     # back into the well
    - [19.9, 4.0, 1.5]     # down to the ground floor, then back to the take-off point to land
gate:
  max_drift_pct: 0.5
  max_ate_m: 0.12
  max_map_error_p95_m: 0.1
