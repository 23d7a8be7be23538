<mujoco model="office_long_corridor">
  <!-- nodlab static world (held-out validation): an office floor with one long, narrow corridor, about 61 -->
  <!-- m x 10 m, floor z = 0, ceiling z = 2.6: office W (9 m x 8 m) | corridor (40.85 m x 1.8 m) | office E -->
  <!-- (10 m x 10 m). The corridor's walls are plain but for two side doors (meeting room S, copy room N), -->
  <!-- a closed stair door and a fire-hose cabinet: along it the LiDAR sees four parallel planes, the -->
  <!-- classic degenerate case. Walls 0.15 m thick; doors 1.0 m x 2.1 m, the corridor's end openings 1.8 m -->
  <!-- x 2.2 m, lintels up to the ceiling. -->
  <!-- Static geometry only; the vehicle is added by the simulator. -->
  <compiler angle="radian"/>

  <worldbody>
    <light name="light_office_long_corridor_key" directional="true" castshadow="false" pos="0 0 20" dir="0.3 0.2 -1" diffuse="0.7 0.7 0.7" specular="0.1 0.1 0.1"/>
    <light name="light_office_long_corridor_fill" directional="true" castshadow="false" pos="0 0 20" dir="-0.4 -0.3 -1" diffuse="0.3 0.3 0.3" specular="0.1 0.1 0.1"/>

    <!-- floor (top face z = 0) and one flat ceiling (lower face z = 2.6) over the whole floor -->
    <geom name="floor" type="plane" pos="21 0 0" size="31 6 0.1" rgba="0.32 0.30 0.28 1"/>
    <geom name="ceiling" type="box" pos="21.075 0 2.65" size="30.225 5.15 0.05" rgba="0.93 0.93 0.92 1"/>

    <!-- office W (clear x -9.0 .. 0.0, y -4.0 .. 4.0): open-plan office at the corridor's west end -->
    <geom name="wall_office_w_west" type="box" pos="-9.075 0 1.3" size="0.075 4.15 1.3" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_office_w_south" type="box" pos="-4.5 -4.075 1.3" size="4.65 0.075 1.3" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_office_w_north" type="box" pos="-4.5 4.075 1.3" size="4.65 0.075 1.3" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_office_w_east_seg1" type="box" pos="0.075 -2.45 1.3" size="0.075 1.55 1.3" rgba="0.88 0.86 0.80 1"/>
    <geom name="opening_lintel_corridor_west" type="box" pos="0.075 0 2.4" size="0.075 0.9 0.2" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_office_w_east_seg2" type="box" pos="0.075 2.45 1.3" size="0.075 1.55 1.3" rgba="0.88 0.86 0.80 1"/>
    <geom name="desk_office_w_1" type="box" pos="-6.7 2.4 0.375" size="0.8 0.4 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_office_w_2" type="box" pos="-3.2 2.4 0.375" size="0.8 0.4 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_office_w_3" type="box" pos="-6.7 -2.4 0.375" size="0.8 0.4 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_office_w_4" type="box" pos="-3.2 -2.4 0.375" size="0.8 0.4 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="cabinet_office_w" type="box" pos="-8.775 0 0.95" size="0.225 1.5 0.95" rgba="0.45 0.48 0.52 1"/>
    <geom name="bookshelf_office_w" type="box" pos="-4 3.825 1" size="1 0.175 1" rgba="0.45 0.48 0.52 1"/>
    <geom name="sofa_office_w" type="box" pos="-2 -3.6 0.4" size="1 0.4 0.4" rgba="0.55 0.38 0.22 1"/>
    <geom name="plant_pot_office_w" type="cylinder" pos="-0.6 3.4 0.45" size="0.25 0.45" rgba="0.3 0.5 0.3 1"/>

    <!-- corridor (clear x 0.15 .. 41.0, y -0.9 .. 0.9: 40.85 m long, 1.8 m wide), plain walls; doors 1.0 -->
    <!-- m x 2.1 m -->
    <!-- south wall: door to meeting room S at x 11.5 .. 12.5, a fire-hose cabinet at x 24 -->
    <geom name="wall_corridor_s_seg1" type="box" pos="5.825 -0.975 1.3" size="5.675 0.075 1.3" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_meeting_room_s" type="box" pos="12 -0.975 2.35" size="0.5 0.075 0.25" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_corridor_s_seg2" type="box" pos="26.75 -0.975 1.3" size="14.25 0.075 1.3" rgba="0.88 0.86 0.80 1"/>
    <geom name="fire_hose_cabinet_corridor" type="box" pos="24 -0.825 1.3" size="0.4 0.075 0.4" rgba="0.70 0.15 0.12 1"/>
    <!-- north wall: a closed stair door (leaf 0.1 m back) at x 19.5 .. 20.5, door to copy room N at x -->
    <!-- 28.5 .. 29.5 -->
    <geom name="wall_corridor_n_seg1" type="box" pos="9.825 0.975 1.3" size="9.675 0.075 1.3" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_stair_n" type="box" pos="20 0.975 2.35" size="0.5 0.075 0.25" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_corridor_n_seg2" type="box" pos="24.5 0.975 1.3" size="4 0.075 1.3" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_copy_room_n" type="box" pos="29 0.975 2.35" size="0.5 0.075 0.25" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_corridor_n_seg3" type="box" pos="35.25 0.975 1.3" size="5.75 0.075 1.3" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_leaf_stair_n" type="box" pos="20 1.025 1.05" size="0.5 0.025 1.05" rgba="0.60 0.45 0.30 1"/>

    <!-- meeting room S (clear x 8.0 .. 16.0, y -5.0 .. -1.05) behind the corridor's south door -->
    <geom name="wall_meeting_room_s_south" type="box" pos="12 -5.075 1.3" size="4.15 0.075 1.3" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_meeting_room_s_west" type="box" pos="7.925 -3.025 1.3" size="0.075 1.975 1.3" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_meeting_room_s_east" type="box" pos="16.075 -3.025 1.3" size="0.075 1.975 1.3" rgba="0.88 0.86 0.80 1"/>
    <geom name="table_meeting_room_s" type="box" pos="12 -3 0.375" size="1.5 0.6 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="sideboard_meeting_room_s" type="box" pos="15.75 -3.5 0.6" size="0.25 1 0.6" rgba="0.45 0.48 0.52 1"/>
    <geom name="whiteboard_meeting_room_s" type="box" pos="8.015 -3 1.5" size="0.015 1 0.6" rgba="0.95 0.95 0.95 1"/>

    <!-- copy room N (clear x 26.5 .. 32.0, y 1.05 .. 4.0) behind the corridor's north door -->
    <geom name="wall_copy_room_n_north" type="box" pos="29.25 4.075 1.3" size="2.9 0.075 1.3" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_copy_room_n_west" type="box" pos="26.425 2.525 1.3" size="0.075 1.475 1.3" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_copy_room_n_east" type="box" pos="32.075 2.525 1.3" size="0.075 1.475 1.3" rgba="0.88 0.86 0.80 1"/>
    <geom name="copier_copy_room_n" type="box" pos="29 3.65 0.55" size="0.6 0.35 0.55" rgba="0.45 0.48 0.52 1"/>
    <geom name="shelf_copy_room_n" type="box" pos="30.9 3.8 1" size="0.9 0.2 1" rgba="0.45 0.48 0.52 1"/>
    <geom name="cabinet_copy_room_n" type="box" pos="26.75 2.05 0.5" size="0.25 0.75 0.5" rgba="0.45 0.48 0.52 1"/>

    <!-- office E (clear x 41.15 .. 51.15, y -5.0 .. 5.0): open-plan office at the corridor's east end -->
    <geom name="wall_office_e_west_seg1" type="box" pos="41.075 -2.95 1.3" size="0.075 2.05 1.3" rgba="0.88 0.86 0.80 1"/>
    <geom name="opening_lintel_corridor_east" type="box" pos="41.075 0 2.4" size="0.075 0.9 0.2" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_office_e_west_seg2" type="box" pos="41.075 2.95 1.3" size="0.075 2.05 1.3" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_office_e_south" type="box" pos="46.15 -5.075 1.3" size="5.15 0.075 1.3" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_office_e_north" type="box" pos="46.15 5.075 1.3" size="5.15 0.075 1.3" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_office_e_east" type="box" pos="51.225 0 1.3" size="0.075 5.15 1.3" rgba="0.80 0.78 0.72 1"/>
    <!-- a block of four desks with a privacy screen in the middle of office E -->
    <geom name="desk_block_office_e" type="box" pos="46.6 0 0.375" size="1.6 0.8 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="screen_desk_block_office_e" type="box" pos="46.6 0 1" size="1.6 0.02 0.25" rgba="0.35 0.40 0.50 1"/>
    <geom name="desk_office_e_n1" type="box" pos="43.8 4.6 0.375" size="0.8 0.4 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_office_e_n2" type="box" pos="46.8 4.6 0.375" size="0.8 0.4 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="cabinet_tall_office_e" type="box" pos="49.75 4.75 0.95" size="0.75 0.25 0.95" rgba="0.45 0.48 0.52 1"/>
    <geom name="cabinet_low_office_e" type="box" pos="43 -4.775 0.5" size="1 0.225 0.5" rgba="0.45 0.48 0.52 1"/>
    <geom name="desk_office_e_s1" type="box" pos="46.8 -4.6 0.375" size="0.8 0.4 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="printer_office_e" type="box" pos="50.2 -4.7 0.5" size="0.4 0.3 0.5" rgba="0.45 0.48 0.52 1"/>
    <geom name="kitchen_counter_office_e" type="box" pos="50.85 -2.5 0.45" size="0.3 1 0.45" rgba="0.55 0.38 0.22 1"/>
    <geom name="column_office_e" type="cylinder" pos="50.3 0 1.3" size="0.25 1.3" rgba="0.70 0.70 0.72 1"/>
    <geom name="plant_pot_office_e" type="cylinder" pos="41.7 4.4 0.45" size="0.25 0.45" rgba="0.3 0.5 0.3 1"/>
  </worldbody>
</mujoco>
