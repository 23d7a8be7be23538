# CI gate on a held-out floor (README, "Held-out floors"): a short leg of the atrium mission
# (~42 m at 2 m/s with 1 rad/s turns) on a floor the SLAM was not developed on. From the lobby south
# past the angled facade, west along the south gallery beside the railing and the 7 m void, through
# office S1's two doors and back east along the gallery to the take-off point. The budgets sit
# between what the SLAM achieves (README) and the paper's 1% target, so a change that holds on
# the shipped floors but not on this one fails CI.
world: ../../sim/worlds/atrium_floor.xml
environment: indoor
seed: 1
mission:
  takeoff_xy_m: [11.0, 0.0]
  takeoff_height_m: 1.5
  speed_mps: 2.0
  turn_rate_radps: 1.0
  waypoints_m:
    - [11.0, -5.85, 1.5]   # south through the lobby
    - [3.0, -5.85, 1.5]    # west along the south gallery
    - [3.0, -9.0, 1.5]     # through door_lintel_office_s1_east into office S1
    - [-1.0, -9.0, 1.5]
    - [-1.0, -5.85, 1.5]   # out through door_lintel_office_s1_west
    - [11.0, -5.85, 1.5]   # back east along the gallery, then north to the take-off point
gate:
  max_drift_pct: 0.5         # half the paper's target; seeds 1-4 gave 0.02-0.03%
  max_ate_m: 0.12            # seeds 1-4: 0.043-0.051 m (the defaults)
  max_map_error_p95_m: 0.15  # seeds 1-4: 0.02-0.05 m
