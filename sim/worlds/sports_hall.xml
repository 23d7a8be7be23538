<mujoco model="sports_hall">
  <!-- nodlab static world (held-out validation): a sports hall, 36 m x 20 m inside, floor z = 0, roof z = 7.5, -->
  <!-- with a lobby off its south-east doors. Plain walls 0.3 m but for wall bars and a scoreboard on the north -->
  <!-- wall, basketball backboards at both ends, retractable bleachers along the south wall, roof trusses every -->
  <!-- 6 m with hung light boxes, benches and equipment in the corners. Most of what the LiDAR sees from the middle -->
  <!-- is 8-20 m away. -->
  <!-- Static geometry only; the vehicle is added by the simulator. -->
  <compiler angle="radian"/>

  <worldbody>
    <light name="light_sports_hall_key" directional="true" castshadow="false" pos="0 0 20" dir="0.3 0.2 -1" diffuse="0.7 0.7 0.7" specular="0.1 0.1 0.1"/>
    <light name="light_sports_hall_fill" directional="true" castshadow="false" pos="0 0 20" dir="-0.4 -0.3 -1" diffuse="0.3 0.3 0.3" specular="0.1 0.1 0.1"/>

    <!-- floor (top face z = 0); the roof slab's lower face at z = 7.5 over the hall and its lobby -->
    <geom name="floor" type="plane" pos="18 8 0" size="24 16 0.1" rgba="0.62 0.50 0.34 1"/>
    <geom name="roof" type="box" pos="18 8 7.6" size="18.3 12.3 0.1" rgba="0.90 0.90 0.90 1"/>
    <!-- hall walls 0.3 m, inner faces x = 0, 36 and y = 0, 20; double doors 2 m x 2.4 m north-west and south-east; -->
    <!-- the south-east doors open into a lobby (x 28 .. 36, y -4 .. 0, ceiling 3 m) -->
    <geom name="wall_hall_north_seg1" type="box" pos="1.35 20.15 3.75" size="1.65 0.15 3.75" rgba="0.85 0.83 0.78 1"/>
    <geom name="wall_hall_north_lintel2" type="box" pos="4 20.15 4.95" size="1 0.15 2.55" rgba="0.85 0.83 0.78 1"/>
    <geom name="wall_hall_north_seg2" type="box" pos="20.65 20.15 3.75" size="15.65 0.15 3.75" rgba="0.85 0.83 0.78 1"/>
    <geom name="door_leaves_north" type="box" pos="4 20.225 1.2" size="1 0.025 1.2" rgba="0.60 0.45 0.30 1"/>
    <geom name="wall_hall_south_seg1" type="box" pos="15.35 -0.15 3.75" size="15.65 0.15 3.75" rgba="0.85 0.83 0.78 1"/>
    <geom name="wall_hall_south_lintel2" type="box" pos="32 -0.15 4.95" size="1 0.15 2.55" rgba="0.85 0.83 0.78 1"/>
    <geom name="wall_hall_south_seg2" type="box" pos="34.65 -0.15 3.75" size="1.65 0.15 3.75" rgba="0.85 0.83 0.78 1"/>
    <geom name="wall_hall_west_seg1" type="box" pos="-0.15 10 3.75" size="0.15 10 3.75" rgba="0.85 0.83 0.78 1"/>
    <geom name="wall_hall_east_seg1" type="box" pos="36.15 10 3.75" size="0.15 10 3.75" rgba="0.85 0.83 0.78 1"/>
    <geom name="lobby_ceiling" type="box" pos="32.15 -2.3 3.05" size="4.15 2 0.05" rgba="0.93 0.93 0.92 1"/>
    <geom name="wall_lobby_south" type="box" pos="32.15 -4.15 1.5" size="4.15 0.15 1.5" rgba="0.85 0.83 0.78 1"/>
    <geom name="wall_lobby_west" type="box" pos="28.15 -2.15 1.5" size="0.15 1.85 1.5" rgba="0.85 0.83 0.78 1"/>
    <geom name="wall_lobby_east" type="box" pos="36.15 -2.15 1.5" size="0.15 1.85 1.5" rgba="0.85 0.83 0.78 1"/>
    <geom name="bench_lobby" type="box" pos="32 -3.7 0.225" size="2 0.2 0.225" rgba="0.55 0.38 0.22 1"/>
    <!-- roof trusses across the hall every 6 m: bottom chord 0.2 m x 0.2 m at z 6.3 .. 6.5, top chord under the -->
    <!-- roof, posts between them every 4 m; light boxes hung at 6.0 m between the trusses -->
    <geom name="truss_1_bottom" type="box" pos="6 10 6.4" size="0.1 10 0.1" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_1_top" type="box" pos="6 10 7.4" size="0.1 10 0.1" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_1_post_1" type="box" pos="6 2 6.9" size="0.05 0.05 0.4" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_1_post_2" type="box" pos="6 6 6.9" size="0.05 0.05 0.4" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_1_post_3" type="box" pos="6 10 6.9" size="0.05 0.05 0.4" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_1_post_4" type="box" pos="6 14 6.9" size="0.05 0.05 0.4" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_1_post_5" type="box" pos="6 18 6.9" size="0.05 0.05 0.4" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_2_bottom" type="box" pos="12 10 6.4" size="0.1 10 0.1" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_2_top" type="box" pos="12 10 7.4" size="0.1 10 0.1" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_2_post_1" type="box" pos="12 2 6.9" size="0.05 0.05 0.4" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_2_post_2" type="box" pos="12 6 6.9" size="0.05 0.05 0.4" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_2_post_3" type="box" pos="12 10 6.9" size="0.05 0.05 0.4" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_2_post_4" type="box" pos="12 14 6.9" size="0.05 0.05 0.4" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_2_post_5" type="box" pos="12 18 6.9" size="0.05 0.05 0.4" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_3_bottom" type="box" pos="18 10 6.4" size="0.1 10 0.1" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_3_top" type="box" pos="18 10 7.4" size="0.1 10 0.1" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_3_post_1" type="box" pos="18 2 6.9" size="0.05 0.05 0.4" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_3_post_2" type="box" pos="18 6 6.9" size="0.05 0.05 0.4" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_3_post_3" type="box" pos="18 10 6.9" size="0.05 0.05 0.4" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_3_post_4" type="box" pos="18 14 6.9" size="0.05 0.05 0.4" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_3_post_5" type="box" pos="18 18 6.9" size="0.05 0.05 0.4" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_4_bottom" type="box" pos="24 10 6.4" size="0.1 10 0.1" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_4_top" type="box" pos="24 10 7.4" size="0.1 10 0.1" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_4_post_1" type="box" pos="24 2 6.9" size="0.05 0.05 0.4" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_4_post_2" type="box" pos="24 6 6.9" size="0.05 0.05 0.4" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_4_post_3" type="box" pos="24 10 6.9" size="0.05 0.05 0.4" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_4_post_4" type="box" pos="24 14 6.9" size="0.05 0.05 0.4" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_4_post_5" type="box" pos="24 18 6.9" size="0.05 0.05 0.4" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_5_bottom" type="box" pos="30 10 6.4" size="0.1 10 0.1" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_5_top" type="box" pos="30 10 7.4" size="0.1 10 0.1" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_5_post_1" type="box" pos="30 2 6.9" size="0.05 0.05 0.4" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_5_post_2" type="box" pos="30 6 6.9" size="0.05 0.05 0.4" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_5_post_3" type="box" pos="30 10 6.9" size="0.05 0.05 0.4" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_5_post_4" type="box" pos="30 14 6.9" size="0.05 0.05 0.4" rgba="0.6 0.6 0.62 1"/>
    <geom name="truss_5_post_5" type="box" pos="30 18 6.9" size="0.05 0.05 0.4" rgba="0.6 0.6 0.62 1"/>
    <geom name="light_box_1" type="box" pos="3 5 5.975" size="0.4 0.25 0.075" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_box_2" type="box" pos="3 10 5.975" size="0.4 0.25 0.075" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_box_3" type="box" pos="3 15 5.975" size="0.4 0.25 0.075" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_box_4" type="box" pos="9 5 5.975" size="0.4 0.25 0.075" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_box_5" type="box" pos="9 10 5.975" size="0.4 0.25 0.075" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_box_6" type="box" pos="9 15 5.975" size="0.4 0.25 0.075" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_box_7" type="box" pos="15 5 5.975" size="0.4 0.25 0.075" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_box_8" type="box" pos="15 10 5.975" size="0.4 0.25 0.075" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_box_9" type="box" pos="15 15 5.975" size="0.4 0.25 0.075" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_box_10" type="box" pos="21 5 5.975" size="0.4 0.25 0.075" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_box_11" type="box" pos="21 10 5.975" size="0.4 0.25 0.075" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_box_12" type="box" pos="21 15 5.975" size="0.4 0.25 0.075" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_box_13" type="box" pos="27 5 5.975" size="0.4 0.25 0.075" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_box_14" type="box" pos="27 10 5.975" size="0.4 0.25 0.075" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_box_15" type="box" pos="27 15 5.975" size="0.4 0.25 0.075" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_box_16" type="box" pos="33 5 5.975" size="0.4 0.25 0.075" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_box_17" type="box" pos="33 10 5.975" size="0.4 0.25 0.075" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_box_18" type="box" pos="33 15 5.975" size="0.4 0.25 0.075" rgba="0.98 0.98 0.96 1"/>
    <!-- wall bars along the north wall (x 10 .. 18): posts 0.08 m every 1 m, 0.15 m off the wall, 2.6 m tall -->
    <geom name="wall_bar_post_1" type="box" pos="10 19.81 1.3" size="0.04 0.04 1.3" rgba="0.55 0.38 0.22 1"/>
    <geom name="wall_bar_post_2" type="box" pos="11 19.81 1.3" size="0.04 0.04 1.3" rgba="0.55 0.38 0.22 1"/>
    <geom name="wall_bar_post_3" type="box" pos="12 19.81 1.3" size="0.04 0.04 1.3" rgba="0.55 0.38 0.22 1"/>
    <geom name="wall_bar_post_4" type="box" pos="13 19.81 1.3" size="0.04 0.04 1.3" rgba="0.55 0.38 0.22 1"/>
    <geom name="wall_bar_post_5" type="box" pos="14 19.81 1.3" size="0.04 0.04 1.3" rgba="0.55 0.38 0.22 1"/>
    <geom name="wall_bar_post_6" type="box" pos="15 19.81 1.3" size="0.04 0.04 1.3" rgba="0.55 0.38 0.22 1"/>
    <geom name="wall_bar_post_7" type="box" pos="16 19.81 1.3" size="0.04 0.04 1.3" rgba="0.55 0.38 0.22 1"/>
    <geom name="wall_bar_post_8" type="box" pos="17 19.81 1.3" size="0.04 0.04 1.3" rgba="0.55 0.38 0.22 1"/>
    <geom name="wall_bar_post_9" type="box" pos="18 19.81 1.3" size="0.04 0.04 1.3" rgba="0.55 0.38 0.22 1"/>
    <geom name="wall_bars_top_rail" type="box" pos="14 19.81 2.55" size="4 0.04 0.05" rgba="0.55 0.38 0.22 1"/>
    <!-- basketball backboards at both ends, 1.8 m x 1.05 m at z 2.9 .. 3.95, 1.2 m off the wall on an arm -->
    <geom name="backboard_west" type="box" pos="1.225 10 3.425" size="0.025 0.9 0.525" rgba="0.95 0.95 0.95 1"/>
    <geom name="backboard_arm_west" type="box" pos="0.6 10 3.4" size="0.6 0.1 0.1" rgba="0.6 0.6 0.62 1"/>
    <geom name="backboard_east" type="box" pos="34.775 10 3.425" size="0.025 0.9 0.525" rgba="0.95 0.95 0.95 1"/>
    <geom name="backboard_arm_east" type="box" pos="35.4 10 3.4" size="0.6 0.1 0.1" rgba="0.6 0.6 0.62 1"/>
    <!-- retractable bleachers along the south wall (x 8 .. 28): five rows 0.8 m deep and 0.45 m high -->
    <geom name="bleacher_row_1" type="box" pos="18 2 0.225" size="10 2 0.225" rgba="0.40 0.42 0.48 1"/>
    <geom name="bleacher_row_2" type="box" pos="18 1.6 0.675" size="10 1.6 0.225" rgba="0.40 0.42 0.48 1"/>
    <geom name="bleacher_row_3" type="box" pos="18 1.2 1.125" size="10 1.2 0.225" rgba="0.40 0.42 0.48 1"/>
    <geom name="bleacher_row_4" type="box" pos="18 0.8 1.575" size="10 0.8 0.225" rgba="0.40 0.42 0.48 1"/>
    <geom name="bleacher_row_5" type="box" pos="18 0.4 2.025" size="10 0.4 0.225" rgba="0.40 0.42 0.48 1"/>
    <!-- equipment in the north-east corner: stacked mats, a vaulting box, a rolling rack; benches along the west wall -->
    <geom name="mats_stack" type="box" pos="32 18.5 0.3" size="1 1 0.3" rgba="0.20 0.35 0.60 1"/>
    <geom name="vaulting_box" type="box" pos="29.25 19 0.55" size="0.75 0.4 0.55" rgba="0.55 0.38 0.22 1"/>
    <geom name="ball_rack" type="box" pos="34.75 19.2 0.5" size="0.75 0.4 0.5" rgba="0.6 0.6 0.62 1"/>
    <geom name="bench_west_1" type="box" pos="0.4 15 0.225" size="0.2 2 0.225" rgba="0.55 0.38 0.22 1"/>
    <geom name="bench_west_2" type="box" pos="0.4 5 0.225" size="0.2 2 0.225" rgba="0.55 0.38 0.22 1"/>
    <geom name="scoreboard" type="box" pos="18 19.925 4.6" size="1.5 0.075 0.6" rgba="0.15 0.15 0.15 1"/>
  </worldbody>
</mujoco>
