<mujoco model="parking_garage">
  <!-- nodlab static world (held-out validation): one underground car park level, 48 m x 32 m clear -->
  <!-- (x -24 .. 24, y -16 .. 16), floor z = 0, slab soffit z = 2.7 with 0.4 m downstand beams along y every -->
  <!-- 8 m, square 0.5 m columns on an 8 m grid (repetitive by design). Two 6 m driving lanes along x -->
  <!-- (y -11 .. -5 and 5 .. 11) between three parking rows, 7.75 m cross lanes at both ends and a 7.5 m -->
  <!-- cross aisle through the central row; 31 parked cars in 42 bays; a ramp to the level above in the -->
  <!-- north-west corner; a stair and lift core in the south-east corner. Outer walls 0.3 m concrete. -->
  <!-- Static geometry only; the vehicle is added by the simulator. -->
  <compiler angle="radian"/>

  <worldbody>
    <light name="light_parking_garage_key" directional="true" castshadow="false" pos="0 0 20" dir="0.3 0.2 -1" diffuse="0.7 0.7 0.7" specular="0.1 0.1 0.1"/>
    <light name="light_parking_garage_fill" directional="true" castshadow="false" pos="0 0 20" dir="-0.4 -0.3 -1" diffuse="0.3 0.3 0.3" specular="0.1 0.1 0.1"/>

    <!-- floor (top face z = 0) and the slab over the level (soffit z = 2.7, 0.3 m thick), with -->
    <!-- an opening over the ramp (x -18 .. -2, y 12.3 .. 16); clear x -24 .. 24, y -16 .. 16 -->
    <geom name="floor" type="plane" pos="0 0 0" size="25 17 0.1" rgba="0.36 0.36 0.37 1"/>
    <geom name="slab_main" type="box" pos="0 -2 2.85" size="24.3 14.3 0.15" rgba="0.78 0.78 0.76 1"/>
    <geom name="slab_north_west" type="box" pos="-21.15 14.3 2.85" size="3.15 2 0.15" rgba="0.78 0.78 0.76 1"/>
    <geom name="slab_north_east" type="box" pos="11.15 14.3 2.85" size="13.15 2 0.15" rgba="0.78 0.78 0.76 1"/>
    <!-- downstand beams along y over the column lines every 8 m, 0.3 m wide, 0.4 m deep -->
    <!-- (underside z = 2.3); the two over the ramp stop at its opening's trimmer beam -->
    <geom name="beam_xm16" type="box" pos="-16 -2 2.5" size="0.15 14 0.2" rgba="0.68 0.68 0.66 1"/>
    <geom name="beam_xm8" type="box" pos="-8 -2 2.5" size="0.15 14 0.2" rgba="0.68 0.68 0.66 1"/>
    <geom name="beam_x0" type="box" pos="0 0 2.5" size="0.15 16 0.2" rgba="0.68 0.68 0.66 1"/>
    <geom name="beam_x8" type="box" pos="8 0 2.5" size="0.15 16 0.2" rgba="0.68 0.68 0.66 1"/>
    <geom name="beam_x16" type="box" pos="16 0 2.5" size="0.15 16 0.2" rgba="0.68 0.68 0.66 1"/>
    <geom name="beam_trimmer_ramp_opening" type="box" pos="-10 12.15 2.5" size="8 0.15 0.2" rgba="0.68 0.68 0.66 1"/>

    <!-- outer retaining walls 0.3 m thick, floor to slab top: interior faces at x = -24, 24 and -->
    <!-- y = -16, 16; a closed fire exit door (1.0 m x 2.1 m, leaf 0.1 m back) in the west wall -->
    <geom name="wall_outer_south" type="box" pos="0 -16.15 1.5" size="24.3 0.15 1.5" rgba="0.62 0.62 0.60 1"/>
    <geom name="wall_outer_north" type="box" pos="0 16.15 1.5" size="24.3 0.15 1.5" rgba="0.62 0.62 0.60 1"/>
    <geom name="wall_outer_east" type="box" pos="24.15 0 1.5" size="0.15 16 1.5" rgba="0.62 0.62 0.60 1"/>
    <geom name="wall_outer_west_seg1" type="box" pos="-24.15 -8.5 1.5" size="0.15 7.5 1.5" rgba="0.62 0.62 0.60 1"/>
    <geom name="door_lintel_fire_exit_west" type="box" pos="-24.15 -0.5 2.55" size="0.15 0.5 0.45" rgba="0.62 0.62 0.60 1"/>
    <geom name="wall_outer_west_seg2" type="box" pos="-24.15 8 1.5" size="0.15 8 1.5" rgba="0.62 0.62 0.60 1"/>
    <geom name="door_leaf_fire_exit_west" type="box" pos="-24.15 -0.5 1.05" size="0.05 0.5 1.05" rgba="0.20 0.45 0.25 1"/>

    <!-- square columns 0.5 m x 0.5 m on an 8 m grid: x = -16, -8, 0, 8, 16; y = -12, -4, 4, 12 -->
    <!-- (in the parking rows, clear of the 6 m driving lanes y -11 .. -5 and 5 .. 11) -->
    <geom name="column_xm16_ym12" type="box" pos="-16 -12 1.35" size="0.25 0.25 1.35" rgba="0.70 0.70 0.68 1"/>
    <geom name="column_xm8_ym12" type="box" pos="-8 -12 1.35" size="0.25 0.25 1.35" rgba="0.70 0.70 0.68 1"/>
    <geom name="column_x0_ym12" type="box" pos="0 -12 1.35" size="0.25 0.25 1.35" rgba="0.70 0.70 0.68 1"/>
    <geom name="column_x8_ym12" type="box" pos="8 -12 1.35" size="0.25 0.25 1.35" rgba="0.70 0.70 0.68 1"/>
    <geom name="column_x16_ym12" type="box" pos="16 -12 1.35" size="0.25 0.25 1.35" rgba="0.70 0.70 0.68 1"/>
    <geom name="column_xm16_ym4" type="box" pos="-16 -4 1.35" size="0.25 0.25 1.35" rgba="0.70 0.70 0.68 1"/>
    <geom name="column_xm8_ym4" type="box" pos="-8 -4 1.35" size="0.25 0.25 1.35" rgba="0.70 0.70 0.68 1"/>
    <geom name="column_x0_ym4" type="box" pos="0 -4 1.35" size="0.25 0.25 1.35" rgba="0.70 0.70 0.68 1"/>
    <geom name="column_x8_ym4" type="box" pos="8 -4 1.35" size="0.25 0.25 1.35" rgba="0.70 0.70 0.68 1"/>
    <geom name="column_x16_ym4" type="box" pos="16 -4 1.35" size="0.25 0.25 1.35" rgba="0.70 0.70 0.68 1"/>
    <geom name="column_xm16_y4" type="box" pos="-16 4 1.35" size="0.25 0.25 1.35" rgba="0.70 0.70 0.68 1"/>
    <geom name="column_xm8_y4" type="box" pos="-8 4 1.35" size="0.25 0.25 1.35" rgba="0.70 0.70 0.68 1"/>
    <geom name="column_x0_y4" type="box" pos="0 4 1.35" size="0.25 0.25 1.35" rgba="0.70 0.70 0.68 1"/>
    <geom name="column_x8_y4" type="box" pos="8 4 1.35" size="0.25 0.25 1.35" rgba="0.70 0.70 0.68 1"/>
    <geom name="column_x16_y4" type="box" pos="16 4 1.35" size="0.25 0.25 1.35" rgba="0.70 0.70 0.68 1"/>
    <geom name="column_xm16_y12" type="box" pos="-16 12 1.35" size="0.25 0.25 1.35" rgba="0.70 0.70 0.68 1"/>
    <geom name="column_xm8_y12" type="box" pos="-8 12 1.35" size="0.25 0.25 1.35" rgba="0.70 0.70 0.68 1"/>
    <geom name="column_x0_y12" type="box" pos="0 12 1.35" size="0.25 0.25 1.35" rgba="0.70 0.70 0.68 1"/>
    <geom name="column_x8_y12" type="box" pos="8 12 1.35" size="0.25 0.25 1.35" rgba="0.70 0.70 0.68 1"/>
    <geom name="column_x16_y12" type="box" pos="16 12 1.35" size="0.25 0.25 1.35" rgba="0.70 0.70 0.68 1"/>

    <!-- ramp to the level above along the north wall: a 16.28 m slab 0.25 m thick, 3.55 m wide -->
    <!-- (y 12.45 .. 16), rising east from the floor at x = -18 to the level above (z = 3.0) at -->
    <!-- x = -2, 18.75 % (10.6 degrees); a 1.1 m side wall on its south edge, a kerb on its -->
    <!-- north edge -->
    <geom name="ramp_slab" type="box" pos="-9.977 14.225 1.3771" size="8.1394 1.775 0.125" euler="0 -0.1853 0" rgba="0.50 0.50 0.50 1"/>
    <geom name="ramp_side_wall_south" type="box" pos="-10.0783 12.375 1.9177" size="8.1394 0.075 0.675" euler="0 -0.1853 0" rgba="0.62 0.62 0.60 1"/>
    <geom name="ramp_kerb_north" type="box" pos="-10.0138 15.925 1.5737" size="8.1394 0.075 0.075" euler="0 -0.1853 0" rgba="0.85 0.80 0.20 1"/>
    <!-- blockwork under the high end of the ramp (a store), stepped under its soffit; headroom -->
    <!-- bar at its foot -->
    <geom name="ramp_store_wall_1" type="box" pos="-12 12.375 0.243" size="2 0.075 0.243" rgba="0.66 0.64 0.60 1"/>
    <geom name="ramp_store_wall_2" type="box" pos="-8 12.375 0.618" size="2 0.075 0.618" rgba="0.66 0.64 0.60 1"/>
    <geom name="ramp_store_wall_3" type="box" pos="-4 12.375 0.993" size="2 0.075 0.993" rgba="0.66 0.64 0.60 1"/>
    <geom name="ramp_headroom_bar" type="cylinder" pos="-18.6 14.2 2.15" size="0.05 1.8" euler="1.5708 0 0" rgba="0.85 0.80 0.20 1"/>
    <!-- the level above, seen through the ramp opening: its slab (soffit z = 5.7), the north -->
    <!-- wall carried up, 1.1 m upstands round the opening's south and west edges -->
    <geom name="slab_upper_level" type="box" pos="-10 12.15 5.85" size="12 4.15 0.15" rgba="0.78 0.78 0.76 1"/>
    <geom name="wall_outer_north_upper" type="box" pos="-10 16.15 4.35" size="12 0.15 1.35" rgba="0.62 0.62 0.60 1"/>
    <geom name="upstand_opening_south" type="box" pos="-10 12.15 3.55" size="8 0.15 0.55" rgba="0.62 0.62 0.60 1"/>
    <geom name="upstand_opening_west" type="box" pos="-18.15 14.15 3.55" size="0.15 1.85 0.55" rgba="0.62 0.62 0.60 1"/>

    <!-- stair and lift core in the south-east corner (x 17.8 .. 24, y -16 .. -12.4), walls 0.2 -->
    <!-- m thick to the slab: a 1.0 m x 2.1 m door (leaf open 100 degrees) to the stair, closed -->
    <!-- lift doors; a 1.2 m raised walkway (0.15 m kerb) in front, bollards -->
    <geom name="core_wall_north_seg1" type="box" pos="18.2 -12.5 1.35" size="0.4 0.1 1.35" rgba="0.80 0.78 0.72 1"/>
    <geom name="door_lintel_core_stair" type="box" pos="19.1 -12.5 2.4" size="0.5 0.1 0.3" rgba="0.80 0.78 0.72 1"/>
    <geom name="core_wall_north_seg2" type="box" pos="20.95 -12.5 1.35" size="1.35 0.1 1.35" rgba="0.80 0.78 0.72 1"/>
    <geom name="door_lintel_core_lift" type="box" pos="22.8 -12.5 2.4" size="0.5 0.1 0.3" rgba="0.80 0.78 0.72 1"/>
    <geom name="core_wall_north_seg3" type="box" pos="23.65 -12.5 1.35" size="0.35 0.1 1.35" rgba="0.80 0.78 0.72 1"/>
    <geom name="core_wall_west" type="box" pos="17.9 -14.3 1.35" size="0.1 1.7 1.35" rgba="0.80 0.78 0.72 1"/>
    <geom name="core_wall_lift_shaft" type="box" pos="21.6 -14.3 1.35" size="0.1 1.7 1.35" rgba="0.80 0.78 0.72 1"/>
    <geom name="lift_doors_closed" type="box" pos="22.8 -12.5 1.125" size="0.5 0.03 0.975" rgba="0.55 0.57 0.60 1"/>
    <geom name="door_leaf_core_stair" type="box" pos="18.5175 -13.0678 1.05" size="0.475 0.02 1.025" euler="0 0 -1.7453" rgba="0.45 0.30 0.20 1"/>
    <geom name="stair_flight_1" type="box" pos="20.1959 -15.4 0.5909" size="1.2482 0.6 0.1" euler="0 0.5713 0" rgba="0.60 0.60 0.58 1"/>
    <geom name="stair_landing" type="box" pos="18.6 -14.8 1.25" size="0.6 1.2 0.1" rgba="0.60 0.60 0.58 1"/>
    <geom name="stair_handrail_1" type="box" pos="20.25 -14.78 1.575" size="1.05 0.02 0.675" rgba="0.55 0.57 0.60 1"/>
    <geom name="walkway_core" type="box" pos="20.9 -11.8 0.075" size="3.1 0.6 0.075" rgba="0.55 0.55 0.55 1"/>
    <geom name="walkway_core_kerb" type="box" pos="20.9 -11.25 0.08" size="3.1 0.05 0.08" rgba="0.85 0.80 0.20 1"/>
    <geom name="bollard_core_1" type="cylinder" pos="18 -11.4 0.5" size="0.1 0.5" rgba="0.85 0.80 0.20 1"/>
    <geom name="bollard_core_2" type="cylinder" pos="20.6 -11.4 0.5" size="0.1 0.5" rgba="0.85 0.80 0.20 1"/>
    <geom name="bollard_core_3" type="cylinder" pos="23.8 -11.4 0.5" size="0.1 0.5" rgba="0.85 0.80 0.20 1"/>

    <!-- parked cars (body on the floor, cabin above) in 2.5 m bays, 5 m deep, three bays -->
    <!-- between columns: south row (y -16 .. -11), central double row (y -5 .. 5, cut by a 7.5 -->
    <!-- m cross aisle at x -8 .. 0), north row east of the ramp (y 11 .. 16); 11 of 42 bays -->
    <!-- empty, cars 4.2-5.1 m long, 1.75-1.95 m wide, 1.4-1.95 m tall, not all square in their -->
    <!-- bays -->
    <geom name="car_S1_body" type="box" pos="-22.532 -13.298 0.438" size="2.141 0.908 0.438" euler="0 0 1.5443" rgba="0.10 0.10 0.11 1"/>
    <geom name="car_S1_cabin" type="box" pos="-22.532 -12.655 1.143" size="1.071 0.828 0.267" euler="0 0 1.5443" rgba="0.30 0.35 0.40 1"/>
    <geom name="car_S2_body" type="box" pos="-17.59 -13.233 0.453" size="2.119 0.88 0.453" euler="0 0 1.5542" rgba="0.75 0.10 0.10 1"/>
    <geom name="car_S2_cabin" type="box" pos="-17.59 -13.423 1.184" size="1.06 0.8 0.279" euler="0 0 1.5542" rgba="0.30 0.35 0.40 1"/>
    <geom name="car_S3_body" type="box" pos="-14.585 -13.145 0.47" size="2.368 0.877 0.47" euler="0 0 1.5479" rgba="0.50 0.52 0.55 1"/>
    <geom name="car_S3_cabin" type="box" pos="-14.585 -13.358 1.235" size="1.184 0.797 0.294" euler="0 0 1.5479" rgba="0.30 0.35 0.40 1"/>
    <geom name="car_S4_body" type="box" pos="-11.949 -13.442 0.443" size="2.128 0.904 0.443" euler="0 0 1.5747" rgba="0.10 0.10 0.11 1"/>
    <geom name="car_S4_cabin" type="box" pos="-11.949 -12.804 1.157" size="1.064 0.824 0.271" euler="0 0 1.5747" rgba="0.30 0.35 0.40 1"/>
    <geom name="car_S5_body" type="box" pos="-9.56 -13.178 0.473" size="2.314 0.898 0.473" euler="0 0 1.5516" rgba="0.10 0.10 0.11 1"/>
    <geom name="car_S5_cabin" type="box" pos="-9.56 -12.484 1.242" size="1.157 0.818 0.296" euler="0 0 1.5516" rgba="0.30 0.35 0.40 1"/>
    <geom name="car_S6_body" type="box" pos="-6.602 -13.181 0.454" size="2.236 0.892 0.454" euler="0 0 1.5715" rgba="0.85 0.85 0.86 1"/>
    <geom name="car_S6_cabin" type="box" pos="-6.602 -13.382 1.187" size="1.118 0.812 0.28" euler="0 0 1.5715" rgba="0.30 0.35 0.40 1"/>
    <geom name="car_S7_body" type="box" pos="-1.482 -13.136 0.463" size="2.234 0.877 0.463" euler="0 0 1.5933" rgba="0.20 0.35 0.25 1"/>
    <geom name="car_S7_cabin" type="box" pos="-1.482 -12.466 1.213" size="1.117 0.797 0.288" euler="0 0 1.5933" rgba="0.30 0.35 0.40 1"/>
    <geom name="car_S8_body" type="box" pos="1.645 -13.335 0.438" size="2.237 0.915 0.438" euler="0 0 1.6726" rgba="0.15 0.20 0.45 1"/>
    <geom name="car_S8_cabin" type="box" pos="1.645 -12.664 1.143" size="1.118 0.835 0.267" euler="0 0 1.6726" rgba="0.30 0.35 0.40 1"/>
    <geom name="car_S9_body" type="box" pos="3.973 -13.237 0.469" size="2.278 0.925 0.469" euler="0 0 1.5809" rgba="0.75 0.10 0.10 1"/>
    <geom name="car_S9_cabin" type="box" pos="3.973 -13.442 1.231" size="1.139 0.845 0.293" euler="0 0 1.5809" rgba="0.30 0.35 0.40 1"/>
    <geom name="car_S10_body" type="box" pos="6.557 -13.246 0.444" size="2.268 0.9 0.444" euler="0 0 1.5647" rgba="0.35 0.30 0.28 1"/>
    <geom name="car_S10_cabin" type="box" pos="6.557 -12.565 1.16" size="1.134 0.82 0.272" euler="0 0 1.5647" rgba="0.30 0.35 0.40 1"/>
    <geom name="car_S11_body" type="box" pos="14.447 -13.09 0.469" size="2.251 0.919 0.469" euler="0 0 1.5657" rgba="0.20 0.35 0.25 1"/>
    <geom name="car_S11_cabin" type="box" pos="14.447 -13.292 1.23" size="1.126 0.839 0.293" euler="0 0 1.5657" rgba="0.30 0.35 0.40 1"/>
    <geom name="car_CS12_body" type="box" pos="-14.617 -2.661 0.441" size="2.163 0.879 0.441" euler="0 0 1.5907" rgba="0.85 0.85 0.86 1"/>
    <geom name="car_CS12_cabin" type="box" pos="-14.617 -3.31 1.153" size="1.082 0.799 0.27" euler="0 0 1.5907" rgba="0.30 0.35 0.40 1"/>
    <geom name="car_CS13_body" type="box" pos="-9.454 -3.02 0.562" size="2.434 0.959 0.562" euler="0 0 1.5717" rgba="0.75 0.10 0.10 1"/>
    <geom name="car_CS13_cabin" type="box" pos="-9.454 -3.75 1.494" size="1.217 0.879 0.369" euler="0 0 1.5717" rgba="0.30 0.35 0.40 1"/>
    <geom name="car_CS14_body" type="box" pos="1.475 -2.781 0.458" size="2.362 0.909 0.458" euler="0 0 1.5697" rgba="0.90 0.90 0.88 1"/>
    <geom name="car_CS14_cabin" type="box" pos="1.475 -3.49 1.2" size="1.181 0.829 0.284" euler="0 0 1.5697" rgba="0.30 0.35 0.40 1"/>
    <geom name="car_CS15_body" type="box" pos="3.88 -2.708 0.55" size="2.392 0.954 0.55" euler="0 0 1.5499" rgba="0.15 0.20 0.45 1"/>
    <geom name="car_CS15_cabin" type="box" pos="3.88 -2.492 1.459" size="1.196 0.874 0.359" euler="0 0 1.5499" rgba="0.30 0.35 0.40 1"/>
    <geom name="car_CS16_body" type="box" pos="9.609 -2.61 0.451" size="2.119 0.885 0.451" euler="0 0 1.5769" rgba="0.35 0.30 0.28 1"/>
    <geom name="car_CS16_cabin" type="box" pos="9.609 -3.245 1.179" size="1.06 0.805 0.278" euler="0 0 1.5769" rgba="0.30 0.35 0.40 1"/>
    <geom name="car_CS17_body" type="box" pos="11.905 -2.699 0.455" size="2.373 0.898 0.455" euler="0 0 1.5614" rgba="0.50 0.52 0.55 1"/>
    <geom name="car_CS17_cabin" type="box" pos="11.905 -3.411 1.191" size="1.187 0.818 0.281" euler="0 0 1.5614" rgba="0.30 0.35 0.40 1"/>
    <geom name="car_CS18_body" type="box" pos="14.546 -2.651 0.474" size="2.242 0.885 0.474" euler="0 0 1.5956" rgba="0.50 0.52 0.55 1"/>
    <geom name="car_CS18_cabin" type="box" pos="14.546 -2.449 1.246" size="1.121 0.805 0.297" euler="0 0 1.5956" rgba="0.30 0.35 0.40 1"/>
    <geom name="car_CN19_body" type="box" pos="-14.435 2.642 0.45" size="2.291 0.888 0.45" euler="0 0 1.5728" rgba="0.20 0.35 0.25 1"/>
    <geom name="car_CN19_cabin" type="box" pos="-14.435 2.435 1.178" size="1.146 0.808 0.277" euler="0 0 1.5728" rgba="0.30 0.35 0.40 1"/>
    <geom name="car_CN20_body" type="box" pos="-12.024 2.689 0.443" size="2.317 0.913 0.443" euler="0 0 1.589" rgba="0.10 0.10 0.11 1"/>
    <geom name="car_CN20_cabin" type="box" pos="-12.024 2.48 1.158" size="1.158 0.833 0.272" euler="0 0 1.589" rgba="0.30 0.35 0.40 1"/>
    <geom name="car_CN21_body" type="box" pos="-9.454 2.486 0.447" size="2.108 0.876 0.447" euler="0 0 1.5982" rgba="0.35 0.30 0.28 1"/>
    <geom name="car_CN21_cabin" type="box" pos="-9.454 2.296 1.167" size="1.054 0.796 0.274" euler="0 0 1.5982" rgba="0.30 0.35 0.40 1"/>
    <geom name="car_CN22_body" type="box" pos="3.993 2.527 0.438" size="2.196 0.924 0.438" euler="0 0 1.5611" rgba="0.35 0.30 0.28 1"/>
    <geom name="car_CN22_cabin" type="box" pos="3.993 2.329 1.144" size="1.098 0.844 0.268" euler="0 0 1.5611" rgba="0.30 0.35 0.40 1"/>
    <geom name="car_CN23_body" type="box" pos="6.4 2.871 0.462" size="2.331 0.899 0.462" euler="0 0 1.5804" rgba="0.90 0.90 0.88 1"/>
    <geom name="car_CN23_cabin" type="box" pos="6.4 2.661 1.211" size="1.166 0.819 0.287" euler="0 0 1.5804" rgba="0.30 0.35 0.40 1"/>
    <geom name="car_CN24_body" type="box" pos="9.772 2.631 0.468" size="2.231 0.884 0.468" euler="0 0 1.6891" rgba="0.90 0.90 0.88 1"/>
    <geom name="car_CN24_cabin" type="box" pos="9.772 3.301 1.227" size="1.116 0.804 0.292" euler="0 0 1.6891" rgba="0.30 0.35 0.40 1"/>
    <geom name="car_CN25_body" type="box" pos="12.022 2.432 0.476" size="2.123 0.883 0.476" euler="0 0 1.5687" rgba="0.85 0.85 0.86 1"/>
    <geom name="car_CN25_cabin" type="box" pos="12.022 2.241 1.25" size="1.062 0.803 0.299" euler="0 0 1.5687" rgba="0.30 0.35 0.40 1"/>
    <geom name="car_N26_body" type="box" pos="1.385 13.205 0.441" size="2.23 0.922 0.441" euler="0 0 1.5888" rgba="0.15 0.20 0.45 1"/>
    <geom name="car_N26_cabin" type="box" pos="1.385 13.406 1.153" size="1.115 0.842 0.27" euler="0 0 1.5888" rgba="0.30 0.35 0.40 1"/>
    <geom name="car_N27_body" type="box" pos="6.44 13.317 0.469" size="2.219 0.919 0.469" euler="0 0 1.5584" rgba="0.10 0.10 0.11 1"/>
    <geom name="car_N27_cabin" type="box" pos="6.44 13.517 1.231" size="1.11 0.839 0.293" euler="0 0 1.5584" rgba="0.30 0.35 0.40 1"/>
    <geom name="car_N28_body" type="box" pos="9.595 13.128 0.438" size="2.25 0.917 0.438" euler="0 0 1.5805" rgba="0.90 0.90 0.88 1"/>
    <geom name="car_N28_cabin" type="box" pos="9.595 13.331 1.142" size="1.125 0.837 0.267" euler="0 0 1.5805" rgba="0.30 0.35 0.40 1"/>
    <geom name="car_N29_body" type="box" pos="12.066 13.202 0.456" size="2.136 0.883 0.456" euler="0 0 1.5773" rgba="0.85 0.85 0.86 1"/>
    <geom name="car_N29_cabin" type="box" pos="12.066 12.561 1.194" size="1.068 0.803 0.282" euler="0 0 1.5773" rgba="0.30 0.35 0.40 1"/>
    <geom name="car_N30_body" type="box" pos="14.513 13.145 0.448" size="2.299 0.903 0.448" euler="0 0 1.5879" rgba="0.15 0.20 0.45 1"/>
    <geom name="car_N30_cabin" type="box" pos="14.513 13.352 1.173" size="1.15 0.823 0.276" euler="0 0 1.5879" rgba="0.30 0.35 0.40 1"/>
    <geom name="car_N31_body" type="box" pos="22.387 13.076 0.537" size="2.388 0.951 0.537" euler="0 0 1.5944" rgba="0.15 0.20 0.45 1"/>
    <geom name="car_N31_cabin" type="box" pos="22.387 12.36 1.421" size="1.194 0.871 0.348" euler="0 0 1.5944" rgba="0.30 0.35 0.40 1"/>
    <!-- wheel stops (1.8 m x 0.15 m x 0.1 m) in the empty bays of the outer rows, and a 0.15 m -->
    <!-- kerb along the central row's spine -->
    <geom name="wheel_stop_S_m20" type="box" pos="-20 -15.3 0.05" size="0.9 0.075 0.05" rgba="0.85 0.80 0.20 1"/>
    <geom name="wheel_stop_S_m4" type="box" pos="-4 -15.3 0.05" size="0.9 0.075 0.05" rgba="0.85 0.80 0.20 1"/>
    <geom name="wheel_stop_S_9p5" type="box" pos="9.5 -15.3 0.05" size="0.9 0.075 0.05" rgba="0.85 0.80 0.20 1"/>
    <geom name="wheel_stop_S_12" type="box" pos="12 -15.3 0.05" size="0.9 0.075 0.05" rgba="0.85 0.80 0.20 1"/>
    <geom name="wheel_stop_N_4" type="box" pos="4 15.3 0.05" size="0.9 0.075 0.05" rgba="0.85 0.80 0.20 1"/>
    <geom name="wheel_stop_N_17p5" type="box" pos="17.5 15.3 0.05" size="0.9 0.075 0.05" rgba="0.85 0.80 0.20 1"/>
    <geom name="wheel_stop_N_20" type="box" pos="20 15.3 0.05" size="0.9 0.075 0.05" rgba="0.85 0.80 0.20 1"/>
    <geom name="kerb_spine_west" type="box" pos="-12 0 0.075" size="3.75 0.15 0.075" rgba="0.85 0.80 0.20 1"/>
    <geom name="kerb_spine_east" type="box" pos="8 0 0.075" size="7.75 0.15 0.075" rgba="0.85 0.80 0.20 1"/>

    <!-- services under the slab: two sprinkler mains along x (0.1 m, underside z = 2.15) over -->
    <!-- the lane edges, light battens between the beams over the lanes, two jet fans (0.4 m, -->
    <!-- 1.2 m long, underside z = 2.2) -->
    <geom name="sprinkler_main_1" type="cylinder" pos="0 -10.6 2.2" size="0.05 23.9" euler="0 1.5708 0" rgba="0.70 0.15 0.12 1"/>
    <geom name="sprinkler_main_2" type="cylinder" pos="0 10.6 2.2" size="0.05 23.9" euler="0 1.5708 0" rgba="0.70 0.15 0.12 1"/>
    <geom name="light_batten_xm20_ym8" type="box" pos="-20 -8 2.66" size="0.75 0.06 0.04" rgba="0.95 0.95 0.90 1"/>
    <geom name="light_batten_xm12_ym8" type="box" pos="-12 -8 2.66" size="0.75 0.06 0.04" rgba="0.95 0.95 0.90 1"/>
    <geom name="light_batten_xm4_ym8" type="box" pos="-4 -8 2.66" size="0.75 0.06 0.04" rgba="0.95 0.95 0.90 1"/>
    <geom name="light_batten_x4_ym8" type="box" pos="4 -8 2.66" size="0.75 0.06 0.04" rgba="0.95 0.95 0.90 1"/>
    <geom name="light_batten_x12_ym8" type="box" pos="12 -8 2.66" size="0.75 0.06 0.04" rgba="0.95 0.95 0.90 1"/>
    <geom name="light_batten_x20_ym8" type="box" pos="20 -8 2.66" size="0.75 0.06 0.04" rgba="0.95 0.95 0.90 1"/>
    <geom name="light_batten_xm20_y8" type="box" pos="-20 8 2.66" size="0.75 0.06 0.04" rgba="0.95 0.95 0.90 1"/>
    <geom name="light_batten_xm12_y8" type="box" pos="-12 8 2.66" size="0.75 0.06 0.04" rgba="0.95 0.95 0.90 1"/>
    <geom name="light_batten_xm4_y8" type="box" pos="-4 8 2.66" size="0.75 0.06 0.04" rgba="0.95 0.95 0.90 1"/>
    <geom name="light_batten_x4_y8" type="box" pos="4 8 2.66" size="0.75 0.06 0.04" rgba="0.95 0.95 0.90 1"/>
    <geom name="light_batten_x12_y8" type="box" pos="12 8 2.66" size="0.75 0.06 0.04" rgba="0.95 0.95 0.90 1"/>
    <geom name="light_batten_x20_y8" type="box" pos="20 8 2.66" size="0.75 0.06 0.04" rgba="0.95 0.95 0.90 1"/>
    <geom name="jet_fan_1" type="cylinder" pos="-12 7.2 2.4" size="0.2 0.6" euler="0 1.5708 0" rgba="0.55 0.57 0.60 1"/>
    <geom name="jet_fan_2" type="cylinder" pos="12 -7.2 2.4" size="0.2 0.6" euler="0 1.5708 0" rgba="0.55 0.57 0.60 1"/>
    <!-- fittings: fire extinguisher boxes on four columns, wheelie bins by the core, a pay -->
    <!-- station by the fire exit -->
    <geom name="extinguisher_box_1" type="box" pos="-16 -3.65 0.9" size="0.2 0.1 0.3" rgba="0.75 0.10 0.10 1"/>
    <geom name="extinguisher_box_2" type="box" pos="0 4.35 0.9" size="0.2 0.1 0.3" rgba="0.75 0.10 0.10 1"/>
    <geom name="extinguisher_box_3" type="box" pos="8 -11.65 0.9" size="0.2 0.1 0.3" rgba="0.75 0.10 0.10 1"/>
    <geom name="extinguisher_box_4" type="box" pos="16 12.35 0.9" size="0.2 0.1 0.3" rgba="0.75 0.10 0.10 1"/>
    <geom name="wheelie_bin_1" type="box" pos="16.6 -15.55 0.55" size="0.3 0.35 0.55" rgba="0.15 0.35 0.20 1"/>
    <geom name="wheelie_bin_2" type="box" pos="17.3 -15.55 0.55" size="0.3 0.35 0.55" rgba="0.15 0.35 0.20 1"/>
    <geom name="pay_station" type="box" pos="-23.65 1.5 0.8" size="0.25 0.3 0.8" rgba="0.25 0.30 0.45 1"/>
  </worldbody>
</mujoco>
