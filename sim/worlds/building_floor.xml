<mujoco model="building_floor">
  <!-- nodlab static world: one indoor building floor, about 40 m x 25 m, floor z = 0, ceiling z = 3.0. -->
  <!-- Corridors: corridor_south (y -6..-4), corridor_north (y 4..6.2), corridor_east (x 17.6..20). -->
  <!-- Rooms: W, hall, office C2, lab C3 (central block); S1..S4 (south band); N1..N4 (north band). -->
  <!-- Doors are 1.0 m wide, 2.25 m high, with a lintel up to the ceiling. Walls are 0.15 m thick. -->
  <!-- Static geometry only; the vehicle is added by the simulator. -->
  <compiler angle="radian"/>

  <worldbody>
    <light name="light_building_key" directional="true" castshadow="false" pos="0 0 20" dir="0.3 0.2 -1" diffuse="0.7 0.7 0.7" specular="0.1 0.1 0.1"/>
    <light name="light_building_fill" directional="true" castshadow="false" pos="0 0 20" dir="-0.4 -0.3 -1" diffuse="0.3 0.3 0.3" specular="0.1 0.1 0.1"/>

    <!-- floor (top face z = 0) and ceiling (lower face z = 3.0) -->
    <geom name="floor" type="plane" pos="0 0 0" size="21 13.5 0.1" rgba="0.32 0.30 0.28 1"/>
    <geom name="ceiling" type="box" pos="0 0 3.05" size="20.15 12.65 0.05" rgba="0.93 0.93 0.92 1"/>

    <!-- outer walls: interior faces at x = +-20, y = +-12.5 -->
    <geom name="wall_outer_south" type="box" pos="0 -12.575 1.5" size="20.15 0.075 1.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_outer_north" type="box" pos="0 12.575 1.5" size="20.15 0.075 1.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_outer_west" type="box" pos="-20.075 0 1.5" size="0.075 12.5 1.5" rgba="0.80 0.78 0.72 1"/>
    <geom name="wall_outer_east" type="box" pos="20.075 0 1.5" size="0.075 12.5 1.5" rgba="0.80 0.78 0.72 1"/>

    <!-- corridor_south (clear y -6.0 .. -4.0, 2.0 m): south wall with doors to rooms S1..S4 and a recess -->
    <geom name="wall_corridor_south_s_seg1" type="box" pos="-17.75 -6.075 1.5" size="2.25 0.075 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_room_s1" type="box" pos="-15 -6.075 2.625" size="0.5 0.075 0.375" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_corridor_south_s_seg2" type="box" pos="-11 -6.075 1.5" size="3.5 0.075 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_room_s2" type="box" pos="-7 -6.075 2.625" size="0.5 0.075 0.375" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_corridor_south_s_seg3" type="box" pos="-5.5 -6.075 1.5" size="1 0.075 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_corridor_south_s_seg4" type="box" pos="-1.25 -6.075 1.5" size="1.75 0.075 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_room_s3_west" type="box" pos="1 -6.075 2.625" size="0.5 0.075 0.375" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_corridor_south_s_seg5" type="box" pos="4.5 -6.075 1.5" size="3 0.075 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_room_s3_east" type="box" pos="8 -6.075 2.625" size="0.5 0.075 0.375" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_corridor_south_s_seg6" type="box" pos="11.5 -6.075 1.5" size="3 0.075 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_room_s4" type="box" pos="15 -6.075 2.625" size="0.5 0.075 0.375" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_corridor_south_s_seg7" type="box" pos="17.75 -6.075 1.5" size="2.25 0.075 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="recess_corridor_south_back" type="box" pos="-3.75 -6.575 1.5" size="0.9 0.075 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="recess_corridor_south_side_w" type="box" pos="-4.575 -6.325 1.5" size="0.075 0.175 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="recess_corridor_south_side_e" type="box" pos="-2.925 -6.325 1.5" size="0.075 0.175 1.5" rgba="0.88 0.86 0.80 1"/>

    <!-- corridor_south north wall = central block south wall (x -20 .. 17.6) -->
    <geom name="wall_corridor_south_n_seg1" type="box" pos="-18.75 -3.925 1.5" size="1.25 0.075 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_room_w_south" type="box" pos="-17 -3.925 2.625" size="0.5 0.075 0.375" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_corridor_south_n_seg2" type="box" pos="-14.25 -3.925 1.5" size="2.25 0.075 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="opening_lintel_hall_south" type="box" pos="-10 -3.925 2.75" size="2 0.075 0.25" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_corridor_south_n_seg3" type="box" pos="-3 -3.925 1.5" size="5 0.075 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_office_c2_south" type="box" pos="2.5 -3.925 2.625" size="0.5 0.075 0.375" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_corridor_south_n_seg4" type="box" pos="10.3 -3.925 1.5" size="7.3 0.075 1.5" rgba="0.88 0.86 0.80 1"/>

    <!-- corridor_north (clear y 4.0 .. 6.2, 2.2 m): south wall = central block north wall -->
    <geom name="wall_corridor_north_s_seg1" type="box" pos="-18.75 3.925 1.5" size="1.25 0.075 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_room_w_north" type="box" pos="-17 3.925 2.625" size="0.5 0.075 0.375" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_corridor_north_s_seg2" type="box" pos="-14 3.925 1.5" size="2.5 0.075 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="opening_lintel_hall_north" type="box" pos="-10 3.925 2.75" size="1.5 0.075 0.25" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_corridor_north_s_seg3" type="box" pos="-3 3.925 1.5" size="5.5 0.075 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_office_c2_north" type="box" pos="3 3.925 2.625" size="0.5 0.075 0.375" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_corridor_north_s_seg4" type="box" pos="7.5 3.925 1.5" size="4 0.075 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_lab_c3_north" type="box" pos="12 3.925 2.625" size="0.5 0.075 0.375" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_corridor_north_s_seg5" type="box" pos="15.05 3.925 1.5" size="2.55 0.075 1.5" rgba="0.88 0.86 0.80 1"/>

    <!-- corridor_north north wall with doors to rooms N1..N4 and a recess -->
    <geom name="wall_corridor_north_n_seg1" type="box" pos="-17.25 6.275 1.5" size="2.75 0.075 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_room_n1" type="box" pos="-14 6.275 2.625" size="0.5 0.075 0.375" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_corridor_north_n_seg2" type="box" pos="-10.5 6.275 1.5" size="3 0.075 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_room_n2_west" type="box" pos="-7 6.275 2.625" size="0.5 0.075 0.375" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_corridor_north_n_seg3" type="box" pos="-4.5 6.275 1.5" size="2 0.075 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_room_n2_east" type="box" pos="-2 6.275 2.625" size="0.5 0.075 0.375" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_corridor_north_n_seg4" type="box" pos="1 6.275 1.5" size="2.5 0.075 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_room_n3" type="box" pos="4 6.275 2.625" size="0.5 0.075 0.375" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_corridor_north_n_seg5" type="box" pos="7 6.275 1.5" size="2.5 0.075 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_corridor_north_n_seg6" type="box" pos="13 6.275 1.5" size="1.5 0.075 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_room_n4" type="box" pos="15 6.275 2.625" size="0.5 0.075 0.375" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_corridor_north_n_seg7" type="box" pos="17.75 6.275 1.5" size="2.25 0.075 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="recess_corridor_north_back" type="box" pos="10.5 6.925 1.5" size="1.15 0.075 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="recess_corridor_north_side_w" type="box" pos="9.425 6.6 1.5" size="0.075 0.25 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="recess_corridor_north_side_e" type="box" pos="11.575 6.6 1.5" size="0.075 0.25 1.5" rgba="0.88 0.86 0.80 1"/>

    <!-- central block (y -3.85 .. 3.85): room W | hall | office C2 | lab C3 | corridor_east -->
    <geom name="wall_room_w_east" type="box" pos="-13.925 0 1.5" size="0.075 3.85 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_hall_east_seg1" type="box" pos="-3.925 -1.425 1.5" size="0.075 2.425 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_hall_office_c2" type="box" pos="-3.925 1.5 2.625" size="0.075 0.5 0.375" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_hall_east_seg2" type="box" pos="-3.925 2.925 1.5" size="0.075 0.925 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_office_c2_east" type="box" pos="6.075 0 1.5" size="0.075 3.85 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_lab_c3_east_seg1" type="box" pos="17.525 -2.175 1.5" size="0.075 1.675 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="door_lintel_lab_c3_east" type="box" pos="17.525 0 2.625" size="0.075 0.5 0.375" rgba="0.78 0.74 0.66 1"/>
    <geom name="wall_lab_c3_east_seg2" type="box" pos="17.525 2.175 1.5" size="0.075 1.675 1.5" rgba="0.88 0.86 0.80 1"/>

    <!-- south band room partitions (y -12.5 .. -6.15) -->
    <geom name="wall_room_s1_s2" type="box" pos="-11.925 -9.325 1.5" size="0.075 3.175 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_room_s2_s3" type="box" pos="-1.925 -9.325 1.5" size="0.075 3.175 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_room_s3_s4" type="box" pos="10.075 -9.325 1.5" size="0.075 3.175 1.5" rgba="0.88 0.86 0.80 1"/>

    <!-- north band room partitions (y 6.35 .. 12.5) -->
    <geom name="wall_room_n1_n2" type="box" pos="-9.925 9.425 1.5" size="0.075 3.075 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_room_n2_n3" type="box" pos="0.075 9.425 1.5" size="0.075 3.075 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_room_n3_n4" type="box" pos="8.075 9.425 1.5" size="0.075 3.075 1.5" rgba="0.88 0.86 0.80 1"/>

    <!-- corridor clutter: pilasters in corridor_east, cooler / cabinet in corridors -->
    <geom name="pilaster_corridor_east_1" type="box" pos="19.85 -2.5 1.5" size="0.15 0.2 1.5" rgba="0.70 0.70 0.72 1"/>
    <geom name="pilaster_corridor_east_2" type="box" pos="19.85 0 1.5" size="0.15 0.2 1.5" rgba="0.70 0.70 0.72 1"/>
    <geom name="pilaster_corridor_east_3" type="box" pos="19.85 2.5 1.5" size="0.15 0.2 1.5" rgba="0.70 0.70 0.72 1"/>
    <geom name="water_cooler_corridor_north" type="box" pos="6.7 6 0.65" size="0.2 0.2 0.65" rgba="0.45 0.48 0.52 1"/>
    <geom name="cabinet_corridor_south" type="box" pos="12.5 -4.2 0.9" size="0.5 0.2 0.9" rgba="0.45 0.48 0.52 1"/>
    <geom name="bench_corridor_south" type="box" pos="-12.75 -5.775 0.225" size="0.75 0.225 0.225" rgba="0.55 0.38 0.22 1"/>

    <!-- hall (x -13.85 .. -4.0): pillars, reception desk, plant pots -->
    <geom name="pillar_hall_1" type="cylinder" pos="-12 -1.8 1.5" size="0.25 1.5" rgba="0.70 0.70 0.72 1"/>
    <geom name="pillar_hall_2" type="cylinder" pos="-12 1.8 1.5" size="0.25 1.5" rgba="0.70 0.70 0.72 1"/>
    <geom name="pillar_hall_3" type="cylinder" pos="-7.5 -1.8 1.5" size="0.25 1.5" rgba="0.70 0.70 0.72 1"/>
    <geom name="pillar_hall_4" type="cylinder" pos="-7.5 1.8 1.5" size="0.25 1.5" rgba="0.70 0.70 0.72 1"/>
    <geom name="desk_reception_hall" type="box" pos="-6 2.65 0.55" size="1 0.35 0.55" rgba="0.55 0.38 0.22 1"/>
    <geom name="plant_pot_hall_1" type="cylinder" pos="-13.4 -3.4 0.5" size="0.3 0.5" rgba="0.3 0.5 0.3 1"/>
    <geom name="plant_pot_hall_2" type="cylinder" pos="-4.5 -3.4 0.5" size="0.3 0.5" rgba="0.3 0.5 0.3 1"/>

    <!-- room W (x -20 .. -14): pass-through meeting room -->
    <geom name="table_room_w" type="box" pos="-15 0 0.375" size="0.5 1 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="cabinet_room_w" type="box" pos="-19.7 0 1" size="0.3 1.5 1" rgba="0.45 0.48 0.52 1"/>

    <!-- office C2 (x -3.85 .. 6.0) -->
    <geom name="desk_office_c2_1" type="box" pos="-0.5 -2.1 0.375" size="1 0.4 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_office_c2_2" type="box" pos="2.5 -2.1 0.375" size="1 0.4 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_office_c2_3" type="box" pos="-0.5 1.4 0.375" size="1 0.4 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="cabinet_office_c2" type="box" pos="5.7 0 0.9" size="0.3 1 0.9" rgba="0.45 0.48 0.52 1"/>

    <!-- lab C3 (x 6.15 .. 17.45) -->
    <geom name="workbench_lab_c3" type="box" pos="12 0 0.45" size="3 0.6 0.45" rgba="0.55 0.38 0.22 1"/>
    <geom name="shelf_lab_c3" type="box" pos="10 -3.6 1.1" size="2 0.25 1.1" rgba="0.45 0.48 0.52 1"/>
    <geom name="pillar_lab_c3" type="cylinder" pos="7.5 2.5 1.5" size="0.25 1.5" rgba="0.70 0.70 0.72 1"/>

    <!-- room S1 (x -20 .. -12) -->
    <geom name="sofa_room_s1" type="box" pos="-18 -12.1 0.4" size="1.5 0.4 0.4" rgba="0.55 0.38 0.22 1"/>
    <geom name="table_room_s1" type="cylinder" pos="-15 -9.5 0.375" size="0.6 0.375" rgba="0.55 0.38 0.22 1"/>

    <!-- room S2 (x -11.85 .. -2.0) -->
    <geom name="desk_room_s2_1" type="box" pos="-9 -9.5 0.375" size="1 0.5 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_room_s2_2" type="box" pos="-5.5 -9.5 0.375" size="1 0.5 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="cabinet_room_s2" type="box" pos="-11.55 -11 0.95" size="0.3 1 0.95" rgba="0.45 0.48 0.52 1"/>

    <!-- room S3 (x -1.85 .. 10.0): pass-through room with two doors to corridor_south -->
    <geom name="table_long_room_s3" type="box" pos="4.5 -12.1 0.375" size="4.5 0.4 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="cabinet_room_s3" type="box" pos="-1.55 -9.5 1" size="0.3 1.5 1" rgba="0.45 0.48 0.52 1"/>
    <geom name="column_room_s3" type="cylinder" pos="4.5 -10.8 1.5" size="0.3 1.5" rgba="0.70 0.70 0.72 1"/>
    <geom name="table_room_s3" type="box" pos="4.5 -7.4 0.375" size="1 0.4 0.375" rgba="0.55 0.38 0.22 1"/>

    <!-- room S4 (x 10.15 .. 20) -->
    <geom name="pillar_room_s4_1" type="cylinder" pos="13 -9.3 1.5" size="0.25 1.5" rgba="0.70 0.70 0.72 1"/>
    <geom name="pillar_room_s4_2" type="cylinder" pos="17 -9.3 1.5" size="0.25 1.5" rgba="0.70 0.70 0.72 1"/>
    <geom name="crate_room_s4" type="box" pos="19.25 -7.5 0.5" size="0.75 0.5 0.5" rgba="0.55 0.38 0.22 1"/>
    <geom name="machine_room_s4" type="box" pos="13 -12 0.75" size="1 0.5 0.75" rgba="0.45 0.48 0.52 1"/>

    <!-- room N1 (x -20 .. -10) -->
    <geom name="shelf_room_n1" type="box" pos="-17 12.25 1" size="2 0.25 1" rgba="0.45 0.48 0.52 1"/>
    <geom name="table_room_n1" type="box" pos="-14.5 9.1 0.375" size="1.5 0.6 0.375" rgba="0.55 0.38 0.22 1"/>

    <!-- room N2 (x -9.85 .. 0): pass-through conference room with two doors to corridor_north -->
    <geom name="table_conference_room_n2" type="box" pos="-4.5 7.6 0.375" size="1.3 0.6 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="cabinet_room_n2" type="box" pos="-4.5 12.2 1" size="1.5 0.3 1" rgba="0.45 0.48 0.52 1"/>
    <geom name="plant_pot_room_n2" type="cylinder" pos="-9.2 11.8 0.5" size="0.3 0.5" rgba="0.3 0.5 0.3 1"/>

    <!-- room N3 (x 0.15 .. 8.0) -->
    <geom name="desk_room_n3_1" type="box" pos="2 9.5 0.375" size="1 0.5 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="desk_room_n3_2" type="box" pos="6 9.5 0.375" size="1 0.5 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="cabinet_room_n3" type="box" pos="7.7 11 0.9" size="0.3 1 0.9" rgba="0.45 0.48 0.52 1"/>

    <!-- room N4 (x 8.15 .. 20) -->
    <geom name="column_room_n4" type="cylinder" pos="14 9.5 1.5" size="0.3 1.5" rgba="0.70 0.70 0.72 1"/>
    <geom name="crates_room_n4" type="box" pos="18 11.25 0.6" size="1 0.75 0.6" rgba="0.55 0.38 0.22 1"/>
    <geom name="shelf_room_n4" type="box" pos="10.5 12.25 1.1" size="1.5 0.25 1.1" rgba="0.45 0.48 0.52 1"/>
  </worldbody>
</mujoco>
