# Outdoor loop around a 40 m x 30 m courtyard (~116 m) at 2.0 m height: a rectangle between the tree
# rows and the central fountain, with a slalom around a tree on the south side and a dip toward the
# fountain on the north side. Building blocks 6-15 m tall with gaps, trees, benches and lamp posts give
# sparse, irregular LiDAR features and many rays returning no hit (open sky), testing LiDAR odometry
# outdoors and loop closure at the take-off point.
world: ../sim/worlds/courtyard.xml
environment: outdoor
seed: 1
mission:
  takeoff_xy_m: [-17.0, -11.0]
  takeoff_height_m: 2.0
  speed_mps: 1.0
  turn_rate_radps: 1.0
  waypoints_m:
    - [-5.0, -11.0, 2.0]
    - [0.0, -8.0, 2.0]     # slalom around tree_trunk_3 at (0, -11)
    - [5.0, -11.0, 2.0]
    - [17.0, -11.0, 2.0]
    - [17.0, 11.0, 2.0]
    - [4.0, 11.0, 2.0]
    - [0.0, 7.5, 2.0]      # dip toward the fountain between the north tree row and the benches
    - [-4.0, 11.0, 2.0]
    - [-17.0, 11.0, 2.0]
