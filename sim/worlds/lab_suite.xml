<mujoco model="lab_suite">
  <!-- nodlab static world (held-out validation): a lab suite, about 30 m x 13.8 m, floor z = 0, ceiling -->
  <!-- z = 2.5. A 17.3 m x 2 m hallway between three north rooms (labs N1, N2, office N3) and three south -->
  <!-- labs (S1-S3), each 5-6 m x 5.5 m, with a write-up room W and lab E (6 m x 6 m) at its ends; -->
  <!-- interconnecting doorways 1.2 m x 2.1 m between neighbouring rooms, door leaves standing open at angles. -->
  <!-- Suspended-ceiling grids in N2 and N3, exposed ducts in S1-S3 and E; benches, shelves, fume cupboards, -->
  <!-- cabinets, gas cylinders and bins. Partitions 0.15 m thick, exterior walls 0.25 m with windows. -->
  <!-- Static geometry only; the vehicle is added by the simulator. -->
  <compiler angle="radian"/>

  <worldbody>
    <light name="light_lab_suite_key" directional="true" castshadow="false" pos="0 0 20" dir="0.3 0.2 -1" diffuse="0.7 0.7 0.7" specular="0.1 0.1 0.1"/>
    <light name="light_lab_suite_fill" directional="true" castshadow="false" pos="0 0 20" dir="-0.4 -0.3 -1" diffuse="0.3 0.3 0.3" specular="0.1 0.1 0.1"/>

    <!-- floor (top face z = 0) and one flat ceiling slab (lower face z = 2.5) over the whole -->
    <!-- suite -->
    <geom name="floor" type="plane" pos="8.65 0 0" size="16 7.5 0.1" rgba="0.55 0.56 0.55 1"/>
    <geom name="ceiling" type="box" pos="8.65 0 2.55" size="15.05 6.9 0.05" rgba="0.93 0.93 0.92 1"/>

    <!-- exterior walls 0.25 m thick, floor to ceiling, windows 0.95 .. 2.1 m (glazing 0.02 m, -->
    <!-- opaque to the LiDAR as the atrium's facade); north side y = 6.65, south side y = -6.65 -->
    <!-- (rooms N1-N3, S1-S3), write-up room W (x -6.15 .. -0.15) and lab E (x 17.45 .. 23.45) -->
    <!-- at the hallway's ends, both y -3 .. 3 -->
    <geom name="wall_ext_north_seg1" type="box" pos="0.975 6.775 1.25" size="1.225 0.125 1.25" rgba="0.80 0.78 0.72 1"/>
    <geom name="window_sill_n1" type="box" pos="3 6.775 0.475" size="0.8 0.125 0.475" rgba="0.80 0.78 0.72 1"/>
    <geom name="window_head_n1" type="box" pos="3 6.775 2.3" size="0.8 0.125 0.2" rgba="0.80 0.78 0.72 1"/>
    <geom name="window_pane_n1" type="box" pos="3 6.775 1.525" size="0.8 0.01 0.575" rgba="0.55 0.65 0.70 1"/>
    <geom name="wall_ext_north_seg2" type="box" pos="5.45 6.775 1.25" size="1.65 0.125 1.25" rgba="0.80 0.78 0.72 1"/>
    <geom name="window_sill_n2_a" type="box" pos="7.9 6.775 0.475" size="0.8 0.125 0.475" rgba="0.80 0.78 0.72 1"/>
    <geom name="window_head_n2_a" type="box" pos="7.9 6.775 2.3" size="0.8 0.125 0.2" rgba="0.80 0.78 0.72 1"/>
    <geom name="window_pane_n2_a" type="box" pos="7.9 6.775 1.525" size="0.8 0.01 0.575" rgba="0.55 0.65 0.70 1"/>
    <geom name="wall_ext_north_seg3" type="box" pos="9.15 6.775 1.25" size="0.45 0.125 1.25" rgba="0.80 0.78 0.72 1"/>
    <geom name="window_sill_n2_b" type="box" pos="10.4 6.775 0.475" size="0.8 0.125 0.475" rgba="0.80 0.78 0.72 1"/>
    <geom name="window_head_n2_b" type="box" pos="10.4 6.775 2.3" size="0.8 0.125 0.2" rgba="0.80 0.78 0.72 1"/>
    <geom name="window_pane_n2_b" type="box" pos="10.4 6.775 1.525" size="0.8 0.01 0.575" rgba="0.55 0.65 0.70 1"/>
    <geom name="wall_ext_north_seg4" type="box" pos="12.6 6.775 1.25" size="1.4 0.125 1.25" rgba="0.80 0.78 0.72 1"/>
    <geom name="window_sill_n3" type="box" pos="14.8 6.775 0.475" size="0.8 0.125 0.475" rgba="0.80 0.78 0.72 1"/>
    <geom name="window_head_n3" type="box" pos="14.8 6.775 2.3" size="0.8 0.125 0.2" rgba="0.80 0.78 0.72 1"/>
    <geom name="window_pane_n3" type="box" pos="14.8 6.775 1.525" size="0.8 0.01 0.575" rgba="0.55 0.65 0.70 1"/>
    <geom name="wall_ext_north_seg5" type="box" pos="16.575 6.775 1.25" size="0.975 0.125 1.25" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_ext_south_seg1" type="box" pos="0.725 -6.775 1.25" size="0.975 0.125 1.25" rgba="0.80 0.78 0.72 1"/>
    <geom name="window_sill_s1" type="box" pos="2.5 -6.775 0.475" size="0.8 0.125 0.475" rgba="0.80 0.78 0.72 1"/>
    <geom name="window_head_s1" type="box" pos="2.5 -6.775 2.3" size="0.8 0.125 0.2" rgba="0.80 0.78 0.72 1"/>
    <geom name="window_pane_s1" type="box" pos="2.5 -6.775 1.525" size="0.8 0.01 0.575" rgba="0.55 0.65 0.70 1"/>
    <geom name="wall_ext_south_seg2" type="box" pos="5.325 -6.775 1.25" size="2.025 0.125 1.25" rgba="0.80 0.78 0.72 1"/>
    <geom name="window_sill_s2" type="box" pos="8.15 -6.775 0.475" size="0.8 0.125 0.475" rgba="0.80 0.78 0.72 1"/>
    <geom name="window_head_s2" type="box" pos="8.15 -6.775 2.3" size="0.8 0.125 0.2" rgba="0.80 0.78 0.72 1"/>
    <geom name="window_pane_s2" type="box" pos="8.15 -6.775 1.525" size="0.8 0.01 0.575" rgba="0.55 0.65 0.70 1"/>
    <geom name="wall_ext_south_seg3" type="box" pos="11.225 -6.775 1.25" size="2.275 0.125 1.25" rgba="0.80 0.78 0.72 1"/>
    <geom name="window_sill_s3" type="box" pos="14.3 -6.775 0.475" size="0.8 0.125 0.475" rgba="0.80 0.78 0.72 1"/>
    <geom name="window_head_s3" type="box" pos="14.3 -6.775 2.3" size="0.8 0.125 0.2" rgba="0.80 0.78 0.72 1"/>
    <geom name="window_pane_s3" type="box" pos="14.3 -6.775 1.525" size="0.8 0.01 0.575" rgba="0.55 0.65 0.70 1"/>
    <geom name="wall_ext_south_seg4" type="box" pos="16.325 -6.775 1.25" size="1.225 0.125 1.25" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_ext_n1_west" type="box" pos="-0.125 4.95 1.25" size="0.125 1.95 1.25" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_ext_s1_west" type="box" pos="-0.125 -4.95 1.25" size="0.125 1.95 1.25" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_ext_n3_east" type="box" pos="17.425 4.95 1.25" size="0.125 1.95 1.25" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_ext_s3_east" type="box" pos="17.425 -4.95 1.25" size="0.125 1.95 1.25" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_ext_w_north" type="box" pos="-3.325 3.125 1.25" size="3.075 0.125 1.25" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_ext_w_south" type="box" pos="-3.325 -3.125 1.25" size="3.075 0.125 1.25" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_ext_w_west_seg1" type="box" pos="-6.275 -2.4 1.25" size="0.125 0.6 1.25" rgba="0.80 0.78 0.72 1"/>
    <geom name="door_lintel_suite_entrance" type="box" pos="-6.275 -0.9 2.3" size="0.125 0.9 0.2" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_ext_w_west_seg2" type="box" pos="-6.275 1.5 1.25" size="0.125 1.5 1.25" rgba="0.80 0.78 0.72 1"/>
    <geom name="door_leaf_suite_entrance_1" type="box" pos="-6.275 -1.35 1.05" size="0.025 0.45 1.05" rgba="0.60 0.45 0.30 1"/>
    <geom name="door_leaf_suite_entrance_2" type="box" pos="-6.275 -0.45 1.05" size="0.025 0.45 1.05" rgba="0.60 0.45 0.30 1"/>
    <geom name="wall_ext_e_north" type="box" pos="20.625 3.125 1.25" size="3.075 0.125 1.25" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_ext_e_south" type="box" pos="20.625 -3.125 1.25" size="3.075 0.125 1.25" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_ext_e_east_seg1" type="box" pos="23.575 -1.9 1.25" size="0.125 1.1 1.25" rgba="0.80 0.78 0.72 1"/>
    <geom name="window_sill_e" type="box" pos="23.575 0.2 0.475" size="0.125 1 0.475" rgba="0.80 0.78 0.72 1"/>
    <geom name="window_head_e" type="box" pos="23.575 0.2 2.3" size="0.125 1 0.2" rgba="0.80 0.78 0.72 1"/>
    <geom name="window_pane_e" type="box" pos="23.575 0.2 1.525" size="0.01 1 0.575" rgba="0.55 0.65 0.70 1"/>
    <geom name="wall_ext_e_east_seg2" type="box" pos="23.575 2.1 1.25" size="0.125 0.9 1.25" rgba="0.80 0.78 0.72 1"/>

    <!-- partitions 0.15 m thick, doorways 1.2 m x 2.1 m with lintels to the ceiling; the -->
    <!-- hallway (x 0 .. 17.3, y -1 .. 1, 17.3 m x 2 m) between the north rooms N1 (x 0 .. 6), -->
    <!-- N2 (6.15 .. 12.15), N3 (12.3 .. 17.3) and the south rooms S1 (x 0 .. 5), S2 (5.15 .. -->
    <!-- 11.15), S3 (11.3 .. 17.3), all 5.5 m deep (|y| 1.15 .. 6.65) -->
    <geom name="wall_w_east_seg1" type="box" pos="-0.075 -2.85 1.25" size="0.075 0.15 1.25" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_s1_w" type="box" pos="-0.075 -2.1 2.3" size="0.075 0.6 0.2" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_w_east_seg2" type="box" pos="-0.075 -1.05 1.25" size="0.075 0.45 1.25" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_w_hall" type="box" pos="-0.075 0 2.3" size="0.075 0.6 0.2" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_w_east_seg3" type="box" pos="-0.075 1.8 1.25" size="0.075 1.2 1.25" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_hall_north_seg1" type="box" pos="1.2 1.075 1.25" size="1.2 0.075 1.25" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_n1" type="box" pos="3 1.075 2.3" size="0.6 0.075 0.2" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_hall_north_seg2" type="box" pos="5.1 1.075 1.25" size="1.5 0.075 1.25" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_n2" type="box" pos="7.2 1.075 2.3" size="0.6 0.075 0.2" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_hall_north_seg3" type="box" pos="10.25 1.075 1.25" size="2.45 0.075 1.25" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_n3" type="box" pos="13.3 1.075 2.3" size="0.6 0.075 0.2" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_hall_north_seg4" type="box" pos="15.6 1.075 1.25" size="1.7 0.075 1.25" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_hall_south_seg1" type="box" pos="1.65 -1.075 1.25" size="1.65 0.075 1.25" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_s1" type="box" pos="3.9 -1.075 2.3" size="0.6 0.075 0.2" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_hall_south_seg2" type="box" pos="4.925 -1.075 1.25" size="0.425 0.075 1.25" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_s2" type="box" pos="5.95 -1.075 2.3" size="0.6 0.075 0.2" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_hall_south_seg3" type="box" pos="9.125 -1.075 1.25" size="2.575 0.075 1.25" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_s3" type="box" pos="12.3 -1.075 2.3" size="0.6 0.075 0.2" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_hall_south_seg4" type="box" pos="15.1 -1.075 1.25" size="2.2 0.075 1.25" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_e_west_seg1" type="box" pos="17.375 -2.85 1.25" size="0.075 0.15 1.25" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_e_s3" type="box" pos="17.375 -2.1 2.3" size="0.075 0.6 0.2" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_e_west_seg2" type="box" pos="17.375 -1.05 1.25" size="0.075 0.45 1.25" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_hall_e" type="box" pos="17.375 0 2.3" size="0.075 0.6 0.2" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_e_west_seg3" type="box" pos="17.375 1.05 1.25" size="0.075 0.45 1.25" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_n3_e" type="box" pos="17.375 2.1 2.3" size="0.075 0.6 0.2" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_e_west_seg4" type="box" pos="17.375 2.85 1.25" size="0.075 0.15 1.25" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_n1_n2_seg1" type="box" pos="6.075 2.425 1.25" size="0.075 1.275 1.25" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_n1_n2" type="box" pos="6.075 4.3 2.3" size="0.075 0.6 0.2" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_n1_n2_seg2" type="box" pos="6.075 5.775 1.25" size="0.075 0.875 1.25" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_n2_n3_seg1" type="box" pos="12.225 2.425 1.25" size="0.075 1.275 1.25" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_n2_n3" type="box" pos="12.225 4.3 2.3" size="0.075 0.6 0.2" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_n2_n3_seg2" type="box" pos="12.225 5.775 1.25" size="0.075 0.875 1.25" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_s1_s2_seg1" type="box" pos="5.075 -5.775 1.25" size="0.075 0.875 1.25" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_s1_s2" type="box" pos="5.075 -4.3 2.3" size="0.075 0.6 0.2" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_s1_s2_seg2" type="box" pos="5.075 -2.425 1.25" size="0.075 1.275 1.25" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_s2_s3_seg1" type="box" pos="11.225 -5.775 1.25" size="0.075 0.875 1.25" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_s2_s3" type="box" pos="11.225 -4.3 2.3" size="0.075 0.6 0.2" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_s2_s3_seg2" type="box" pos="11.225 -2.425 1.25" size="0.075 1.275 1.25" rgba="0.88 0.86 0.80 1"/>
    <!-- door leaves 1.1 m x 0.04 m: on the route's doorways open 95-160 degrees, clear of the -->
    <!-- opening; off the route n2 and s1 closed, n3 and s2 open, s3 and hall_e ajar (60 and 45 -->
    <!-- degrees) -->
    <geom name="door_leaf_w_hall" type="box" pos="-0.6916 0.7255 1.03" size="0.55 0.02 1.03" euler="0 0 -3.3161" rgba="0.60 0.45 0.30 1"/>
    <geom name="door_leaf_n1" type="box" pos="2.3221 1.6979 1.03" size="0.55 0.02 1.03" euler="0 0 1.6581" rgba="0.60 0.45 0.30 1"/>
    <geom name="door_leaf_n1_n2" type="box" pos="6.6916 5.0255 1.03" size="0.55 0.02 1.03" euler="0 0 0.1745" rgba="0.60 0.45 0.30 1"/>
    <geom name="door_leaf_n2_n3" type="box" pos="11.9619 3.1532 1.03" size="0.55 0.02 1.03" euler="0 0 4.3633" rgba="0.60 0.45 0.30 1"/>
    <geom name="door_leaf_n3_e" type="box" pos="17.9916 2.8255 1.03" size="0.55 0.02 1.03" euler="0 0 0.1745" rgba="0.60 0.45 0.30 1"/>
    <geom name="door_leaf_e_s3" type="box" pos="16.7584 -1.3745 1.03" size="0.55 0.02 1.03" euler="0 0 -3.3161" rgba="0.60 0.45 0.30 1"/>
    <geom name="door_leaf_s2_s3" type="box" pos="10.875 -5.4063 1.03" size="0.55 0.02 1.03" euler="0 0 4.1888" rgba="0.60 0.45 0.30 1"/>
    <geom name="door_leaf_s1_s2" type="box" pos="5.6916 -3.5745 1.03" size="0.55 0.02 1.03" euler="0 0 0.1745" rgba="0.60 0.45 0.30 1"/>
    <geom name="door_leaf_s1_w" type="box" pos="-0.6979 -1.4221 1.03" size="0.55 0.02 1.03" euler="0 0 -3.2289" rgba="0.60 0.45 0.30 1"/>
    <geom name="door_leaf_n2" type="box" pos="7.2 1.075 1.05" size="0.6 0.02 1.05" rgba="0.60 0.45 0.30 1"/>
    <geom name="door_leaf_s1" type="box" pos="3.9 -1.075 1.05" size="0.6 0.02 1.05" rgba="0.60 0.45 0.30 1"/>
    <geom name="door_leaf_s2" type="box" pos="5.253 -1.6959 1.03" size="0.55 0.02 1.03" euler="0 0 -1.693" rgba="0.60 0.45 0.30 1"/>
    <geom name="door_leaf_s3" type="box" pos="11.945 -1.6263 1.03" size="0.55 0.02 1.03" euler="0 0 -1.0472" rgba="0.60 0.45 0.30 1"/>
    <geom name="door_leaf_hall_e" type="box" pos="17.8389 0.2411 1.03" size="0.55 0.02 1.03" euler="0 0 -0.7854" rgba="0.60 0.45 0.30 1"/>
    <geom name="door_leaf_n3" type="box" pos="12.5745 1.6916 1.03" size="0.55 0.02 1.03" euler="0 0 1.7453" rgba="0.60 0.45 0.30 1"/>

    <!-- write-up room W (x -6.15 .. -0.15, y -3 .. 3): the suite's entrance (closed double -->
    <!-- door), desks, a tall cabinet, a coat stand, bins -->
    <geom name="desk_w_1" type="box" pos="-4.6 2.6 0.375" size="0.8 0.4 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_w_2" type="box" pos="-1.5 2.6 0.375" size="0.8 0.4 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="cabinet_w" type="box" pos="-5.925 1.6 0.95" size="0.225 0.9 0.95" rgba="0.45 0.48 0.52 1"/>
    <geom name="desk_w_3" type="box" pos="-4.6 -2.6 0.375" size="0.8 0.4 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="coat_stand_w" type="cylinder" pos="-5.8 -2.65 0.9" size="0.2 0.9" rgba="0.55 0.38 0.22 1"/>
    <geom name="bin_w_1" type="cylinder" pos="-0.5 2.6 0.175" size="0.18 0.175" rgba="0.2 0.3 0.6 1"/>
    <geom name="noticeboard_w" type="box" pos="-3 2.985 1.5" size="0.9 0.015 0.6" rgba="0.75 0.60 0.40 1"/>
    <!-- hallway: a cable tray under the ceiling (z 2.3 .. 2.35), a fire extinguisher, a low -->
    <!-- cabinet, an eyewash unit, a gas cylinder at its east end -->
    <geom name="cable_tray_hall" type="box" pos="8.65 0.5 2.325" size="8.65 0.2 0.025" rgba="0.60 0.62 0.64 1"/>
    <geom name="fire_extinguisher_hall" type="cylinder" pos="0.7 0.86 0.7" size="0.09 0.3" rgba="0.75 0.10 0.10 1"/>
    <geom name="cabinet_hall" type="box" pos="10.2 -0.75 0.55" size="0.6 0.25 0.55" rgba="0.45 0.48 0.52 1"/>
    <geom name="eyewash_hall" type="box" pos="15.6 0.92 1.2" size="0.25 0.08 0.3" rgba="0.20 0.60 0.30 1"/>
    <geom name="gas_cylinder_hall" type="cylinder" pos="16.95 -0.7 0.75" size="0.115 0.75" rgba="0.30 0.50 0.30 1"/>
    <!-- lab N1 (x 0 .. 6): wall bench with a reagent shelf along the north wall, a fume -->
    <!-- cupboard on the west wall, an island bench, a sink unit, a service riser -->
    <geom name="bench_n1_north" type="box" pos="3 6.275 0.45" size="2.8 0.375 0.45" rgba="0.35 0.38 0.42 1"/>
    <geom name="shelf_n1_north" type="box" pos="3 6.5 1.8" size="2.5 0.15 0.3" rgba="0.45 0.48 0.52 1"/>
    <geom name="fume_cupboard_n1" type="box" pos="0.45 3 1.15" size="0.45 0.75 1.15" rgba="0.80 0.82 0.85 1"/>
    <geom name="bench_n1_island" type="box" pos="4.6 2.4 0.45" size="0.9 0.6 0.45" rgba="0.35 0.38 0.42 1"/>
    <geom name="shelf_n1_island" type="box" pos="4.6 2.4 1.25" size="0.8 0.05 0.35" rgba="0.45 0.48 0.52 1"/>
    <geom name="sink_unit_n1" type="box" pos="1.1 1.45 0.45" size="0.6 0.3 0.45" rgba="0.85 0.85 0.85 1"/>
    <geom name="riser_n1" type="cylinder" pos="5.88 6.5 1.25" size="0.06 1.25" rgba="0.70 0.55 0.20 1"/>
    <geom name="stool_n1" type="cylinder" pos="4.3 3.3 0.3" size="0.17 0.3" rgba="0.2 0.2 0.2 1"/>
    <!-- lab N2 (x 6.15 .. 12.15) under a suspended ceiling: T-bars 0.024 m x 0.04 m at 0.6 m x -->
    <!-- 1.2 m, two light panels; wall bench with a shelf, an island bench, a tall cabinet, -->
    <!-- three gas cylinders in a rack -->
    <geom name="tbar_n2_x1" type="box" pos="9.15 1.75 2.48" size="3 0.012 0.02" rgba="0.85 0.85 0.85 1"/>
    <geom name="tbar_n2_x2" type="box" pos="9.15 2.35 2.48" size="3 0.012 0.02" rgba="0.85 0.85 0.85 1"/>
    <geom name="tbar_n2_x3" type="box" pos="9.15 2.95 2.48" size="3 0.012 0.02" rgba="0.85 0.85 0.85 1"/>
    <geom name="tbar_n2_x4" type="box" pos="9.15 3.55 2.48" size="3 0.012 0.02" rgba="0.85 0.85 0.85 1"/>
    <geom name="tbar_n2_x5" type="box" pos="9.15 4.15 2.48" size="3 0.012 0.02" rgba="0.85 0.85 0.85 1"/>
    <geom name="tbar_n2_x6" type="box" pos="9.15 4.75 2.48" size="3 0.012 0.02" rgba="0.85 0.85 0.85 1"/>
    <geom name="tbar_n2_x7" type="box" pos="9.15 5.35 2.48" size="3 0.012 0.02" rgba="0.85 0.85 0.85 1"/>
    <geom name="tbar_n2_x8" type="box" pos="9.15 5.95 2.48" size="3 0.012 0.02" rgba="0.85 0.85 0.85 1"/>
    <geom name="tbar_n2_x9" type="box" pos="9.15 6.55 2.48" size="3 0.012 0.02" rgba="0.85 0.85 0.85 1"/>
    <geom name="tbar_n2_y1" type="box" pos="7.35 3.9 2.48" size="0.012 2.75 0.02" rgba="0.85 0.85 0.85 1"/>
    <geom name="tbar_n2_y2" type="box" pos="8.55 3.9 2.48" size="0.012 2.75 0.02" rgba="0.85 0.85 0.85 1"/>
    <geom name="tbar_n2_y3" type="box" pos="9.75 3.9 2.48" size="0.012 2.75 0.02" rgba="0.85 0.85 0.85 1"/>
    <geom name="tbar_n2_y4" type="box" pos="10.95 3.9 2.48" size="0.012 2.75 0.02" rgba="0.85 0.85 0.85 1"/>
    <geom name="light_panel_n2_1" type="box" pos="7.95 3.25 2.485" size="0.6 0.3 0.015" rgba="0.98 0.98 0.95 1"/>
    <geom name="light_panel_n2_2" type="box" pos="10.35 5.05 2.485" size="0.6 0.3 0.015" rgba="0.98 0.98 0.95 1"/>
    <geom name="bench_n2_north" type="box" pos="8.85 6.275 0.45" size="2.5 0.375 0.45" rgba="0.35 0.38 0.42 1"/>
    <geom name="shelf_n2_north" type="box" pos="8.8 6.5 1.8" size="2.2 0.15 0.3" rgba="0.45 0.48 0.52 1"/>
    <geom name="bench_n2_island" type="box" pos="9.6 2.6 0.45" size="1.6 0.6 0.45" rgba="0.35 0.38 0.42 1"/>
    <geom name="cabinet_n2" type="box" pos="11.85 2 1" size="0.3 0.6 1" rgba="0.45 0.48 0.52 1"/>
    <geom name="gas_cylinder_n2_1" type="cylinder" pos="11.85 5.55 0.75" size="0.115 0.75" rgba="0.30 0.45 0.70 1"/>
    <geom name="gas_cylinder_n2_2" type="cylinder" pos="11.85 5.9 0.75" size="0.115 0.75" rgba="0.30 0.45 0.70 1"/>
    <geom name="gas_cylinder_n2_3" type="cylinder" pos="11.85 6.25 0.75" size="0.115 0.75" rgba="0.30 0.45 0.70 1"/>
    <geom name="gas_rack_n2" type="box" pos="11.9 5.9 1.025" size="0.25 0.55 0.025" rgba="0.3 0.3 0.3 1"/>
    <!-- office N3 (x 12.3 .. 17.3) under a suspended ceiling: desks along the north wall, a -->
    <!-- bookshelf, a round table, a plant -->
    <geom name="tbar_n3_x1" type="box" pos="14.8 1.75 2.48" size="2.5 0.012 0.02" rgba="0.85 0.85 0.85 1"/>
    <geom name="tbar_n3_x2" type="box" pos="14.8 2.35 2.48" size="2.5 0.012 0.02" rgba="0.85 0.85 0.85 1"/>
    <geom name="tbar_n3_x3" type="box" pos="14.8 2.95 2.48" size="2.5 0.012 0.02" rgba="0.85 0.85 0.85 1"/>
    <geom name="tbar_n3_x4" type="box" pos="14.8 3.55 2.48" size="2.5 0.012 0.02" rgba="0.85 0.85 0.85 1"/>
    <geom name="tbar_n3_x5" type="box" pos="14.8 4.15 2.48" size="2.5 0.012 0.02" rgba="0.85 0.85 0.85 1"/>
    <geom name="tbar_n3_x6" type="box" pos="14.8 4.75 2.48" size="2.5 0.012 0.02" rgba="0.85 0.85 0.85 1"/>
    <geom name="tbar_n3_x7" type="box" pos="14.8 5.35 2.48" size="2.5 0.012 0.02" rgba="0.85 0.85 0.85 1"/>
    <geom name="tbar_n3_x8" type="box" pos="14.8 5.95 2.48" size="2.5 0.012 0.02" rgba="0.85 0.85 0.85 1"/>
    <geom name="tbar_n3_x9" type="box" pos="14.8 6.55 2.48" size="2.5 0.012 0.02" rgba="0.85 0.85 0.85 1"/>
    <geom name="tbar_n3_y1" type="box" pos="13.5 3.9 2.48" size="0.012 2.75 0.02" rgba="0.85 0.85 0.85 1"/>
    <geom name="tbar_n3_y2" type="box" pos="14.7 3.9 2.48" size="0.012 2.75 0.02" rgba="0.85 0.85 0.85 1"/>
    <geom name="tbar_n3_y3" type="box" pos="15.9 3.9 2.48" size="0.012 2.75 0.02" rgba="0.85 0.85 0.85 1"/>
    <geom name="tbar_n3_y4" type="box" pos="17.1 3.9 2.48" size="0.012 2.75 0.02" rgba="0.85 0.85 0.85 1"/>
    <geom name="desk_n3_1" type="box" pos="13.5 6.25 0.375" size="0.8 0.4 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_n3_2" type="box" pos="15.9 6.25 0.375" size="0.8 0.4 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="bookshelf_n3" type="box" pos="17.1 4.6 1" size="0.2 0.9 1" rgba="0.45 0.48 0.52 1"/>
    <geom name="table_n3" type="cylinder" pos="13 3 0.375" size="0.5 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="plant_pot_n3" type="cylinder" pos="16.95 6.3 0.45" size="0.25 0.45" rgba="0.3 0.5 0.3 1"/>
    <!-- lab E (x 17.45 .. 23.45) with exposed ducts: a 0.5 m x 0.3 m supply duct along y (z -->
    <!-- 2.15 .. 2.45), a round extract to the fume cupboard; wall bench on the east wall, a -->
    <!-- cabinet, an instrument rack -->
    <geom name="duct_e_supply" type="box" pos="21.5 0 2.3" size="0.25 3 0.15" rgba="0.72 0.74 0.76 1"/>
    <geom name="fume_cupboard_e" type="box" pos="22.95 2.25 1.15" size="0.5 0.75 1.15" rgba="0.80 0.82 0.85 1"/>
    <geom name="duct_e_extract" type="cylinder" pos="22.95 2.25 2.4" size="0.15 0.1" rgba="0.72 0.74 0.76 1"/>
    <geom name="bench_e_east" type="box" pos="23.075 -0.4 0.45" size="0.375 1.6 0.45" rgba="0.35 0.38 0.42 1"/>
    <geom name="cabinet_e" type="box" pos="22.9 -2.6 1" size="0.5 0.35 1" rgba="0.45 0.48 0.52 1"/>
    <geom name="instrument_rack_e" type="box" pos="18.9 -0.9 0.5" size="0.4 0.3 0.5" rgba="0.45 0.48 0.52 1"/>
    <geom name="bin_e" type="cylinder" pos="22 -2.75 0.3" size="0.15 0.3" rgba="0.80 0.70 0.10 1"/>
    <!-- labs S1-S3 with exposed ducts: a 0.6 m x 0.3 m duct along x at y -5.6 (z 2.15 .. 2.45) -->
    <!-- through S1-S3, a round drop to S1's fume cupboard; wall benches on the south walls, -->
    <!-- island benches -->
    <geom name="duct_s_main" type="box" pos="8.65 -5.6 2.3" size="8.65 0.3 0.15" rgba="0.72 0.74 0.76 1"/>
    <geom name="duct_s1_drop" type="cylinder" pos="0.45 -4.8 2.375" size="0.15 0.075" rgba="0.72 0.74 0.76 1"/>
    <geom name="bench_s1_south" type="box" pos="2.5 -6.275 0.45" size="2.3 0.375 0.45" rgba="0.35 0.38 0.42 1"/>
    <geom name="fume_cupboard_s1" type="box" pos="0.45 -4.8 1.15" size="0.45 0.75 1.15" rgba="0.80 0.82 0.85 1"/>
    <geom name="bench_s1_island" type="box" pos="4 -2.65 0.45" size="0.7 0.65 0.45" rgba="0.35 0.38 0.42 1"/>
    <geom name="waste_bin_s1" type="cylinder" pos="0.4 -1.6 0.3" size="0.2 0.3" rgba="0.80 0.70 0.10 1"/>
    <geom name="bench_s2_south" type="box" pos="8.15 -6.275 0.45" size="2.8 0.375 0.45" rgba="0.35 0.38 0.42 1"/>
    <geom name="bench_s2_island" type="box" pos="8.15 -2.5 0.45" size="2 0.6 0.45" rgba="0.35 0.38 0.42 1"/>
    <geom name="shelf_s2_island" type="box" pos="8.15 -2.5 1.3" size="1.85 0.05 0.4" rgba="0.45 0.48 0.52 1"/>
    <geom name="freezer_s2" type="box" pos="10.8 -2 0.95" size="0.35 0.35 0.95" rgba="0.90 0.90 0.92 1"/>
    <geom name="pipe_s2_vertical" type="cylinder" pos="5.3 -6.5 1.25" size="0.05 1.25" rgba="0.70 0.55 0.20 1"/>
    <geom name="bench_s3_south" type="box" pos="14.3 -6.275 0.45" size="2.8 0.375 0.45" rgba="0.35 0.38 0.42 1"/>
    <geom name="bench_s3_island" type="box" pos="16.2 -4.2 0.45" size="0.6 1.1 0.45" rgba="0.35 0.38 0.42 1"/>
    <geom name="shelf_s3" type="box" pos="17.1 -5.2 1" size="0.2 0.6 1" rgba="0.45 0.48 0.52 1"/>
    <geom name="waste_bin_s3" type="cylinder" pos="11.7 -5.5 0.3" size="0.2 0.3" rgba="0.80 0.70 0.10 1"/>
  </worldbody>
</mujoco>
