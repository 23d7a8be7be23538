<mujoco model="school_ring">
  <!-- nodlab static world (held-out validation): a school floor, a ring corridor round a courtyard block, -->
  <!-- about 39 m x 33 m, floor z = 0, ceiling z = 3.0. The corridor is 2.4 m wide round a 30 m x 16 m -->
  <!-- centre line, with four classrooms (7.5 m x 7 m) behind each long leg, a stair hall off the west leg and -->
  <!-- a fire door in the east leg. Window reveals in the courtyard wall along the south and west legs, lockers, -->
  <!-- notice boards and ceiling light panels; the north leg's courtyard wall and the east leg are plain. -->
  <!-- Walls 0.25 m (partitions 0.15 m); doors 1.0 m x 2.1 m. -->
  <!-- Static geometry only; the vehicle is added by the simulator. -->
  <compiler angle="radian"/>

  <worldbody>
    <light name="light_school_ring_key" directional="true" castshadow="false" pos="0 0 20" dir="0.3 0.2 -1" diffuse="0.7 0.7 0.7" specular="0.1 0.1 0.1"/>
    <light name="light_school_ring_fill" directional="true" castshadow="false" pos="0 0 20" dir="-0.4 -0.3 -1" diffuse="0.3 0.3 0.3" specular="0.1 0.1 0.1"/>

    <!-- floor (top face z = 0) and one flat ceiling slab (lower face z = 3.0) over the whole floor -->
    <geom name="floor" type="plane" pos="12 8 0" size="22 18 0.1" rgba="0.42 0.40 0.36 1"/>
    <geom name="ceiling" type="box" pos="11.85 8 3.05" size="19.6 16.6 0.05" rgba="0.93 0.93 0.92 1"/>
    <!-- courtyard block inside the ring: walls 0.25 m, windows 2.0 m x 1.3 m (sill 0.9, head 2.2) with panes 0.2 m -->
    <!-- behind the corridor face (opaque to the LiDAR) along the south and west legs; north and east faces plain -->
    <geom name="wall_block_south_seg1" type="box" pos="1.85 1.325 1.5" size="0.65 0.125 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_south_lintel2" type="box" pos="3.5 1.325 2.6" size="1 0.125 0.4" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_south_sill2" type="box" pos="3.5 1.325 0.45" size="1 0.125 0.45" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_south_seg2" type="box" pos="5.25 1.325 1.5" size="0.75 0.125 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_south_lintel3" type="box" pos="7 1.325 2.6" size="1 0.125 0.4" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_south_sill3" type="box" pos="7 1.325 0.45" size="1 0.125 0.45" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_south_seg3" type="box" pos="8.75 1.325 1.5" size="0.75 0.125 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_south_lintel4" type="box" pos="10.5 1.325 2.6" size="1 0.125 0.4" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_south_sill4" type="box" pos="10.5 1.325 0.45" size="1 0.125 0.45" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_south_seg4" type="box" pos="12.25 1.325 1.5" size="0.75 0.125 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_south_lintel5" type="box" pos="14 1.325 2.6" size="1 0.125 0.4" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_south_sill5" type="box" pos="14 1.325 0.45" size="1 0.125 0.45" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_south_seg5" type="box" pos="15.75 1.325 1.5" size="0.75 0.125 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_south_lintel6" type="box" pos="17.5 1.325 2.6" size="1 0.125 0.4" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_south_sill6" type="box" pos="17.5 1.325 0.45" size="1 0.125 0.45" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_south_seg6" type="box" pos="19.25 1.325 1.5" size="0.75 0.125 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_south_lintel7" type="box" pos="21 1.325 2.6" size="1 0.125 0.4" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_south_sill7" type="box" pos="21 1.325 0.45" size="1 0.125 0.45" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_south_seg7" type="box" pos="22.75 1.325 1.5" size="0.75 0.125 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_south_lintel8" type="box" pos="24.5 1.325 2.6" size="1 0.125 0.4" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_south_sill8" type="box" pos="24.5 1.325 0.45" size="1 0.125 0.45" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_south_seg8" type="box" pos="27.15 1.325 1.5" size="1.65 0.125 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="pane_block_south_1" type="box" pos="3.5 1.41 1.55" size="1 0.01 0.65" rgba="0.55 0.65 0.70 1"/>
    <geom name="pane_block_south_2" type="box" pos="7 1.41 1.55" size="1 0.01 0.65" rgba="0.55 0.65 0.70 1"/>
    <geom name="pane_block_south_3" type="box" pos="10.5 1.41 1.55" size="1 0.01 0.65" rgba="0.55 0.65 0.70 1"/>
    <geom name="pane_block_south_4" type="box" pos="14 1.41 1.55" size="1 0.01 0.65" rgba="0.55 0.65 0.70 1"/>
    <geom name="pane_block_south_5" type="box" pos="17.5 1.41 1.55" size="1 0.01 0.65" rgba="0.55 0.65 0.70 1"/>
    <geom name="pane_block_south_6" type="box" pos="21 1.41 1.55" size="1 0.01 0.65" rgba="0.55 0.65 0.70 1"/>
    <geom name="pane_block_south_7" type="box" pos="24.5 1.41 1.55" size="1 0.01 0.65" rgba="0.55 0.65 0.70 1"/>
    <geom name="wall_block_north" type="box" pos="15 14.675 1.5" size="13.8 0.125 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_west_seg1" type="box" pos="1.325 2.475 1.5" size="0.125 1.025 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_west_lintel2" type="box" pos="1.325 4.5 2.6" size="0.125 1 0.4" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_west_sill2" type="box" pos="1.325 4.5 0.45" size="0.125 1 0.45" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_west_seg2" type="box" pos="1.325 6.25 1.5" size="0.125 0.75 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_west_lintel3" type="box" pos="1.325 8 2.6" size="0.125 1 0.4" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_west_sill3" type="box" pos="1.325 8 0.45" size="0.125 1 0.45" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_west_seg3" type="box" pos="1.325 9.75 1.5" size="0.125 0.75 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_west_lintel4" type="box" pos="1.325 11.5 2.6" size="0.125 1 0.4" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_west_sill4" type="box" pos="1.325 11.5 0.45" size="0.125 1 0.45" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_block_west_seg4" type="box" pos="1.325 13.525 1.5" size="0.125 1.025 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="pane_block_west_1" type="box" pos="1.41 4.5 1.55" size="0.01 1 0.65" rgba="0.55 0.65 0.70 1"/>
    <geom name="pane_block_west_2" type="box" pos="1.41 8 1.55" size="0.01 1 0.65" rgba="0.55 0.65 0.70 1"/>
    <geom name="pane_block_west_3" type="box" pos="1.41 11.5 1.55" size="0.01 1 0.65" rgba="0.55 0.65 0.70 1"/>
    <geom name="wall_block_east" type="box" pos="28.675 8 1.5" size="0.125 6.55 1.5" rgba="0.88 0.86 0.80 1"/>
    <!-- the ring corridor's outer walls, 0.25 m: classroom doors 1.0 m x 2.1 m, a fire door east (leaf 0.1 m -->
    <!-- back in its frame), the 3 m x 2.6 m opening to the stair hall west -->
    <geom name="wall_outer_south_seg1" type="box" pos="0.9 -1.325 1.5" size="2.35 0.125 1.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_outer_south_lintel2" type="box" pos="3.75 -1.325 2.55" size="0.5 0.125 0.45" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_outer_south_seg2" type="box" pos="7.5 -1.325 1.5" size="3.25 0.125 1.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_outer_south_lintel3" type="box" pos="11.25 -1.325 2.55" size="0.5 0.125 0.45" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_outer_south_seg3" type="box" pos="15 -1.325 1.5" size="3.25 0.125 1.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_outer_south_lintel4" type="box" pos="18.75 -1.325 2.55" size="0.5 0.125 0.45" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_outer_south_seg4" type="box" pos="22.5 -1.325 1.5" size="3.25 0.125 1.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_outer_south_lintel5" type="box" pos="26.25 -1.325 2.55" size="0.5 0.125 0.45" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_outer_south_seg5" type="box" pos="29.1 -1.325 1.5" size="2.35 0.125 1.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_outer_north_seg1" type="box" pos="0.9 17.325 1.5" size="2.35 0.125 1.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_outer_north_lintel2" type="box" pos="3.75 17.325 2.55" size="0.5 0.125 0.45" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_outer_north_seg2" type="box" pos="7.5 17.325 1.5" size="3.25 0.125 1.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_outer_north_lintel3" type="box" pos="11.25 17.325 2.55" size="0.5 0.125 0.45" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_outer_north_seg3" type="box" pos="15 17.325 1.5" size="3.25 0.125 1.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_outer_north_lintel4" type="box" pos="18.75 17.325 2.55" size="0.5 0.125 0.45" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_outer_north_seg4" type="box" pos="21.875 17.325 1.5" size="2.625 0.125 1.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_outer_north_lintel5" type="box" pos="25 17.325 2.55" size="0.5 0.125 0.45" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_outer_north_seg5" type="box" pos="28.475 17.325 1.5" size="2.975 0.125 1.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_outer_east_seg1" type="box" pos="31.325 3.1 1.5" size="0.125 4.3 1.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_outer_east_lintel2" type="box" pos="31.325 8 2.55" size="0.125 0.6 0.45" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_outer_east_seg2" type="box" pos="31.325 12.9 1.5" size="0.125 4.3 1.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="door_leaf_fire_east" type="box" pos="31.32 8 1.05" size="0.02 0.6 1.05" rgba="0.60 0.45 0.30 1"/>
    <geom name="wall_outer_west_seg1" type="box" pos="-1.325 2.65 1.5" size="0.125 3.85 1.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_outer_west_lintel2" type="box" pos="-1.325 8 2.8" size="0.125 1.5 0.2" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_outer_west_seg2" type="box" pos="-1.325 13.35 1.5" size="0.125 3.85 1.5" rgba="0.80 0.78 0.72 1"/>
    <!-- in the corridor: lockers along the south leg, notice boards on the north leg, ceiling light panels -->
    <geom name="lockers_south_1" type="box" pos="7.75 -1 0.9" size="2.75 0.2 0.9" rgba="0.45 0.48 0.52 1"/>
    <geom name="lockers_south_2" type="box" pos="15 -1 0.9" size="2.5 0.2 0.9" rgba="0.45 0.48 0.52 1"/>
    <geom name="notice_board_north_1" type="box" pos="7.5 17.19 1.65" size="0.6 0.01 0.45" rgba="0.70 0.55 0.35 1"/>
    <geom name="notice_board_north_2" type="box" pos="15 17.19 1.65" size="0.6 0.01 0.45" rgba="0.70 0.55 0.35 1"/>
    <geom name="notice_board_north_3" type="box" pos="22.5 17.19 1.65" size="0.6 0.01 0.45" rgba="0.70 0.55 0.35 1"/>
    <geom name="extinguisher_east" type="box" pos="31.125 3.125 0.75" size="0.075 0.125 0.25" rgba="0.70 0.15 0.12 1"/>
    <geom name="light_panel_1" type="box" pos="2.5 0 2.98" size="0.6 0.15 0.02" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_panel_2" type="box" pos="2.5 16 2.98" size="0.6 0.15 0.02" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_panel_3" type="box" pos="7.5 0 2.98" size="0.6 0.15 0.02" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_panel_4" type="box" pos="7.5 16 2.98" size="0.6 0.15 0.02" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_panel_5" type="box" pos="12.5 0 2.98" size="0.6 0.15 0.02" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_panel_6" type="box" pos="12.5 16 2.98" size="0.6 0.15 0.02" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_panel_7" type="box" pos="17.5 0 2.98" size="0.6 0.15 0.02" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_panel_8" type="box" pos="17.5 16 2.98" size="0.6 0.15 0.02" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_panel_9" type="box" pos="22.5 0 2.98" size="0.6 0.15 0.02" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_panel_10" type="box" pos="22.5 16 2.98" size="0.6 0.15 0.02" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_panel_11" type="box" pos="27.5 0 2.98" size="0.6 0.15 0.02" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_panel_12" type="box" pos="27.5 16 2.98" size="0.6 0.15 0.02" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_panel_13" type="box" pos="0 4 2.98" size="0.15 0.6 0.02" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_panel_14" type="box" pos="30 4 2.98" size="0.15 0.6 0.02" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_panel_15" type="box" pos="0 8 2.98" size="0.15 0.6 0.02" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_panel_16" type="box" pos="30 8 2.98" size="0.15 0.6 0.02" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_panel_17" type="box" pos="0 12 2.98" size="0.15 0.6 0.02" rgba="0.98 0.98 0.96 1"/>
    <geom name="light_panel_18" type="box" pos="30 12 2.98" size="0.15 0.6 0.02" rgba="0.98 0.98 0.96 1"/>
    <!-- classrooms south (y -8.45 .. -1.45) and north (y 17.45 .. 24.45), partitions 0.15 m, desks in rows -->
    <geom name="wall_class_south_back" type="box" pos="15 -8.525 1.5" size="16.45 0.075 1.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_class_south_west" type="box" pos="-1.375 -4.95 1.5" size="0.075 3.5 1.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_class_south_east" type="box" pos="31.375 -4.95 1.5" size="0.075 3.5 1.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_class_south_part_7_5" type="box" pos="7.5 -4.95 1.5" size="0.075 3.5 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_class_south_part_15" type="box" pos="15 -4.95 1.5" size="0.075 3.5 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_class_south_part_22_5" type="box" pos="22.5 -4.95 1.5" size="0.075 3.5 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="desk_south_1_11" type="box" pos="0.6625 -6.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_1_12" type="box" pos="3.0625 -6.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_1_13" type="box" pos="5.4625 -6.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_1_21" type="box" pos="0.6625 -5.45 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_1_22" type="box" pos="3.0625 -5.45 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_1_23" type="box" pos="5.4625 -5.45 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_1_31" type="box" pos="0.6625 -3.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_1_32" type="box" pos="3.0625 -3.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_1_33" type="box" pos="5.4625 -3.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="teacher_desk_south_1" type="box" pos="3.0625 -2.65 0.39" size="0.8 0.35 0.39" rgba="0.55 0.38 0.22 1"/>
    <geom name="whiteboard_south_1" type="box" pos="3.0625 -8.44 1.5" size="1.5 0.01 0.6" rgba="0.95 0.95 0.95 1"/>
    <geom name="cupboard_south_1" type="box" pos="7.175 -4.95 0.6" size="0.25 1 0.6" rgba="0.45 0.48 0.52 1"/>
    <geom name="desk_south_2_11" type="box" pos="8.85 -6.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_2_12" type="box" pos="11.25 -6.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_2_13" type="box" pos="13.65 -6.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_2_21" type="box" pos="8.85 -5.45 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_2_22" type="box" pos="11.25 -5.45 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_2_23" type="box" pos="13.65 -5.45 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_2_31" type="box" pos="8.85 -3.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_2_32" type="box" pos="11.25 -3.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_2_33" type="box" pos="13.65 -3.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="teacher_desk_south_2" type="box" pos="11.25 -2.65 0.39" size="0.8 0.35 0.39" rgba="0.55 0.38 0.22 1"/>
    <geom name="whiteboard_south_2" type="box" pos="11.25 -8.44 1.5" size="1.5 0.01 0.6" rgba="0.95 0.95 0.95 1"/>
    <geom name="cupboard_south_2" type="box" pos="14.675 -4.95 0.6" size="0.25 1 0.6" rgba="0.45 0.48 0.52 1"/>
    <geom name="desk_south_3_11" type="box" pos="16.35 -6.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_3_12" type="box" pos="18.75 -6.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_3_13" type="box" pos="21.15 -6.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_3_21" type="box" pos="16.35 -5.45 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_3_22" type="box" pos="18.75 -5.45 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_3_23" type="box" pos="21.15 -5.45 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_3_31" type="box" pos="16.35 -3.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_3_32" type="box" pos="18.75 -3.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_3_33" type="box" pos="21.15 -3.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="teacher_desk_south_3" type="box" pos="18.75 -2.65 0.39" size="0.8 0.35 0.39" rgba="0.55 0.38 0.22 1"/>
    <geom name="whiteboard_south_3" type="box" pos="18.75 -8.44 1.5" size="1.5 0.01 0.6" rgba="0.95 0.95 0.95 1"/>
    <geom name="cupboard_south_3" type="box" pos="22.175 -4.95 0.6" size="0.25 1 0.6" rgba="0.45 0.48 0.52 1"/>
    <geom name="desk_south_4_11" type="box" pos="24.5375 -6.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_4_12" type="box" pos="26.9375 -6.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_4_13" type="box" pos="29.3375 -6.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_4_21" type="box" pos="24.5375 -5.45 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_4_22" type="box" pos="26.9375 -5.45 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_4_23" type="box" pos="29.3375 -5.45 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_4_31" type="box" pos="24.5375 -3.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_4_32" type="box" pos="26.9375 -3.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_south_4_33" type="box" pos="29.3375 -3.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="teacher_desk_south_4" type="box" pos="26.9375 -2.65 0.39" size="0.8 0.35 0.39" rgba="0.55 0.38 0.22 1"/>
    <geom name="whiteboard_south_4" type="box" pos="26.9375 -8.44 1.5" size="1.5 0.01 0.6" rgba="0.95 0.95 0.95 1"/>
    <geom name="cupboard_south_4" type="box" pos="31.05 -4.95 0.6" size="0.25 1 0.6" rgba="0.45 0.48 0.52 1"/>
    <geom name="wall_class_north_back" type="box" pos="15 24.525 1.5" size="16.45 0.075 1.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_class_north_west" type="box" pos="-1.375 20.95 1.5" size="0.075 3.5 1.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_class_north_east" type="box" pos="31.375 20.95 1.5" size="0.075 3.5 1.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_class_north_part_7_5" type="box" pos="7.5 20.95 1.5" size="0.075 3.5 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_class_north_part_15" type="box" pos="15 20.95 1.5" size="0.075 3.5 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_class_north_part_22_5" type="box" pos="22.5 20.95 1.5" size="0.075 3.5 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="desk_north_1_11" type="box" pos="0.6625 22.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_1_12" type="box" pos="3.0625 22.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_1_13" type="box" pos="5.4625 22.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_1_21" type="box" pos="0.6625 21.45 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_1_22" type="box" pos="3.0625 21.45 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_1_23" type="box" pos="5.4625 21.45 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_1_31" type="box" pos="0.6625 19.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_1_32" type="box" pos="3.0625 19.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_1_33" type="box" pos="5.4625 19.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="teacher_desk_north_1" type="box" pos="3.0625 18.65 0.39" size="0.8 0.35 0.39" rgba="0.55 0.38 0.22 1"/>
    <geom name="whiteboard_north_1" type="box" pos="3.0625 24.44 1.5" size="1.5 0.01 0.6" rgba="0.95 0.95 0.95 1"/>
    <geom name="cupboard_north_1" type="box" pos="7.175 20.95 0.6" size="0.25 1 0.6" rgba="0.45 0.48 0.52 1"/>
    <geom name="desk_north_2_11" type="box" pos="8.85 22.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_2_12" type="box" pos="11.25 22.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_2_13" type="box" pos="13.65 22.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_2_21" type="box" pos="8.85 21.45 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_2_22" type="box" pos="11.25 21.45 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_2_23" type="box" pos="13.65 21.45 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_2_31" type="box" pos="8.85 19.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_2_32" type="box" pos="11.25 19.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_2_33" type="box" pos="13.65 19.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="teacher_desk_north_2" type="box" pos="11.25 18.65 0.39" size="0.8 0.35 0.39" rgba="0.55 0.38 0.22 1"/>
    <geom name="whiteboard_north_2" type="box" pos="11.25 24.44 1.5" size="1.5 0.01 0.6" rgba="0.95 0.95 0.95 1"/>
    <geom name="cupboard_north_2" type="box" pos="14.675 20.95 0.6" size="0.25 1 0.6" rgba="0.45 0.48 0.52 1"/>
    <geom name="desk_north_3_11" type="box" pos="16.35 22.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_3_12" type="box" pos="18.75 22.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_3_13" type="box" pos="21.15 22.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_3_21" type="box" pos="16.35 21.45 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_3_22" type="box" pos="18.75 21.45 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_3_23" type="box" pos="21.15 21.45 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_3_31" type="box" pos="16.35 19.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_3_32" type="box" pos="18.75 19.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_3_33" type="box" pos="21.15 19.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="teacher_desk_north_3" type="box" pos="18.75 18.65 0.39" size="0.8 0.35 0.39" rgba="0.55 0.38 0.22 1"/>
    <geom name="whiteboard_north_3" type="box" pos="18.75 24.44 1.5" size="1.5 0.01 0.6" rgba="0.95 0.95 0.95 1"/>
    <geom name="cupboard_north_3" type="box" pos="22.175 20.95 0.6" size="0.25 1 0.6" rgba="0.45 0.48 0.52 1"/>
    <geom name="desk_north_4_11" type="box" pos="24.5375 22.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_4_12" type="box" pos="26.9375 22.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_4_13" type="box" pos="29.3375 22.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_4_21" type="box" pos="24.5375 21.45 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_4_22" type="box" pos="26.9375 21.45 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_4_23" type="box" pos="29.3375 21.45 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_4_31" type="box" pos="24.5375 19.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_4_32" type="box" pos="26.9375 19.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_north_4_33" type="box" pos="29.3375 19.95 0.375" size="0.6 0.3 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="teacher_desk_north_4" type="box" pos="26.9375 18.65 0.39" size="0.8 0.35 0.39" rgba="0.55 0.38 0.22 1"/>
    <geom name="whiteboard_north_4" type="box" pos="26.9375 24.44 1.5" size="1.5 0.01 0.6" rgba="0.95 0.95 0.95 1"/>
    <geom name="cupboard_north_4" type="box" pos="31.05 20.95 0.6" size="0.25 1 0.6" rgba="0.45 0.48 0.52 1"/>
    <!-- stair hall west (x -7.6 .. -1.45, y 4 .. 12): a stair flight up its west side, a bench, a plant -->
    <geom name="wall_hall_south" type="box" pos="-4.6 3.925 1.5" size="3.15 0.075 1.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_hall_north" type="box" pos="-4.6 12.075 1.5" size="3.15 0.075 1.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_hall_west" type="box" pos="-7.675 8 1.5" size="0.075 4 1.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="stair_step_1" type="box" pos="-6.9 8 0.125" size="0.7 3 0.125" rgba="0.70 0.70 0.68 1"/>
    <geom name="stair_step_2" type="box" pos="-6.9 8.275 0.375" size="0.7 2.725 0.125" rgba="0.70 0.70 0.68 1"/>
    <geom name="stair_step_3" type="box" pos="-6.9 8.55 0.625" size="0.7 2.45 0.125" rgba="0.70 0.70 0.68 1"/>
    <geom name="stair_step_4" type="box" pos="-6.9 8.825 0.875" size="0.7 2.175 0.125" rgba="0.70 0.70 0.68 1"/>
    <geom name="stair_step_5" type="box" pos="-6.9 9.1 1.125" size="0.7 1.9 0.125" rgba="0.70 0.70 0.68 1"/>
    <geom name="stair_step_6" type="box" pos="-6.9 9.375 1.375" size="0.7 1.625 0.125" rgba="0.70 0.70 0.68 1"/>
    <geom name="stair_step_7" type="box" pos="-6.9 9.65 1.625" size="0.7 1.35 0.125" rgba="0.70 0.70 0.68 1"/>
    <geom name="stair_step_8" type="box" pos="-6.9 9.925 1.875" size="0.7 1.075 0.125" rgba="0.70 0.70 0.68 1"/>
    <geom name="stair_step_9" type="box" pos="-6.9 10.2 2.125" size="0.7 0.8 0.125" rgba="0.70 0.70 0.68 1"/>
    <geom name="stair_step_10" type="box" pos="-6.9 10.475 2.375" size="0.7 0.525 0.125" rgba="0.70 0.70 0.68 1"/>
    <geom name="stair_rail" type="box" pos="-6.175 8 0.95" size="0.025 3 0.05" rgba="0.3 0.3 0.3 1"/>
    <geom name="bench_hall" type="box" pos="-3.5 11.6 0.225" size="1 0.2 0.225" rgba="0.55 0.38 0.22 1"/>
    <geom name="plant_pot_hall" type="cylinder" pos="-2.2 4.6 0.25" size="0.25 0.25" rgba="0.3 0.5 0.3 1"/>
  </worldbody>
</mujoco>
