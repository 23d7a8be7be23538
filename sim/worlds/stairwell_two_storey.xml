<mujoco model="stairwell_two_storey">
  <!-- nodlab static world (held-out validation): two storeys of an office building joined by an open stair hall. -->
  <!-- Ground floor (z 0 .. 3.0): a 17 m x 12 m lobby with columns, reception, seating. Upper floor (z 3.3 .. 6.3): -->
  <!-- an open-plan office with desk clusters, a meeting room and a kitchenette. Stair hall x 17 .. 23, y 0 .. 8, -->
  <!-- open through both storeys (a 3.8 m x 5.6 m void beside a dog-leg stair), entered by a 1.2 m door on each floor. -->
  <!-- Static geometry only; the vehicle is added by the simulator. -->
  <compiler angle="radian"/>

  <worldbody>
    <light name="light_key" directional="true" castshadow="false" pos="0 0 20" dir="0.3 0.2 -1" diffuse="0.7 0.7 0.7" specular="0.1 0.1 0.1"/>
    <light name="light_fill" directional="true" castshadow="false" pos="0 0 20" dir="-0.4 -0.3 -1" diffuse="0.3 0.3 0.3" specular="0.1 0.1 0.1"/>
    <!-- ground floor (top face z = 0); upper floor slab z 3.0 .. 3.3 over x 0 .. 17 and the upper landing; roof slab z 6.3 .. 6.5 -->
    <geom name="floor" type="plane" pos="11.5 6 0" size="13 8 0.1" rgba="0.62 0.60 0.56 1"/>
    <geom name="slab_upper_main" type="box" pos="8.4 6 3.15" size="8.6 6.2 0.15" rgba="0.70 0.70 0.68 1"/>
    <geom name="slab_upper_core" type="box" pos="20.1 10.1 3.15" size="3.1 2.1 0.15" rgba="0.70 0.70 0.68 1"/>
    <geom name="slab_upper_landing" type="box" pos="17.5 4 3.15" size="0.5 4 0.15" rgba="0.70 0.70 0.68 1"/>
    <geom name="slab_roof" type="box" pos="11.5 6 6.4" size="11.7 6.2 0.1" rgba="0.70 0.70 0.68 1"/>
    <!-- outer walls 0.2 m, inner faces x = 0, 23 and y = 0, 12, the full height of both storeys -->
    <geom name="wall_outer_south" type="box" pos="11.5 -0.1 3.15" size="11.7 0.1 3.15" rgba="0.88 0.86 0.82 1"/>
    <geom name="wall_outer_north" type="box" pos="11.5 12.1 3.15" size="11.7 0.1 3.15" rgba="0.88 0.86 0.82 1"/>
    <geom name="wall_outer_west" type="box" pos="-0.1 6 3.15" size="0.1 6 3.15" rgba="0.88 0.86 0.82 1"/>
    <geom name="wall_outer_east" type="box" pos="23.1 6 3.15" size="0.1 6 3.15" rgba="0.88 0.86 0.82 1"/>
    <!-- stair hall's west wall x 16.9 .. 17.0 on both storeys, a 1.2 m x 2.2 m door in each at y = 4; north wall y 8.0 .. 8.1 (service core behind) -->
    <geom name="wall_stair_west_ground_seg0" type="box" pos="16.95 1.7 1.5" size="0.05 1.7 1.5" rgba="0.88 0.86 0.82 1"/>
    <geom name="wall_stair_west_ground_lintel1" type="box" pos="16.95 4 2.6" size="0.05 0.6 0.4" rgba="0.88 0.86 0.82 1"/>
    <geom name="wall_stair_west_ground_seg2" type="box" pos="16.95 8.3 1.5" size="0.05 3.7 1.5" rgba="0.88 0.86 0.82 1"/>
    <geom name="wall_stair_west_upper_seg0" type="box" pos="16.95 1.7 4.8" size="0.05 1.7 1.5" rgba="0.88 0.86 0.82 1"/>
    <geom name="wall_stair_west_upper_lintel1" type="box" pos="16.95 4 5.9" size="0.05 0.6 0.4" rgba="0.88 0.86 0.82 1"/>
    <geom name="wall_stair_west_upper_seg2" type="box" pos="16.95 8.3 4.8" size="0.05 3.7 1.5" rgba="0.88 0.86 0.82 1"/>
    <geom name="wall_core_south" type="box" pos="20 8.05 3.15" size="3 0.05 3.15" rgba="0.88 0.86 0.82 1"/>
    <!-- dog-leg stair: flight 1 along the north wall rising east to a landing at 1.65 m along the east wall, flight 2 along the south wall rising west to the upper landing -->
    <geom name="stair1_step1" type="box" pos="20.5625 7.4 0.0825" size="1.2375 0.6 0.0825" rgba="0.70 0.70 0.68 1"/>
    <geom name="stair1_step2" type="box" pos="20.7 7.4 0.165" size="1.1 0.6 0.165" rgba="0.70 0.70 0.68 1"/>
    <geom name="stair1_step3" type="box" pos="20.8375 7.4 0.2475" size="0.9625 0.6 0.2475" rgba="0.70 0.70 0.68 1"/>
    <geom name="stair1_step4" type="box" pos="20.975 7.4 0.33" size="0.825 0.6 0.33" rgba="0.70 0.70 0.68 1"/>
    <geom name="stair1_step5" type="box" pos="21.1125 7.4 0.4125" size="0.6875 0.6 0.4125" rgba="0.70 0.70 0.68 1"/>
    <geom name="stair1_step6" type="box" pos="21.25 7.4 0.495" size="0.55 0.6 0.495" rgba="0.70 0.70 0.68 1"/>
    <geom name="stair1_step7" type="box" pos="21.3875 7.4 0.5775" size="0.4125 0.6 0.5775" rgba="0.70 0.70 0.68 1"/>
    <geom name="stair1_step8" type="box" pos="21.525 7.4 0.66" size="0.275 0.6 0.66" rgba="0.70 0.70 0.68 1"/>
    <geom name="stair1_step9" type="box" pos="21.6625 7.4 0.7425" size="0.1375 0.6 0.7425" rgba="0.70 0.70 0.68 1"/>
    <geom name="stair_mid_landing" type="box" pos="22.4 4 1.575" size="0.6 4 0.075" rgba="0.70 0.70 0.68 1"/>
    <geom name="stair_mid_landing_wall_under" type="box" pos="21.85 4 0.75" size="0.05 2.8 0.75" rgba="0.88 0.86 0.82 1"/>
    <geom name="stair2_step11" type="box" pos="21.6625 0.6 1.64" size="0.1375 0.6 0.175" rgba="0.70 0.70 0.68 1"/>
    <geom name="stair2_step12" type="box" pos="21.3875 0.6 1.805" size="0.1375 0.6 0.175" rgba="0.70 0.70 0.68 1"/>
    <geom name="stair2_step13" type="box" pos="21.1125 0.6 1.97" size="0.1375 0.6 0.175" rgba="0.70 0.70 0.68 1"/>
    <geom name="stair2_step14" type="box" pos="20.8375 0.6 2.135" size="0.1375 0.6 0.175" rgba="0.70 0.70 0.68 1"/>
    <geom name="stair2_step15" type="box" pos="20.5625 0.6 2.3" size="0.1375 0.6 0.175" rgba="0.70 0.70 0.68 1"/>
    <geom name="stair2_step16" type="box" pos="20.2875 0.6 2.465" size="0.1375 0.6 0.175" rgba="0.70 0.70 0.68 1"/>
    <geom name="stair2_step17" type="box" pos="20.0125 0.6 2.63" size="0.1375 0.6 0.175" rgba="0.70 0.70 0.68 1"/>
    <geom name="stair2_step18" type="box" pos="19.7375 0.6 2.795" size="0.1375 0.6 0.175" rgba="0.70 0.70 0.68 1"/>
    <geom name="stair2_step19" type="box" pos="19.4625 0.6 2.96" size="0.1375 0.6 0.175" rgba="0.70 0.70 0.68 1"/>
    <geom name="stair_top_landing_south" type="box" pos="18.6625 0.6 3.15" size="0.6625 0.6 0.15" rgba="0.70 0.70 0.68 1"/>
    <!-- balustrades 1.0 m high: posts and a top rail along each flight's open side and along the landings' edges -->
    <geom name="baluster1_0" type="cylinder" pos="18.95 6.8 0.5325" size="0.025 0.5325" rgba="0.55 0.57 0.60 1"/>
    <geom name="baluster2_0" type="cylinder" pos="19.1 1.2 3.62" size="0.025 0.55" rgba="0.55 0.57 0.60 1"/>
    <geom name="baluster1_1" type="cylinder" pos="19.5 6.8 0.6975" size="0.025 0.6975" rgba="0.55 0.57 0.60 1"/>
    <geom name="baluster2_1" type="cylinder" pos="19.6 1.2 3.32" size="0.025 0.55" rgba="0.55 0.57 0.60 1"/>
    <geom name="baluster1_2" type="cylinder" pos="20.05 6.8 0.8625" size="0.025 0.8625" rgba="0.55 0.57 0.60 1"/>
    <geom name="baluster2_2" type="cylinder" pos="20.1 1.2 3.02" size="0.025 0.55" rgba="0.55 0.57 0.60 1"/>
    <geom name="baluster1_3" type="cylinder" pos="20.6 6.8 1.0275" size="0.025 1.0275" rgba="0.55 0.57 0.60 1"/>
    <geom name="baluster2_3" type="cylinder" pos="20.6 1.2 2.72" size="0.025 0.55" rgba="0.55 0.57 0.60 1"/>
    <geom name="baluster1_4" type="cylinder" pos="21.15 6.8 1.1925" size="0.025 1.1925" rgba="0.55 0.57 0.60 1"/>
    <geom name="baluster2_4" type="cylinder" pos="21.1 1.2 2.42" size="0.025 0.55" rgba="0.55 0.57 0.60 1"/>
    <geom name="baluster1_5" type="cylinder" pos="21.7 6.8 1.3575" size="0.025 1.3575" rgba="0.55 0.57 0.60 1"/>
    <geom name="baluster2_5" type="cylinder" pos="21.6 1.2 2.12" size="0.025 0.55" rgba="0.55 0.57 0.60 1"/>
    <geom name="baluster_upper_0" type="cylinder" pos="17.95 1.6 3.8" size="0.025 0.5" rgba="0.55 0.57 0.60 1"/>
    <geom name="baluster_mid_0" type="cylinder" pos="21.85 1.6 2.15" size="0.025 0.5" rgba="0.55 0.57 0.60 1"/>
    <geom name="baluster_upper_1" type="cylinder" pos="17.95 2.6 3.8" size="0.025 0.5" rgba="0.55 0.57 0.60 1"/>
    <geom name="baluster_mid_1" type="cylinder" pos="21.85 2.6 2.15" size="0.025 0.5" rgba="0.55 0.57 0.60 1"/>
    <geom name="baluster_upper_2" type="cylinder" pos="17.95 3.6 3.8" size="0.025 0.5" rgba="0.55 0.57 0.60 1"/>
    <geom name="baluster_mid_2" type="cylinder" pos="21.85 3.6 2.15" size="0.025 0.5" rgba="0.55 0.57 0.60 1"/>
    <geom name="baluster_upper_3" type="cylinder" pos="17.95 4.4 3.8" size="0.025 0.5" rgba="0.55 0.57 0.60 1"/>
    <geom name="baluster_mid_3" type="cylinder" pos="21.85 4.4 2.15" size="0.025 0.5" rgba="0.55 0.57 0.60 1"/>
    <geom name="baluster_upper_4" type="cylinder" pos="17.95 5.4 3.8" size="0.025 0.5" rgba="0.55 0.57 0.60 1"/>
    <geom name="baluster_mid_4" type="cylinder" pos="21.85 5.4 2.15" size="0.025 0.5" rgba="0.55 0.57 0.60 1"/>
    <geom name="baluster_upper_5" type="cylinder" pos="17.95 6.4 3.8" size="0.025 0.5" rgba="0.55 0.57 0.60 1"/>
    <geom name="baluster_mid_5" type="cylinder" pos="21.85 6.4 2.15" size="0.025 0.5" rgba="0.55 0.57 0.60 1"/>
    <geom name="rail_upper" type="box" pos="17.955 4 4.275" size="0.025 2.8 0.025" rgba="0.55 0.57 0.60 1"/>
    <geom name="rail_mid" type="box" pos="21.85 4 2.625" size="0.03 2.8 0.025" rgba="0.55 0.57 0.60 1"/>
    <!-- stair hall fittings: fire hose cabinet, signs, a radiator, a noticeboard -->
    <geom name="fire_cabinet" type="box" pos="22.9 3.4 0.7" size="0.1 0.4 0.4" rgba="0.70 0.15 0.12 1"/>
    <geom name="radiator_stair" type="box" pos="17.04 6 0.45" size="0.04 0.5 0.3" rgba="0.95 0.95 0.93 1"/>
    <geom name="sign_upper_exit" type="box" pos="17.015 5.6 5.75" size="0.015 0.4 0.15" rgba="0.15 0.55 0.25 1"/>
    <geom name="noticeboard_mid" type="box" pos="22.975 5.25 3.05" size="0.025 0.75 0.45" rgba="0.60 0.50 0.35 1"/>
    <!-- ground floor lobby x 0 .. 17: two columns, reception desk, seating, plants, a glass-less display case, cloakroom partition -->
    <geom name="column_ground_0" type="box" pos="7 6 1.5" size="0.2 0.2 1.5" rgba="0.70 0.70 0.68 1"/>
    <geom name="column_ground_1" type="box" pos="11 6 1.5" size="0.2 0.2 1.5" rgba="0.70 0.70 0.68 1"/>
    <geom name="reception_desk" type="box" pos="9 7.25 0.55" size="1.2 0.35 0.55" rgba="0.55 0.40 0.28 1"/>
    <geom name="reception_back" type="box" pos="9 8 0.9" size="0.8 0.1 0.9" rgba="0.55 0.40 0.28 1"/>
    <geom name="sofa_lobby_1" type="box" pos="0.475 4.5 0.4" size="0.425 1 0.4" rgba="0.35 0.40 0.50 1"/>
    <geom name="sofa_lobby_2" type="box" pos="0.475 8 0.4" size="0.425 1 0.4" rgba="0.35 0.40 0.50 1"/>
    <geom name="table_lobby" type="box" pos="1.5 5.2 0.225" size="0.3 0.4 0.225" rgba="0.55 0.40 0.28 1"/>
    <geom name="plant_ground_0" type="cylinder" pos="0.5 0.5 0.65" size="0.3 0.65" rgba="0.25 0.45 0.25 1"/>
    <geom name="plant_ground_1" type="cylinder" pos="16.4 0.6 0.65" size="0.3 0.65" rgba="0.25 0.45 0.25 1"/>
    <geom name="plant_ground_2" type="cylinder" pos="16.4 11.4 0.65" size="0.3 0.65" rgba="0.25 0.45 0.25 1"/>
    <geom name="plant_ground_3" type="cylinder" pos="0.5 11.5 0.65" size="0.3 0.65" rgba="0.25 0.45 0.25 1"/>
    <geom name="display_case" type="box" pos="12.5 8 0.6" size="0.5 0.5 0.6" rgba="0.60 0.65 0.70 1"/>
    <geom name="cloakroom_partition" type="box" pos="5.25 11.05 1.1" size="1.25 0.05 1.1" rgba="0.88 0.86 0.82 1"/>
    <geom name="cloakroom_rail" type="box" pos="5.25 11.325 1.725" size="1.15 0.025 0.025" rgba="0.55 0.57 0.60 1"/>
    <geom name="noticeboard_ground" type="box" pos="5.75 0.015 1.6" size="0.75 0.015 0.4" rgba="0.60 0.50 0.35 1"/>
    <geom name="vending_machine" type="box" pos="16.4 9.4 0.9" size="0.5 0.4 0.9" rgba="0.20 0.25 0.55 1"/>
    <geom name="bench_ground" type="box" pos="10 11.725 0.225" size="1 0.225 0.225" rgba="0.55 0.40 0.28 1"/>
    <!-- upper floor x 0 .. 17, floor z = 3.3: open-plan office with desk clusters, a meeting room, shelving and a kitchenette -->
    <geom name="meeting_wall_south" type="box" pos="8 4.85 4.8" size="2 0.05 1.5" rgba="0.88 0.86 0.82 1"/>
    <geom name="meeting_wall_north" type="box" pos="8 7.15 4.8" size="2 0.05 1.5" rgba="0.88 0.86 0.82 1"/>
    <geom name="meeting_wall_west" type="box" pos="6.05 6 4.8" size="0.05 1.1 1.5" rgba="0.88 0.86 0.82 1"/>
    <geom name="meeting_wall_east_seg0" type="box" pos="9.95 5.2 4.8" size="0.05 0.3 1.5" rgba="0.88 0.86 0.82 1"/>
    <geom name="meeting_wall_east_lintel1" type="box" pos="9.95 6 5.85" size="0.05 0.5 0.45" rgba="0.88 0.86 0.82 1"/>
    <geom name="meeting_wall_east_seg2" type="box" pos="9.95 6.8 4.8" size="0.05 0.3 1.5" rgba="0.88 0.86 0.82 1"/>
    <geom name="meeting_table" type="box" pos="8 6 4.04" size="1 0.5 0.02" rgba="0.55 0.40 0.28 1"/>
    <geom name="desks_0" type="box" pos="8.5 3.1 4.035" size="3.5 0.6 0.015" rgba="0.85 0.85 0.82 1"/>
    <geom name="desk_screen_0" type="box" pos="8.5 3.1 4.3" size="3.5 0.02 0.25" rgba="0.35 0.40 0.50 1"/>
    <geom name="desk_pedestal_0_0" type="box" pos="5.4 2.825 3.65" size="0.2 0.275 0.35" rgba="0.55 0.57 0.60 1"/>
    <geom name="desk_pedestal_0_1" type="box" pos="7.2 2.825 3.65" size="0.2 0.275 0.35" rgba="0.55 0.57 0.60 1"/>
    <geom name="desk_pedestal_0_2" type="box" pos="9 2.825 3.65" size="0.2 0.275 0.35" rgba="0.55 0.57 0.60 1"/>
    <geom name="desk_pedestal_0_3" type="box" pos="10.8 2.825 3.65" size="0.2 0.275 0.35" rgba="0.55 0.57 0.60 1"/>
    <geom name="desks_1" type="box" pos="8.5 8.9 4.035" size="3.5 0.6 0.015" rgba="0.85 0.85 0.82 1"/>
    <geom name="desk_screen_1" type="box" pos="8.5 8.9 4.3" size="3.5 0.02 0.25" rgba="0.35 0.40 0.50 1"/>
    <geom name="desk_pedestal_1_0" type="box" pos="5.4 8.625 3.65" size="0.2 0.275 0.35" rgba="0.55 0.57 0.60 1"/>
    <geom name="desk_pedestal_1_1" type="box" pos="7.2 8.625 3.65" size="0.2 0.275 0.35" rgba="0.55 0.57 0.60 1"/>
    <geom name="desk_pedestal_1_2" type="box" pos="9 8.625 3.65" size="0.2 0.275 0.35" rgba="0.55 0.57 0.60 1"/>
    <geom name="desk_pedestal_1_3" type="box" pos="10.8 8.625 3.65" size="0.2 0.275 0.35" rgba="0.55 0.57 0.60 1"/>
    <geom name="shelving_west" type="box" pos="0.2 6 4.3" size="0.2 2.5 1" rgba="0.55 0.40 0.28 1"/>
    <geom name="kitchen_units" type="box" pos="14 11.7 3.75" size="1.5 0.3 0.45" rgba="0.95 0.95 0.93 1"/>
    <geom name="kitchen_wall_units" type="box" pos="14 11.825 5.15" size="1.5 0.175 0.35" rgba="0.95 0.95 0.93 1"/>
    <geom name="fridge_upper" type="box" pos="15.95 11.65 4.25" size="0.35 0.35 0.95" rgba="0.85 0.85 0.88 1"/>
    <geom name="printer" type="box" pos="16.3 1.35 3.85" size="0.5 0.35 0.55" rgba="0.35 0.35 0.38 1"/>
    <geom name="cabinets_south" type="box" pos="10.5 0.25 3.95" size="1.5 0.25 0.65" rgba="0.55 0.57 0.60 1"/>
    <geom name="plant_upper_0" type="cylinder" pos="0.5 0.5 3.95" size="0.3 0.65" rgba="0.25 0.45 0.25 1"/>
    <geom name="plant_upper_1" type="cylinder" pos="0.5 11.5 3.95" size="0.3 0.65" rgba="0.25 0.45 0.25 1"/>
    <geom name="plant_upper_2" type="cylinder" pos="16.4 6 3.95" size="0.3 0.65" rgba="0.25 0.45 0.25 1"/>
    <geom name="column_upper_0" type="box" pos="7 0.6 4.8" size="0.2 0.2 1.5" rgba="0.70 0.70 0.68 1"/>
    <geom name="column_upper_1" type="box" pos="11 11.4 4.8" size="0.2 0.2 1.5" rgba="0.70 0.70 0.68 1"/>
  </worldbody>
</mujoco>
