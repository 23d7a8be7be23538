<mujoco model="courtyard">
  <!-- nodlab static world: outdoor courtyard about 40 m x 30 m (x -20..20, y -15..15) surrounded by -->
  <!-- building blocks 6-15 m tall with gaps between them; trees, benches, lamp posts, a mesh fountain. -->
  <!-- Ground plane top face z = 0, open sky. The fountain mesh path is relative to this file. -->
  <!-- Static geometry only; the vehicle is added by the simulator. -->
  <compiler angle="radian"/>

  <asset>
    <mesh name="fountain" file="meshes/fountain.obj"/>
  </asset>

  <worldbody>
    <light name="light_sun" directional="true" castshadow="false" pos="0 0 50" dir="0.35 0.25 -1" diffuse="0.8 0.8 0.75" specular="0.1 0.1 0.1"/>
    <light name="light_sky_fill" directional="true" castshadow="false" pos="0 0 50" dir="-0.3 -0.4 -1" diffuse="0.3 0.3 0.35" specular="0.1 0.1 0.1"/>

    <!-- ground plane (top face z = 0); open sky, no ceiling -->
    <geom name="floor" type="plane" pos="0 0 0" size="40 35 0.1" rgba="0.36 0.38 0.33 1"/>

    <!-- building blocks around the courtyard (open area about x -20..20, y -15..15), with gaps -->
    <geom name="building_north_1" type="box" pos="-17 20.25 6" size="9 4.75 6" rgba="0.78 0.74 0.68 1"/>
    <geom name="building_north_2" type="box" pos="5 19.5 4.5" size="9 4.5 4.5" rgba="0.70 0.66 0.62 1"/>
    <geom name="building_north_3" type="box" pos="23 21 7.5" size="5 5 7.5" rgba="0.82 0.80 0.76 1"/>
    <geom name="building_south_1" type="box" pos="-16 -20 4" size="11 5 4" rgba="0.70 0.66 0.62 1"/>
    <geom name="building_south_2" type="box" pos="6 -19.75 3" size="6 4.25 3" rgba="0.78 0.74 0.68 1"/>
    <geom name="building_south_3" type="box" pos="21.5 -20.5 7" size="5.5 5.5 7" rgba="0.82 0.80 0.76 1"/>
    <geom name="building_west_1" type="box" pos="-26 -4.5 5" size="5 7.5 5" rgba="0.78 0.74 0.68 1"/>
    <geom name="building_west_2" type="box" pos="-25.25 10 3.5" size="4.75 3 3.5" euler="0 0 0.12" rgba="0.82 0.80 0.76 1"/>
    <geom name="building_east_1" type="box" pos="25.5 -7.5 5.5" size="4.5 5.5 5.5" rgba="0.70 0.66 0.62 1"/>
    <geom name="building_east_2" type="box" pos="24.75 7.5 6.5" size="4.25 5.5 6.5" rgba="0.78 0.74 0.68 1"/>

    <!-- fountain (mesh, OBJ) at the courtyard centre, with a central spout column -->
    <geom name="fountain_basin" type="mesh" mesh="fountain" pos="0 0 0" rgba="0.62 0.64 0.68 1"/>
    <geom name="fountain_spout" type="cylinder" pos="0 0 0.8" size="0.15 0.8" rgba="0.62 0.64 0.68 1"/>

    <!-- trees: cylinder trunk + ellipsoid canopy -->
    <geom name="tree_trunk_1" type="cylinder" pos="-12 -13.3 1.65" size="0.2 1.65" rgba="0.40 0.28 0.18 1"/>
    <geom name="tree_canopy_1" type="ellipsoid" pos="-12 -13.3 4.3" size="1.3 1.3 1.3" rgba="0.22 0.45 0.20 1"/>
    <geom name="tree_trunk_2" type="cylinder" pos="-2.5 -13.3 1.65" size="0.2 1.65" rgba="0.40 0.28 0.18 1"/>
    <geom name="tree_canopy_2" type="ellipsoid" pos="-2.5 -13.3 4.3" size="1.3 1.3 1.3" rgba="0.22 0.45 0.20 1"/>
    <geom name="tree_trunk_3" type="cylinder" pos="0 -11 1.65" size="0.2 1.65" rgba="0.40 0.28 0.18 1"/>
    <geom name="tree_canopy_3" type="ellipsoid" pos="0 -11 4.3" size="1.6 1.6 1.3" rgba="0.22 0.45 0.20 1"/>
    <geom name="tree_trunk_4" type="cylinder" pos="8 -13.3 1.65" size="0.2 1.65" rgba="0.40 0.28 0.18 1"/>
    <geom name="tree_canopy_4" type="ellipsoid" pos="8 -13.3 4.3" size="1.3 1.3 1.3" rgba="0.22 0.45 0.20 1"/>
    <geom name="tree_trunk_5" type="cylinder" pos="13.5 -13.3 1.65" size="0.2 1.65" rgba="0.40 0.28 0.18 1"/>
    <geom name="tree_canopy_5" type="ellipsoid" pos="13.5 -13.3 4.3" size="1.3 1.3 1.3" rgba="0.22 0.45 0.20 1"/>
    <geom name="tree_trunk_6" type="cylinder" pos="-14 13.3 1.65" size="0.2 1.65" rgba="0.40 0.28 0.18 1"/>
    <geom name="tree_canopy_6" type="ellipsoid" pos="-14 13.3 4.3" size="1.3 1.3 1.3" rgba="0.22 0.45 0.20 1"/>
    <geom name="tree_trunk_7" type="cylinder" pos="-6 13.3 1.65" size="0.2 1.65" rgba="0.40 0.28 0.18 1"/>
    <geom name="tree_canopy_7" type="ellipsoid" pos="-6 13.3 4.3" size="1.3 1.3 1.3" rgba="0.22 0.45 0.20 1"/>
    <geom name="tree_trunk_8" type="cylinder" pos="2 13.3 1.65" size="0.2 1.65" rgba="0.40 0.28 0.18 1"/>
    <geom name="tree_canopy_8" type="ellipsoid" pos="2 13.3 4.3" size="1.3 1.3 1.3" rgba="0.22 0.45 0.20 1"/>
    <geom name="tree_trunk_9" type="cylinder" pos="10 13.3 1.65" size="0.2 1.65" rgba="0.40 0.28 0.18 1"/>
    <geom name="tree_canopy_9" type="ellipsoid" pos="10 13.3 4.3" size="1.3 1.3 1.3" rgba="0.22 0.45 0.20 1"/>
    <geom name="tree_trunk_10" type="cylinder" pos="-19 -8 1.65" size="0.2 1.65" rgba="0.40 0.28 0.18 1"/>
    <geom name="tree_canopy_10" type="ellipsoid" pos="-19 -8 4.3" size="1.3 1.3 1.3" rgba="0.22 0.45 0.20 1"/>
    <geom name="tree_trunk_11" type="cylinder" pos="-19 -1 1.65" size="0.2 1.65" rgba="0.40 0.28 0.18 1"/>
    <geom name="tree_canopy_11" type="ellipsoid" pos="-19 -1 4.3" size="1.3 1.3 1.3" rgba="0.22 0.45 0.20 1"/>
    <geom name="tree_trunk_12" type="cylinder" pos="19 -7 1.65" size="0.2 1.65" rgba="0.40 0.28 0.18 1"/>
    <geom name="tree_canopy_12" type="ellipsoid" pos="19 -7 4.3" size="1.3 1.3 1.3" rgba="0.22 0.45 0.20 1"/>
    <geom name="tree_trunk_13" type="cylinder" pos="19 0 1.65" size="0.2 1.65" rgba="0.40 0.28 0.18 1"/>
    <geom name="tree_canopy_13" type="ellipsoid" pos="19 0 4.3" size="1.3 1.3 1.3" rgba="0.22 0.45 0.20 1"/>
    <geom name="tree_trunk_14" type="cylinder" pos="19 7 1.65" size="0.2 1.65" rgba="0.40 0.28 0.18 1"/>
    <geom name="tree_canopy_14" type="ellipsoid" pos="19 7 4.3" size="1.3 1.3 1.3" rgba="0.22 0.45 0.20 1"/>
    <geom name="tree_trunk_15" type="cylinder" pos="-8 -5 1.65" size="0.2 1.65" rgba="0.40 0.28 0.18 1"/>
    <geom name="tree_canopy_15" type="ellipsoid" pos="-8 -5 4.3" size="1.6 1.6 1.3" rgba="0.22 0.45 0.20 1"/>
    <geom name="tree_trunk_16" type="cylinder" pos="8 5 1.65" size="0.2 1.65" rgba="0.40 0.28 0.18 1"/>
    <geom name="tree_canopy_16" type="ellipsoid" pos="8 5 4.3" size="1.6 1.6 1.3" rgba="0.22 0.45 0.20 1"/>
    <geom name="tree_trunk_17" type="cylinder" pos="-8 6 1.65" size="0.2 1.65" rgba="0.40 0.28 0.18 1"/>
    <geom name="tree_canopy_17" type="ellipsoid" pos="-8 6 4.3" size="1.6 1.6 1.3" rgba="0.22 0.45 0.20 1"/>
    <geom name="tree_trunk_18" type="cylinder" pos="9 -5 1.65" size="0.2 1.65" rgba="0.40 0.28 0.18 1"/>
    <geom name="tree_canopy_18" type="ellipsoid" pos="9 -5 4.3" size="1.6 1.6 1.3" rgba="0.22 0.45 0.20 1"/>

    <!-- benches (seat + backrest), some rotated about z -->
    <geom name="bench_seat_1" type="box" pos="-10 -8.5 0.225" size="0.9 0.25 0.225" euler="0 0 3.1416" rgba="0.50 0.35 0.20 1"/>
    <geom name="bench_back_1" type="box" pos="-10 -8.7 0.6" size="0.9 0.05 0.25" euler="0 0 3.1416" rgba="0.50 0.35 0.20 1"/>
    <geom name="bench_seat_2" type="box" pos="10 8.5 0.225" size="0.9 0.25 0.225" rgba="0.50 0.35 0.20 1"/>
    <geom name="bench_back_2" type="box" pos="10 8.7 0.6" size="0.9 0.05 0.25" rgba="0.50 0.35 0.20 1"/>
    <geom name="bench_seat_3" type="box" pos="0 3.2 0.225" size="0.9 0.25 0.225" rgba="0.50 0.35 0.20 1"/>
    <geom name="bench_back_3" type="box" pos="0 3.4 0.6" size="0.9 0.05 0.25" rgba="0.50 0.35 0.20 1"/>
    <geom name="bench_seat_4" type="box" pos="0 -3.2 0.225" size="0.9 0.25 0.225" euler="0 0 3.1416" rgba="0.50 0.35 0.20 1"/>
    <geom name="bench_back_4" type="box" pos="0 -3.4 0.6" size="0.9 0.05 0.25" euler="0 0 3.1416" rgba="0.50 0.35 0.20 1"/>
    <geom name="bench_seat_5" type="box" pos="-3.2 0 0.225" size="0.9 0.25 0.225" euler="0 0 1.5708" rgba="0.50 0.35 0.20 1"/>
    <geom name="bench_back_5" type="box" pos="-3.4 0 0.6" size="0.9 0.05 0.25" euler="0 0 1.5708" rgba="0.50 0.35 0.20 1"/>
    <geom name="bench_seat_6" type="box" pos="3.2 0 0.225" size="0.9 0.25 0.225" euler="0 0 -1.5708" rgba="0.50 0.35 0.20 1"/>
    <geom name="bench_back_6" type="box" pos="3.4 0 0.6" size="0.9 0.05 0.25" euler="0 0 -1.5708" rgba="0.50 0.35 0.20 1"/>
    <geom name="bench_seat_7" type="box" pos="-12 8.6 0.225" size="0.9 0.25 0.225" euler="0 0 0.3" rgba="0.50 0.35 0.20 1"/>
    <geom name="bench_back_7" type="box" pos="-12.0591 8.7911 0.6" size="0.9 0.05 0.25" euler="0 0 0.3" rgba="0.50 0.35 0.20 1"/>
    <geom name="bench_seat_8" type="box" pos="12 -8.6 0.225" size="0.9 0.25 0.225" euler="0 0 2.8416" rgba="0.50 0.35 0.20 1"/>
    <geom name="bench_back_8" type="box" pos="11.9409 -8.7911 0.6" size="0.9 0.05 0.25" euler="0 0 2.8416" rgba="0.50 0.35 0.20 1"/>

    <!-- lamp posts and planters -->
    <geom name="lamp_post_1" type="cylinder" pos="-13.5 -5.5 2" size="0.08 2" rgba="0.2 0.2 0.22 1"/>
    <geom name="lamp_head_1" type="sphere" pos="-13.5 -5.5 4.1" size="0.2" rgba="0.95 0.95 0.8 1"/>
    <geom name="lamp_post_2" type="cylinder" pos="13.5 5.5 2" size="0.08 2" rgba="0.2 0.2 0.22 1"/>
    <geom name="lamp_head_2" type="sphere" pos="13.5 5.5 4.1" size="0.2" rgba="0.95 0.95 0.8 1"/>
    <geom name="lamp_post_3" type="cylinder" pos="-5.5 8.5 2" size="0.08 2" rgba="0.2 0.2 0.22 1"/>
    <geom name="lamp_head_3" type="sphere" pos="-5.5 8.5 4.1" size="0.2" rgba="0.95 0.95 0.8 1"/>
    <geom name="lamp_post_4" type="cylinder" pos="5.5 -8.5 2" size="0.08 2" rgba="0.2 0.2 0.22 1"/>
    <geom name="lamp_head_4" type="sphere" pos="5.5 -8.5 4.1" size="0.2" rgba="0.95 0.95 0.8 1"/>
    <geom name="planter_west" type="box" pos="-13.75 0 0.4" size="0.75 1 0.4" rgba="0.55 0.5 0.45 1"/>
    <geom name="planter_east" type="box" pos="13.75 0 0.4" size="0.75 1 0.4" rgba="0.55 0.5 0.45 1"/>
    <geom name="low_wall_gap_north" type="box" pos="-6 16.65 0.5" size="1.5 0.15 0.5" rgba="0.6 0.58 0.55 1"/>
  </worldbody>
</mujoco>
