# CI gate: a short outdoor leg of the courtyard mission (~71 m at 1.5 m/s): the slalom around a
# tree trunk to the east side of the courtyard and back, where the LiDAR's ranges are long and
# the surfaces few. Budgets as in indoor_short.yaml, against the 2.5% outdoor target.
world: ../../sim/worlds/courtyard.xml
environment: outdoor
seed: 1
mission:
  takeoff_xy_m: [-17.0, -11.0]
  takeoff_height_m: 2.0
  speed_mps: 1.5
  turn_rate_radps: 1.0
  waypoints_m:
    - [-5.0, -11.0, 2.0]
    - [0.0, -8.0, 2.0]     # slalom around tree_trunk_3 at (0, -11)
    - [5.0, -11.0, 2.0]
    - [17.0, -11.0, 2.0]
    - [5.0, -11.0, 2.0]
    - [0.0, -8.0, 2.0]
    - [-5.0, -11.0, 2.0]
gate:
  max_drift_pct: 0.5         # a fifth of the 2.5% outdoor target; seeds 1-4 gave 0.02-0.05%
  max_ate_m: 0.15            # seeds 1-4: 0.051-0.068 m
  max_map_error_p95_m: 0.15  # seeds 1-4: 0.05-0.09 m
