<mujoco model="apartment_flat">
  <!-- nodlab static world (held-out validation): a residential flat, 12 m x 8 m inside under a 2.5 m ceiling. -->
  <!-- A 1.2 m hallway runs east-west through the middle; north of it a living room, a kitchen and a bedroom, -->
  <!-- south of it the entrance, a bathroom (door closed), a second bedroom and a study. Doors 1.0 m x 2.1 m, -->
  <!-- partitions 0.1 m, outer walls 0.2 m. Furnished: sofa, shelves, kitchen units, beds, wardrobes, desks. -->
  <!-- Rooms 3-5 m across, so most of what the LiDAR sees is within 3 m. -->
  <!-- Static geometry only; the vehicle is added by the simulator. -->
  <compiler angle="radian"/>

  <worldbody>
    <light name="light_flat_key" directional="true" castshadow="false" pos="0 0 20" dir="0.3 0.2 -1" diffuse="0.7 0.7 0.7" specular="0.1 0.1 0.1"/>
    <light name="light_flat_fill" directional="true" castshadow="false" pos="0 0 20" dir="-0.4 -0.3 -1" diffuse="0.3 0.3 0.3" specular="0.1 0.1 0.1"/>
    <!-- floor (top face z = 0) and ceiling slab (lower face z = 2.5) over the flat -->
    <geom name="floor" type="plane" pos="6 4 0" size="8 6 0.1" rgba="0.60 0.52 0.42 1"/>
    <geom name="ceiling" type="box" pos="6 4 2.55" size="6.2 4.2 0.05" rgba="0.96 0.96 0.95 1"/>
    <!-- outer walls 0.2 m, inner faces x = 0, 12 and y = 0, 8 -->
    <geom name="wall_outer_south" type="box" pos="6 -0.1 1.25" size="6.2 0.1 1.25" rgba="0.90 0.88 0.84 1"/>
    <geom name="wall_outer_north" type="box" pos="6 8.1 1.25" size="6.2 0.1 1.25" rgba="0.90 0.88 0.84 1"/>
    <geom name="wall_outer_west" type="box" pos="-0.1 4 1.25" size="0.1 4 1.25" rgba="0.90 0.88 0.84 1"/>
    <geom name="wall_outer_east" type="box" pos="12.1 4 1.25" size="0.1 4 1.25" rgba="0.90 0.88 0.84 1"/>
    <!-- hallway y 3.5 .. 4.7 (1.2 m) between partitions 0.1 m thick; doors 1.0 m x 2.1 m -->
    <geom name="wall_hall_north_seg0" type="box" pos="1 4.75 1.25" size="1 0.05 1.25" rgba="0.90 0.88 0.84 1"/>
    <geom name="wall_hall_north_seg1" type="box" pos="4.5 4.75 1.25" size="1.5 0.05 1.25" rgba="0.90 0.88 0.84 1"/>
    <geom name="wall_hall_north_seg2" type="box" pos="8.25 4.75 1.25" size="1.25 0.05 1.25" rgba="0.90 0.88 0.84 1"/>
    <geom name="wall_hall_north_seg3" type="box" pos="11.25 4.75 1.25" size="0.75 0.05 1.25" rgba="0.90 0.88 0.84 1"/>
    <geom name="wall_hall_north_lintel0" type="box" pos="2.5 4.75 2.3" size="0.5 0.05 0.2" rgba="0.90 0.88 0.84 1"/>
    <geom name="wall_hall_north_lintel1" type="box" pos="6.5 4.75 2.3" size="0.5 0.05 0.2" rgba="0.90 0.88 0.84 1"/>
    <geom name="wall_hall_north_lintel2" type="box" pos="10 4.75 2.3" size="0.5 0.05 0.2" rgba="0.90 0.88 0.84 1"/>
    <geom name="wall_hall_south_seg0" type="box" pos="0.5 3.45 1.25" size="0.5 0.05 1.25" rgba="0.90 0.88 0.84 1"/>
    <geom name="wall_hall_south_seg1" type="box" pos="4.25 3.45 1.25" size="2.25 0.05 1.25" rgba="0.90 0.88 0.84 1"/>
    <geom name="wall_hall_south_seg2" type="box" pos="8.75 3.45 1.25" size="1.25 0.05 1.25" rgba="0.90 0.88 0.84 1"/>
    <geom name="wall_hall_south_seg3" type="box" pos="11.5 3.45 1.25" size="0.5 0.05 1.25" rgba="0.90 0.88 0.84 1"/>
    <geom name="wall_hall_south_lintel0" type="box" pos="1.5 3.45 2.3" size="0.5 0.05 0.2" rgba="0.90 0.88 0.84 1"/>
    <geom name="wall_hall_south_lintel1" type="box" pos="7 3.45 2.3" size="0.5 0.05 0.2" rgba="0.90 0.88 0.84 1"/>
    <geom name="wall_hall_south_lintel2" type="box" pos="10.5 3.45 2.3" size="0.5 0.05 0.2" rgba="0.90 0.88 0.84 1"/>
    <!-- room partitions north (living | kitchen | bedroom 1) and south (entrance | bathroom | bedroom 2 | study) -->
    <geom name="wall_living_kitchen" type="box" pos="5 6.4 1.25" size="0.05 1.6 1.25" rgba="0.90 0.88 0.84 1"/>
    <geom name="wall_kitchen_bed1" type="box" pos="8.5 6.4 1.25" size="0.05 1.6 1.25" rgba="0.90 0.88 0.84 1"/>
    <geom name="wall_entrance_bath" type="box" pos="3 1.7 1.25" size="0.05 1.7 1.25" rgba="0.90 0.88 0.84 1"/>
    <geom name="wall_bath_bed2" type="box" pos="5.5 1.7 1.25" size="0.05 1.7 1.25" rgba="0.90 0.88 0.84 1"/>
    <geom name="wall_bed2_study" type="box" pos="9 1.7 1.25" size="0.05 1.7 1.25" rgba="0.90 0.88 0.84 1"/>
    <!-- the bathroom's door, closed, 1 cm proud of the hallway wall; the front door in the entrance's west wall -->
    <geom name="door_bathroom" type="box" pos="4.15 3.39 1.025" size="0.45 0.01 1.025" rgba="0.55 0.40 0.28 1"/>
    <geom name="door_front" type="box" pos="0.025 1.5 1.05" size="0.025 0.5 1.05" rgba="0.55 0.40 0.28 1"/>
    <!-- hallway: shoe cabinet, coat rack, radiator, pictures -->
    <geom name="radiator_hall" type="box" pos="4.6 4.66 0.45" size="0.6 0.04 0.3" rgba="0.95 0.95 0.93 1"/>
    <geom name="picture_hall_1" type="box" pos="8.2 4.69 1.6" size="0.4 0.01 0.3" rgba="0.30 0.35 0.45 1"/>
    <geom name="picture_hall_2" type="box" pos="3.95 3.51 1.65" size="0.35 0.01 0.25" rgba="0.45 0.30 0.25 1"/>
    <geom name="console_hall" type="box" pos="8.7 3.675 0.425" size="0.5 0.175 0.425" rgba="0.55 0.40 0.28 1"/>
    <!-- living room: sofa, coffee table, TV unit, bookshelf, armchair, floor lamp -->
    <geom name="sofa_base" type="box" pos="1.4 7.5 0.225" size="1.1 0.45 0.225" rgba="0.35 0.40 0.50 1"/>
    <geom name="sofa_back" type="box" pos="1.4 7.85 0.65" size="1.1 0.1 0.2" rgba="0.35 0.40 0.50 1"/>
    <geom name="sofa_arm_w" type="box" pos="0.4 7.4 0.55" size="0.1 0.35 0.1" rgba="0.35 0.40 0.50 1"/>
    <geom name="sofa_arm_e" type="box" pos="2.4 7.4 0.55" size="0.1 0.35 0.1" rgba="0.35 0.40 0.50 1"/>
    <geom name="coffee_table" type="box" pos="1.4 6.2 0.2" size="0.5 0.3 0.2" rgba="0.55 0.40 0.28 1"/>
    <geom name="tv_unit" type="box" pos="0.25 5.9 0.25" size="0.2 0.9 0.25" rgba="0.55 0.40 0.28 1"/>
    <geom name="tv" type="box" pos="0.125 5.9 1.125" size="0.025 0.5 0.325" rgba="0.10 0.10 0.10 1"/>
    <geom name="bookshelf" type="box" pos="4.775 6.3 1" size="0.175 1.3 1" rgba="0.55 0.40 0.28 1"/>
    <geom name="armchair" type="box" pos="3.9 7.5 0.4" size="0.4 0.4 0.4" rgba="0.35 0.40 0.50 1"/>
    <geom name="floor_lamp" type="cylinder" pos="3.2 7.7 0.8" size="0.15 0.8" rgba="0.80 0.75 0.60 1"/>
    <!-- kitchen: base units and worktop along the north wall, wall units, fridge, table and chairs -->
    <geom name="kitchen_base" type="box" pos="6.75 7.7 0.45" size="1.7 0.3 0.45" rgba="0.95 0.95 0.93 1"/>
    <geom name="kitchen_worktop" type="box" pos="6.75 7.69 0.92" size="1.7 0.31 0.02" rgba="0.25 0.25 0.25 1"/>
    <geom name="kitchen_wall_units" type="box" pos="6.325 7.825 1.85" size="1.275 0.175 0.35" rgba="0.95 0.95 0.93 1"/>
    <geom name="fridge" type="box" pos="8.1 7.04 0.95" size="0.35 0.34 0.95" rgba="0.85 0.85 0.88 1"/>
    <geom name="kitchen_table" type="box" pos="6 5.95 0.74" size="0.4 0.45 0.02" rgba="0.55 0.40 0.28 1"/>
    <geom name="kitchen_chair_0" type="box" pos="5.6 5.3 0.225" size="0.2 0.2 0.225" rgba="0.55 0.40 0.28 1"/>
    <geom name="kitchen_chair_1" type="box" pos="6.4 5.3 0.225" size="0.2 0.2 0.225" rgba="0.55 0.40 0.28 1"/>
    <geom name="kitchen_chair_2" type="box" pos="5.35 5.95 0.225" size="0.2 0.2 0.225" rgba="0.55 0.40 0.28 1"/>
    <geom name="kitchen_chair_3" type="box" pos="6.65 5.95 0.225" size="0.2 0.2 0.225" rgba="0.55 0.40 0.28 1"/>
    <geom name="kitchen_table_leg_0" type="box" pos="5.65 5.55 0.36" size="0.03 0.03 0.36" rgba="0.55 0.40 0.28 1"/>
    <geom name="kitchen_table_leg_1" type="box" pos="6.35 5.55 0.36" size="0.03 0.03 0.36" rgba="0.55 0.40 0.28 1"/>
    <geom name="kitchen_table_leg_2" type="box" pos="5.65 6.35 0.36" size="0.03 0.03 0.36" rgba="0.55 0.40 0.28 1"/>
    <geom name="kitchen_table_leg_3" type="box" pos="6.35 6.35 0.36" size="0.03 0.03 0.36" rgba="0.55 0.40 0.28 1"/>
    <!-- bedroom 1: bed, bedside tables, wardrobe, chest of drawers -->
    <geom name="bed1" type="box" pos="11.25 6.95 0.25" size="0.75 1.05 0.25" rgba="0.35 0.40 0.50 1"/>
    <geom name="bed1_headboard" type="box" pos="11.95 6.95 0.8" size="0.05 1.05 0.3" rgba="0.55 0.40 0.28 1"/>
    <geom name="wardrobe1" type="box" pos="8.85 6.6 1.1" size="0.3 1 1.1" rgba="0.55 0.40 0.28 1"/>
    <geom name="drawers1" type="box" pos="11.4 5.025 0.45" size="0.5 0.225 0.45" rgba="0.55 0.40 0.28 1"/>
    <!-- bathroom behind its closed door: bath and basin (unseen from the hallway) -->
    <geom name="bath" type="box" pos="3.875 0.375 0.275" size="0.825 0.375 0.275" rgba="0.95 0.95 0.93 1"/>
    <!-- bedroom 2: bed, desk, chair, wardrobe -->
    <geom name="bed2" type="box" pos="6.275 1 0.25" size="0.725 1 0.25" rgba="0.35 0.40 0.50 1"/>
    <geom name="desk2" type="box" pos="8.625 1.6 0.375" size="0.325 0.6 0.375" rgba="0.55 0.40 0.28 1"/>
    <geom name="chair2" type="box" pos="8.1 1.6 0.225" size="0.2 0.2 0.225" rgba="0.35 0.40 0.50 1"/>
    <geom name="wardrobe2" type="box" pos="8.275 0.3 1.1" size="0.675 0.3 1.1" rgba="0.55 0.40 0.28 1"/>
    <!-- study: desk along the east wall, shelves, filing cabinet -->
    <geom name="desk_study" type="box" pos="11.65 1.5 0.375" size="0.35 0.9 0.375" rgba="0.55 0.40 0.28 1"/>
    <geom name="shelves_study" type="box" pos="9.225 1.45 1.05" size="0.175 1.15 1.05" rgba="0.55 0.40 0.28 1"/>
    <geom name="filing_cabinet" type="box" pos="11.75 2.75 0.5" size="0.25 0.25 0.5" rgba="0.50 0.52 0.55 1"/>
    <!-- entrance room: coat cupboard, bench -->
    <geom name="coat_cupboard" type="box" pos="2.625 0.7 1.1" size="0.325 0.7 1.1" rgba="0.55 0.40 0.28 1"/>
    <geom name="entrance_bench" type="box" pos="0.25 0.55 0.225" size="0.2 0.35 0.225" rgba="0.55 0.40 0.28 1"/>
  </worldbody>
</mujoco>
