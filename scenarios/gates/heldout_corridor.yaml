# CI gate on a held-out floor (README, "Held-out floors"): the office floor's 40.85 m corridor
# east and back at 1 m/s, seed 44. For 5-10 s at a time nothing the LiDAR sees lies along the
# corridor, so the velocity carried along it is the IMU's alone, and the autopilot's tilt error
# leaks into it. On this seed, before that velocity kept only the IMU's change that stands clear
# of the IMU's error (slam/README.md, "Where this departs from LOAM", 7100679), the run ended
# 12.35 % off (ATE 5.69 m); with it 0.02 %, ATE 0.25 m. Over seeds 1-48 it gives 47 within 1 %.
# The budgets are tight on purpose: the weighing undone fails here (tests/scenario_gates_test.cc).
world: ../../sim/worlds/office_long_corridor.xml
environment: indoor
seed: 44
mission:
  takeoff_xy_m: [-2.5, 0.0]
  takeoff_height_m: 1.5
  speed_mps: 1.0
  turn_rate_radps: 1.0
  waypoints_m:
    - [43.5, 0.0, 1.5]     # the whole corridor east, into office E
    - [43.5, 2.4, 1.5]     # round the desk block in office E
    - [49.2, 2.4, 1.5]
    - [49.2, -2.4, 1.5]
    - [43.5, -2.4, 1.5]
    - [43.5, 0.0, 1.5]     # then the whole corridor back west to the take-off point
gate:
  max_drift_pct: 0.5
  max_ate_m: 0.5
