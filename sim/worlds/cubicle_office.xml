<mujoco model="cubicle_office">
  <!-- nodlab static world (held-out validation): an open-plan office, 24 m x 16 m under a 2.8 m suspended ceiling. -->
  <!-- Seven pods of four desks whose partitions are 4 cm thick and 1.1-1.6 m tall (both faces seen, often within -->
  <!-- one map voxel), a lift and stair core, four columns, a window wall with mullions, cabinets and a kitchenette. -->
  <!-- A main aisle y 7 .. 9, perimeter aisles 1.8 m wide, a cross aisle x 11 .. 13 south of it. Static geometry only. -->
  <compiler angle="radian"/>

  <worldbody>
    <light name="light_key" directional="true" castshadow="false" pos="0 0 20" dir="0.3 0.2 -1" diffuse="0.7 0.7 0.7" specular="0.1 0.1 0.1"/>
    <light name="light_fill" directional="true" castshadow="false" pos="0 0 20" dir="-0.4 -0.3 -1" diffuse="0.3 0.3 0.3" specular="0.1 0.1 0.1"/>
    <!-- floor (top face z = 0), suspended ceiling z 2.8 .. 2.85; walls 0.25 m, inner faces x = 0, 24 and y = 0, 16 -->
    <geom name="floor" type="plane" pos="12 8 0" size="14 10 0.1" rgba="0.45 0.45 0.50 1"/>
    <geom name="ceiling" type="box" pos="12 8 2.825" size="12.25 8.25 0.025" rgba="0.92 0.92 0.90 1"/>
    <geom name="wall_south" type="box" pos="12 -0.125 1.4" size="12.25 0.125 1.4" rgba="0.85 0.85 0.82 1"/>
    <geom name="wall_north" type="box" pos="12 16.125 1.4" size="12.25 0.125 1.4" rgba="0.85 0.85 0.82 1"/>
    <geom name="wall_west" type="box" pos="-0.125 8 1.4" size="0.125 8 1.4" rgba="0.85 0.85 0.82 1"/>
    <geom name="wall_east" type="box" pos="24.125 8 1.4" size="0.125 8 1.4" rgba="0.85 0.85 0.82 1"/>
    <!-- window wall (south): sills and mullions every 1.5 m; ceiling lights in rows -->
    <geom name="sill_south" type="box" pos="12 0.1 0.875" size="12 0.1 0.025" rgba="0.8 0.8 0.8 1"/>
    <geom name="mullion_0" type="box" pos="1.5 0.05 1.85" size="0.04 0.05 0.95" rgba="0.4 0.4 0.42 1"/>
    <geom name="mullion_1" type="box" pos="3 0.05 1.85" size="0.04 0.05 0.95" rgba="0.4 0.4 0.42 1"/>
    <geom name="mullion_2" type="box" pos="4.5 0.05 1.85" size="0.04 0.05 0.95" rgba="0.4 0.4 0.42 1"/>
    <geom name="mullion_3" type="box" pos="6 0.05 1.85" size="0.04 0.05 0.95" rgba="0.4 0.4 0.42 1"/>
    <geom name="mullion_4" type="box" pos="7.5 0.05 1.85" size="0.04 0.05 0.95" rgba="0.4 0.4 0.42 1"/>
    <geom name="mullion_5" type="box" pos="9 0.05 1.85" size="0.04 0.05 0.95" rgba="0.4 0.4 0.42 1"/>
    <geom name="mullion_6" type="box" pos="10.5 0.05 1.85" size="0.04 0.05 0.95" rgba="0.4 0.4 0.42 1"/>
    <geom name="mullion_7" type="box" pos="12 0.05 1.85" size="0.04 0.05 0.95" rgba="0.4 0.4 0.42 1"/>
    <geom name="mullion_8" type="box" pos="13.5 0.05 1.85" size="0.04 0.05 0.95" rgba="0.4 0.4 0.42 1"/>
    <geom name="mullion_9" type="box" pos="15 0.05 1.85" size="0.04 0.05 0.95" rgba="0.4 0.4 0.42 1"/>
    <geom name="mullion_10" type="box" pos="16.5 0.05 1.85" size="0.04 0.05 0.95" rgba="0.4 0.4 0.42 1"/>
    <geom name="mullion_11" type="box" pos="18 0.05 1.85" size="0.04 0.05 0.95" rgba="0.4 0.4 0.42 1"/>
    <geom name="mullion_12" type="box" pos="19.5 0.05 1.85" size="0.04 0.05 0.95" rgba="0.4 0.4 0.42 1"/>
    <geom name="mullion_13" type="box" pos="21 0.05 1.85" size="0.04 0.05 0.95" rgba="0.4 0.4 0.42 1"/>
    <geom name="mullion_14" type="box" pos="22.5 0.05 1.85" size="0.04 0.05 0.95" rgba="0.4 0.4 0.42 1"/>
    <geom name="light_0" type="box" pos="3 4 2.77" size="0.6 0.15 0.03" rgba="1 1 0.95 1"/>
    <geom name="light_1" type="box" pos="3 8 2.77" size="0.6 0.15 0.03" rgba="1 1 0.95 1"/>
    <geom name="light_2" type="box" pos="3 12 2.77" size="0.6 0.15 0.03" rgba="1 1 0.95 1"/>
    <geom name="light_3" type="box" pos="9 4 2.77" size="0.6 0.15 0.03" rgba="1 1 0.95 1"/>
    <geom name="light_4" type="box" pos="9 8 2.77" size="0.6 0.15 0.03" rgba="1 1 0.95 1"/>
    <geom name="light_5" type="box" pos="9 12 2.77" size="0.6 0.15 0.03" rgba="1 1 0.95 1"/>
    <geom name="light_6" type="box" pos="15 4 2.77" size="0.6 0.15 0.03" rgba="1 1 0.95 1"/>
    <geom name="light_7" type="box" pos="15 8 2.77" size="0.6 0.15 0.03" rgba="1 1 0.95 1"/>
    <geom name="light_8" type="box" pos="15 12 2.77" size="0.6 0.15 0.03" rgba="1 1 0.95 1"/>
    <geom name="light_9" type="box" pos="21 4 2.77" size="0.6 0.15 0.03" rgba="1 1 0.95 1"/>
    <geom name="light_10" type="box" pos="21 8 2.77" size="0.6 0.15 0.03" rgba="1 1 0.95 1"/>
    <geom name="light_11" type="box" pos="21 12 2.77" size="0.6 0.15 0.03" rgba="1 1 0.95 1"/>
    <!-- core: lifts, stairs and toilets, x 9.5 .. 14.5, y 10 .. 16, with lift doors recessed on its south face -->
    <geom name="core" type="box" pos="12 13 1.4" size="2.5 3 1.4" rgba="0.80 0.78 0.74 1"/>
    <geom name="lift_recess_0" type="box" pos="10.9 9.925 1.05" size="0.6 0.075 1.05" rgba="0.6 0.6 0.62 1"/>
    <geom name="lift_recess_1" type="box" pos="13.1 9.925 1.05" size="0.6 0.075 1.05" rgba="0.6 0.6 0.62 1"/>
    <!-- columns 0.5 m square either side of the main aisle (y 7 .. 9) -->
    <geom name="column_0" type="box" pos="6.5 6.75 1.4" size="0.25 0.25 1.4" rgba="0.82 0.82 0.80 1"/>
    <geom name="column_1" type="box" pos="17.5 6.75 1.4" size="0.25 0.25 1.4" rgba="0.82 0.82 0.80 1"/>
    <geom name="column_2" type="box" pos="6.5 9.25 1.4" size="0.25 0.25 1.4" rgba="0.82 0.82 0.80 1"/>
    <geom name="column_3" type="box" pos="17.5 9.25 1.4" size="0.25 0.25 1.4" rgba="0.82 0.82 0.80 1"/>
    <!-- pod pod_s0: four desks round a 1.4 m spine and a 1.2 m cross partition, 4 cm thick -->
    <geom name="pod_s0_spine" type="box" pos="3.5 3.9 0.7" size="1.5 0.02 0.7" rgba="0.45 0.50 0.60 1"/>
    <geom name="pod_s0_cross" type="box" pos="3.5 3.9 0.6" size="0.02 1.3 0.6" rgba="0.45 0.50 0.60 1"/>
    <geom name="pod_s0_desk_0" type="box" pos="2.75 3.505 0.725" size="0.65 0.375 0.015" rgba="0.72 0.62 0.48 1"/>
    <geom name="pod_s0_pedestal_0" type="box" pos="3.15 3.48 0.3" size="0.2 0.3 0.3" rgba="0.5 0.5 0.5 1"/>
    <geom name="pod_s0_monitor_0" type="box" pos="2.725 3.7 1.125" size="0.275 0.02 0.175" rgba="0.1 0.1 0.1 1"/>
    <geom name="pod_s0_chair_0" type="box" pos="2.7 2.93 0.45" size="0.25 0.15 0.03" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s0_chairback_0" type="box" pos="2.7 2.755 0.715" size="0.25 0.025 0.235" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s0_desk_1" type="box" pos="4.25 3.505 0.725" size="0.65 0.375 0.015" rgba="0.72 0.62 0.48 1"/>
    <geom name="pod_s0_pedestal_1" type="box" pos="4.65 3.48 0.3" size="0.2 0.3 0.3" rgba="0.5 0.5 0.5 1"/>
    <geom name="pod_s0_monitor_1" type="box" pos="4.225 3.7 1.125" size="0.275 0.02 0.175" rgba="0.1 0.1 0.1 1"/>
    <geom name="pod_s0_chair_1" type="box" pos="4.2 2.93 0.45" size="0.25 0.15 0.03" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s0_chairback_1" type="box" pos="4.2 2.755 0.715" size="0.25 0.025 0.235" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s0_desk_2" type="box" pos="2.75 4.295 0.725" size="0.65 0.375 0.015" rgba="0.72 0.62 0.48 1"/>
    <geom name="pod_s0_pedestal_2" type="box" pos="3.15 4.27 0.3" size="0.2 0.3 0.3" rgba="0.5 0.5 0.5 1"/>
    <geom name="pod_s0_monitor_2" type="box" pos="2.725 4.1 1.125" size="0.275 0.02 0.175" rgba="0.1 0.1 0.1 1"/>
    <geom name="pod_s0_chair_2" type="box" pos="2.7 4.87 0.45" size="0.25 0.15 0.03" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s0_chairback_2" type="box" pos="2.7 5.045 0.715" size="0.25 0.025 0.235" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s0_desk_3" type="box" pos="4.25 4.295 0.725" size="0.65 0.375 0.015" rgba="0.72 0.62 0.48 1"/>
    <geom name="pod_s0_pedestal_3" type="box" pos="4.65 4.27 0.3" size="0.2 0.3 0.3" rgba="0.5 0.5 0.5 1"/>
    <geom name="pod_s0_monitor_3" type="box" pos="4.225 4.1 1.125" size="0.275 0.02 0.175" rgba="0.1 0.1 0.1 1"/>
    <geom name="pod_s0_chair_3" type="box" pos="4.2 4.87 0.45" size="0.25 0.15 0.03" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s0_chairback_3" type="box" pos="4.2 5.045 0.715" size="0.25 0.025 0.235" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s0_end_w" type="box" pos="2.02 3.9 0.6" size="0.02 0.9 0.6" rgba="0.45 0.50 0.60 1"/>
    <geom name="pod_s0_end_e" type="box" pos="4.98 3.9 0.6" size="0.02 0.9 0.6" rgba="0.45 0.50 0.60 1"/>
    <!-- pod pod_s1: four desks round a 1.6 m spine and a 1.2 m cross partition, 4 cm thick -->
    <geom name="pod_s1_spine" type="box" pos="6.9 3.9 0.8" size="1.5 0.02 0.8" rgba="0.45 0.50 0.60 1"/>
    <geom name="pod_s1_cross" type="box" pos="6.9 3.9 0.6" size="0.02 1.3 0.6" rgba="0.45 0.50 0.60 1"/>
    <geom name="pod_s1_desk_0" type="box" pos="6.15 3.505 0.725" size="0.65 0.375 0.015" rgba="0.72 0.62 0.48 1"/>
    <geom name="pod_s1_pedestal_0" type="box" pos="6.55 3.48 0.3" size="0.2 0.3 0.3" rgba="0.5 0.5 0.5 1"/>
    <geom name="pod_s1_monitor_0" type="box" pos="6.125 3.7 1.125" size="0.275 0.02 0.175" rgba="0.1 0.1 0.1 1"/>
    <geom name="pod_s1_chair_0" type="box" pos="6.1 2.93 0.45" size="0.25 0.15 0.03" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s1_chairback_0" type="box" pos="6.1 2.755 0.715" size="0.25 0.025 0.235" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s1_desk_1" type="box" pos="7.65 3.505 0.725" size="0.65 0.375 0.015" rgba="0.72 0.62 0.48 1"/>
    <geom name="pod_s1_pedestal_1" type="box" pos="8.05 3.48 0.3" size="0.2 0.3 0.3" rgba="0.5 0.5 0.5 1"/>
    <geom name="pod_s1_monitor_1" type="box" pos="7.625 3.7 1.125" size="0.275 0.02 0.175" rgba="0.1 0.1 0.1 1"/>
    <geom name="pod_s1_chair_1" type="box" pos="7.6 2.93 0.45" size="0.25 0.15 0.03" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s1_chairback_1" type="box" pos="7.6 2.755 0.715" size="0.25 0.025 0.235" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s1_desk_2" type="box" pos="6.15 4.295 0.725" size="0.65 0.375 0.015" rgba="0.72 0.62 0.48 1"/>
    <geom name="pod_s1_pedestal_2" type="box" pos="6.55 4.27 0.3" size="0.2 0.3 0.3" rgba="0.5 0.5 0.5 1"/>
    <geom name="pod_s1_monitor_2" type="box" pos="6.125 4.1 1.125" size="0.275 0.02 0.175" rgba="0.1 0.1 0.1 1"/>
    <geom name="pod_s1_chair_2" type="box" pos="6.1 4.87 0.45" size="0.25 0.15 0.03" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s1_chairback_2" type="box" pos="6.1 5.045 0.715" size="0.25 0.025 0.235" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s1_desk_3" type="box" pos="7.65 4.295 0.725" size="0.65 0.375 0.015" rgba="0.72 0.62 0.48 1"/>
    <geom name="pod_s1_pedestal_3" type="box" pos="8.05 4.27 0.3" size="0.2 0.3 0.3" rgba="0.5 0.5 0.5 1"/>
    <geom name="pod_s1_monitor_3" type="box" pos="7.625 4.1 1.125" size="0.275 0.02 0.175" rgba="0.1 0.1 0.1 1"/>
    <geom name="pod_s1_chair_3" type="box" pos="7.6 4.87 0.45" size="0.25 0.15 0.03" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s1_chairback_3" type="box" pos="7.6 5.045 0.715" size="0.25 0.025 0.235" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s1_end_w" type="box" pos="5.42 3.9 0.6" size="0.02 0.9 0.6" rgba="0.45 0.50 0.60 1"/>
    <geom name="pod_s1_end_e" type="box" pos="8.38 3.9 0.6" size="0.02 0.9 0.6" rgba="0.45 0.50 0.60 1"/>
    <!-- pod pod_s2: four desks round a 1.4 m spine and a 1.1 m cross partition, 4 cm thick -->
    <geom name="pod_s2_spine" type="box" pos="14.9 3.9 0.7" size="1.5 0.02 0.7" rgba="0.45 0.50 0.60 1"/>
    <geom name="pod_s2_cross" type="box" pos="14.9 3.9 0.55" size="0.02 1.3 0.55" rgba="0.45 0.50 0.60 1"/>
    <geom name="pod_s2_desk_0" type="box" pos="14.15 3.505 0.725" size="0.65 0.375 0.015" rgba="0.72 0.62 0.48 1"/>
    <geom name="pod_s2_pedestal_0" type="box" pos="14.55 3.48 0.3" size="0.2 0.3 0.3" rgba="0.5 0.5 0.5 1"/>
    <geom name="pod_s2_monitor_0" type="box" pos="14.125 3.7 1.125" size="0.275 0.02 0.175" rgba="0.1 0.1 0.1 1"/>
    <geom name="pod_s2_chair_0" type="box" pos="14.1 2.93 0.45" size="0.25 0.15 0.03" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s2_chairback_0" type="box" pos="14.1 2.755 0.715" size="0.25 0.025 0.235" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s2_desk_1" type="box" pos="15.65 3.505 0.725" size="0.65 0.375 0.015" rgba="0.72 0.62 0.48 1"/>
    <geom name="pod_s2_pedestal_1" type="box" pos="16.05 3.48 0.3" size="0.2 0.3 0.3" rgba="0.5 0.5 0.5 1"/>
    <geom name="pod_s2_monitor_1" type="box" pos="15.625 3.7 1.125" size="0.275 0.02 0.175" rgba="0.1 0.1 0.1 1"/>
    <geom name="pod_s2_chair_1" type="box" pos="15.6 2.93 0.45" size="0.25 0.15 0.03" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s2_chairback_1" type="box" pos="15.6 2.755 0.715" size="0.25 0.025 0.235" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s2_desk_2" type="box" pos="14.15 4.295 0.725" size="0.65 0.375 0.015" rgba="0.72 0.62 0.48 1"/>
    <geom name="pod_s2_pedestal_2" type="box" pos="14.55 4.27 0.3" size="0.2 0.3 0.3" rgba="0.5 0.5 0.5 1"/>
    <geom name="pod_s2_monitor_2" type="box" pos="14.125 4.1 1.125" size="0.275 0.02 0.175" rgba="0.1 0.1 0.1 1"/>
    <geom name="pod_s2_chair_2" type="box" pos="14.1 4.87 0.45" size="0.25 0.15 0.03" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s2_chairback_2" type="box" pos="14.1 5.045 0.715" size="0.25 0.025 0.235" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s2_desk_3" type="box" pos="15.65 4.295 0.725" size="0.65 0.375 0.015" rgba="0.72 0.62 0.48 1"/>
    <geom name="pod_s2_pedestal_3" type="box" pos="16.05 4.27 0.3" size="0.2 0.3 0.3" rgba="0.5 0.5 0.5 1"/>
    <geom name="pod_s2_monitor_3" type="box" pos="15.625 4.1 1.125" size="0.275 0.02 0.175" rgba="0.1 0.1 0.1 1"/>
    <geom name="pod_s2_chair_3" type="box" pos="15.6 4.87 0.45" size="0.25 0.15 0.03" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s2_chairback_3" type="box" pos="15.6 5.045 0.715" size="0.25 0.025 0.235" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s2_end_w" type="box" pos="13.42 3.9 0.55" size="0.02 0.9 0.55" rgba="0.45 0.50 0.60 1"/>
    <geom name="pod_s2_end_e" type="box" pos="16.38 3.9 0.55" size="0.02 0.9 0.55" rgba="0.45 0.50 0.60 1"/>
    <!-- pod pod_s3: four desks round a 1.5 m spine and a 1.2 m cross partition, 4 cm thick -->
    <geom name="pod_s3_spine" type="box" pos="18.3 3.9 0.75" size="1.5 0.02 0.75" rgba="0.45 0.50 0.60 1"/>
    <geom name="pod_s3_cross" type="box" pos="18.3 3.9 0.6" size="0.02 1.3 0.6" rgba="0.45 0.50 0.60 1"/>
    <geom name="pod_s3_desk_0" type="box" pos="17.55 3.505 0.725" size="0.65 0.375 0.015" rgba="0.72 0.62 0.48 1"/>
    <geom name="pod_s3_pedestal_0" type="box" pos="17.95 3.48 0.3" size="0.2 0.3 0.3" rgba="0.5 0.5 0.5 1"/>
    <geom name="pod_s3_monitor_0" type="box" pos="17.525 3.7 1.125" size="0.275 0.02 0.175" rgba="0.1 0.1 0.1 1"/>
    <geom name="pod_s3_chair_0" type="box" pos="17.5 2.93 0.45" size="0.25 0.15 0.03" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s3_chairback_0" type="box" pos="17.5 2.755 0.715" size="0.25 0.025 0.235" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s3_desk_1" type="box" pos="19.05 3.505 0.725" size="0.65 0.375 0.015" rgba="0.72 0.62 0.48 1"/>
    <geom name="pod_s3_pedestal_1" type="box" pos="19.45 3.48 0.3" size="0.2 0.3 0.3" rgba="0.5 0.5 0.5 1"/>
    <geom name="pod_s3_monitor_1" type="box" pos="19.025 3.7 1.125" size="0.275 0.02 0.175" rgba="0.1 0.1 0.1 1"/>
    <geom name="pod_s3_chair_1" type="box" pos="19 2.93 0.45" size="0.25 0.15 0.03" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s3_chairback_1" type="box" pos="19 2.755 0.715" size="0.25 0.025 0.235" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s3_desk_2" type="box" pos="17.55 4.295 0.725" size="0.65 0.375 0.015" rgba="0.72 0.62 0.48 1"/>
    <geom name="pod_s3_pedestal_2" type="box" pos="17.95 4.27 0.3" size="0.2 0.3 0.3" rgba="0.5 0.5 0.5 1"/>
    <geom name="pod_s3_monitor_2" type="box" pos="17.525 4.1 1.125" size="0.275 0.02 0.175" rgba="0.1 0.1 0.1 1"/>
    <geom name="pod_s3_chair_2" type="box" pos="17.5 4.87 0.45" size="0.25 0.15 0.03" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s3_chairback_2" type="box" pos="17.5 5.045 0.715" size="0.25 0.025 0.235" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s3_desk_3" type="box" pos="19.05 4.295 0.725" size="0.65 0.375 0.015" rgba="0.72 0.62 0.48 1"/>
    <geom name="pod_s3_pedestal_3" type="box" pos="19.45 4.27 0.3" size="0.2 0.3 0.3" rgba="0.5 0.5 0.5 1"/>
    <geom name="pod_s3_monitor_3" type="box" pos="19.025 4.1 1.125" size="0.275 0.02 0.175" rgba="0.1 0.1 0.1 1"/>
    <geom name="pod_s3_chair_3" type="box" pos="19 4.87 0.45" size="0.25 0.15 0.03" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s3_chairback_3" type="box" pos="19 5.045 0.715" size="0.25 0.025 0.235" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_s3_end_w" type="box" pos="16.82 3.9 0.6" size="0.02 0.9 0.6" rgba="0.45 0.50 0.60 1"/>
    <geom name="pod_s3_end_e" type="box" pos="19.78 3.9 0.6" size="0.02 0.9 0.6" rgba="0.45 0.50 0.60 1"/>
    <!-- pod pod_n0: four desks round a 1.5 m spine and a 1.2 m cross partition, 4 cm thick -->
    <geom name="pod_n0_spine" type="box" pos="3.8 11.5 0.75" size="1.5 0.02 0.75" rgba="0.45 0.50 0.60 1"/>
    <geom name="pod_n0_cross" type="box" pos="3.8 11.5 0.6" size="0.02 1.3 0.6" rgba="0.45 0.50 0.60 1"/>
    <geom name="pod_n0_desk_0" type="box" pos="3.05 11.105 0.725" size="0.65 0.375 0.015" rgba="0.72 0.62 0.48 1"/>
    <geom name="pod_n0_pedestal_0" type="box" pos="3.45 11.08 0.3" size="0.2 0.3 0.3" rgba="0.5 0.5 0.5 1"/>
    <geom name="pod_n0_monitor_0" type="box" pos="3.025 11.3 1.125" size="0.275 0.02 0.175" rgba="0.1 0.1 0.1 1"/>
    <geom name="pod_n0_chair_0" type="box" pos="3 10.53 0.45" size="0.25 0.15 0.03" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_n0_chairback_0" type="box" pos="3 10.355 0.715" size="0.25 0.025 0.235" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_n0_desk_1" type="box" pos="4.55 11.105 0.725" size="0.65 0.375 0.015" rgba="0.72 0.62 0.48 1"/>
    <geom name="pod_n0_pedestal_1" type="box" pos="4.95 11.08 0.3" size="0.2 0.3 0.3" rgba="0.5 0.5 0.5 1"/>
    <geom name="pod_n0_monitor_1" type="box" pos="4.525 11.3 1.125" size="0.275 0.02 0.175" rgba="0.1 0.1 0.1 1"/>
    <geom name="pod_n0_chair_1" type="box" pos="4.5 10.53 0.45" size="0.25 0.15 0.03" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_n0_chairback_1" type="box" pos="4.5 10.355 0.715" size="0.25 0.025 0.235" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_n0_desk_2" type="box" pos="3.05 11.895 0.725" size="0.65 0.375 0.015" rgba="0.72 0.62 0.48 1"/>
    <geom name="pod_n0_pedestal_2" type="box" pos="3.45 11.87 0.3" size="0.2 0.3 0.3" rgba="0.5 0.5 0.5 1"/>
    <geom name="pod_n0_monitor_2" type="box" pos="3.025 11.7 1.125" size="0.275 0.02 0.175" rgba="0.1 0.1 0.1 1"/>
    <geom name="pod_n0_chair_2" type="box" pos="3 12.47 0.45" size="0.25 0.15 0.03" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_n0_chairback_2" type="box" pos="3 12.645 0.715" size="0.25 0.025 0.235" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_n0_desk_3" type="box" pos="4.55 11.895 0.725" size="0.65 0.375 0.015" rgba="0.72 0.62 0.48 1"/>
    <geom name="pod_n0_pedestal_3" type="box" pos="4.95 11.87 0.3" size="0.2 0.3 0.3" rgba="0.5 0.5 0.5 1"/>
    <geom name="pod_n0_monitor_3" type="box" pos="4.525 11.7 1.125" size="0.275 0.02 0.175" rgba="0.1 0.1 0.1 1"/>
    <geom name="pod_n0_chair_3" type="box" pos="4.5 12.47 0.45" size="0.25 0.15 0.03" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_n0_chairback_3" type="box" pos="4.5 12.645 0.715" size="0.25 0.025 0.235" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_n0_end_w" type="box" pos="2.32 11.5 0.6" size="0.02 0.9 0.6" rgba="0.45 0.50 0.60 1"/>
    <geom name="pod_n0_end_e" type="box" pos="5.28 11.5 0.6" size="0.02 0.9 0.6" rgba="0.45 0.50 0.60 1"/>
    <!-- pod pod_n1: four desks round a 1.4 m spine and a 1.2 m cross partition, 4 cm thick -->
    <geom name="pod_n1_spine" type="box" pos="16.9 11.5 0.7" size="1.5 0.02 0.7" rgba="0.45 0.50 0.60 1"/>
    <geom name="pod_n1_cross" type="box" pos="16.9 11.5 0.6" size="0.02 1.3 0.6" rgba="0.45 0.50 0.60 1"/>
    <geom name="pod_n1_desk_0" type="box" pos="16.15 11.105 0.725" size="0.65 0.375 0.015" rgba="0.72 0.62 0.48 1"/>
    <geom name="pod_n1_pedestal_0" type="box" pos="16.55 11.08 0.3" size="0.2 0.3 0.3" rgba="0.5 0.5 0.5 1"/>
    <geom name="pod_n1_monitor_0" type="box" pos="16.125 11.3 1.125" size="0.275 0.02 0.175" rgba="0.1 0.1 0.1 1"/>
    <geom name="pod_n1_chair_0" type="box" pos="16.1 10.53 0.45" size="0.25 0.15 0.03" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_n1_chairback_0" type="box" pos="16.1 10.355 0.715" size="0.25 0.025 0.235" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_n1_desk_1" type="box" pos="17.65 11.105 0.725" size="0.65 0.375 0.015" rgba="0.72 0.62 0.48 1"/>
    <geom name="pod_n1_pedestal_1" type="box" pos="18.05 11.08 0.3" size="0.2 0.3 0.3" rgba="0.5 0.5 0.5 1"/>
    <geom name="pod_n1_monitor_1" type="box" pos="17.625 11.3 1.125" size="0.275 0.02 0.175" rgba="0.1 0.1 0.1 1"/>
    <geom name="pod_n1_chair_1" type="box" pos="17.6 10.53 0.45" size="0.25 0.15 0.03" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_n1_chairback_1" type="box" pos="17.6 10.355 0.715" size="0.25 0.025 0.235" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_n1_desk_2" type="box" pos="16.15 11.895 0.725" size="0.65 0.375 0.015" rgba="0.72 0.62 0.48 1"/>
    <geom name="pod_n1_pedestal_2" type="box" pos="16.55 11.87 0.3" size="0.2 0.3 0.3" rgba="0.5 0.5 0.5 1"/>
    <geom name="pod_n1_monitor_2" type="box" pos="16.125 11.7 1.125" size="0.275 0.02 0.175" rgba="0.1 0.1 0.1 1"/>
    <geom name="pod_n1_chair_2" type="box" pos="16.1 12.47 0.45" size="0.25 0.15 0.03" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_n1_chairback_2" type="box" pos="16.1 12.645 0.715" size="0.25 0.025 0.235" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_n1_desk_3" type="box" pos="17.65 11.895 0.725" size="0.65 0.375 0.015" rgba="0.72 0.62 0.48 1"/>
    <geom name="pod_n1_pedestal_3" type="box" pos="18.05 11.87 0.3" size="0.2 0.3 0.3" rgba="0.5 0.5 0.5 1"/>
    <geom name="pod_n1_monitor_3" type="box" pos="17.625 11.7 1.125" size="0.275 0.02 0.175" rgba="0.1 0.1 0.1 1"/>
    <geom name="pod_n1_chair_3" type="box" pos="17.6 12.47 0.45" size="0.25 0.15 0.03" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_n1_chairback_3" type="box" pos="17.6 12.645 0.715" size="0.25 0.025 0.235" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_n1_end_w" type="box" pos="15.42 11.5 0.6" size="0.02 0.9 0.6" rgba="0.45 0.50 0.60 1"/>
    <geom name="pod_n1_end_e" type="box" pos="18.38 11.5 0.6" size="0.02 0.9 0.6" rgba="0.45 0.50 0.60 1"/>
    <!-- pod pod_n2: four desks round a 1.6 m spine and a 1.1 m cross partition, 4 cm thick -->
    <geom name="pod_n2_spine" type="box" pos="20.3 11.5 0.8" size="1.5 0.02 0.8" rgba="0.45 0.50 0.60 1"/>
    <geom name="pod_n2_cross" type="box" pos="20.3 11.5 0.55" size="0.02 1.3 0.55" rgba="0.45 0.50 0.60 1"/>
    <geom name="pod_n2_desk_0" type="box" pos="19.55 11.105 0.725" size="0.65 0.375 0.015" rgba="0.72 0.62 0.48 1"/>
    <geom name="pod_n2_pedestal_0" type="box" pos="19.95 11.08 0.3" size="0.2 0.3 0.3" rgba="0.5 0.5 0.5 1"/>
    <geom name="pod_n2_monitor_0" type="box" pos="19.525 11.3 1.125" size="0.275 0.02 0.175" rgba="0.1 0.1 0.1 1"/>
    <geom name="pod_n2_chair_0" type="box" pos="19.5 10.53 0.45" size="0.25 0.15 0.03" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_n2_chairback_0" type="box" pos="19.5 10.355 0.715" size="0.25 0.025 0.235" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_n2_desk_1" type="box" pos="21.05 11.105 0.725" size="0.65 0.375 0.015" rgba="0.72 0.62 0.48 1"/>
    <geom name="pod_n2_pedestal_1" type="box" pos="21.45 11.08 0.3" size="0.2 0.3 0.3" rgba="0.5 0.5 0.5 1"/>
    <geom name="pod_n2_monitor_1" type="box" pos="21.025 11.3 1.125" size="0.275 0.02 0.175" rgba="0.1 0.1 0.1 1"/>
    <geom name="pod_n2_chair_1" type="box" pos="21 10.53 0.45" size="0.25 0.15 0.03" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_n2_chairback_1" type="box" pos="21 10.355 0.715" size="0.25 0.025 0.235" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_n2_desk_2" type="box" pos="19.55 11.895 0.725" size="0.65 0.375 0.015" rgba="0.72 0.62 0.48 1"/>
    <geom name="pod_n2_pedestal_2" type="box" pos="19.95 11.87 0.3" size="0.2 0.3 0.3" rgba="0.5 0.5 0.5 1"/>
    <geom name="pod_n2_monitor_2" type="box" pos="19.525 11.7 1.125" size="0.275 0.02 0.175" rgba="0.1 0.1 0.1 1"/>
    <geom name="pod_n2_chair_2" type="box" pos="19.5 12.47 0.45" size="0.25 0.15 0.03" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_n2_chairback_2" type="box" pos="19.5 12.645 0.715" size="0.25 0.025 0.235" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_n2_desk_3" type="box" pos="21.05 11.895 0.725" size="0.65 0.375 0.015" rgba="0.72 0.62 0.48 1"/>
    <geom name="pod_n2_pedestal_3" type="box" pos="21.45 11.87 0.3" size="0.2 0.3 0.3" rgba="0.5 0.5 0.5 1"/>
    <geom name="pod_n2_monitor_3" type="box" pos="21.025 11.7 1.125" size="0.275 0.02 0.175" rgba="0.1 0.1 0.1 1"/>
    <geom name="pod_n2_chair_3" type="box" pos="21 12.47 0.45" size="0.25 0.15 0.03" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_n2_chairback_3" type="box" pos="21 12.645 0.715" size="0.25 0.025 0.235" rgba="0.2 0.2 0.25 1"/>
    <geom name="pod_n2_end_w" type="box" pos="18.82 11.5 0.55" size="0.02 0.9 0.55" rgba="0.45 0.50 0.60 1"/>
    <geom name="pod_n2_end_e" type="box" pos="21.78 11.5 0.55" size="0.02 0.9 0.55" rgba="0.45 0.50 0.60 1"/>
    <!-- printers and cabinets, a kitchenette by the core, a meeting table, planters -->
    <geom name="printer" type="box" pos="9.45 3.3 0.55" size="0.45 0.3 0.55" rgba="0.9 0.9 0.9 1"/>
    <geom name="cabinets_s" type="box" pos="9.7 5.525 0.65" size="0.9 0.225 0.65" rgba="0.6 0.6 0.6 1"/>
    <geom name="cabinets_se" type="box" pos="21.2 2.825 0.65" size="0.8 0.225 0.65" rgba="0.6 0.6 0.6 1"/>
    <geom name="cabinets_nw" type="box" pos="6.55 13.825 0.65" size="0.85 0.225 0.65" rgba="0.6 0.6 0.6 1"/>
    <geom name="kitchen_counter" type="box" pos="14.9 14.75 0.45" size="0.3 1.25 0.45" rgba="0.9 0.88 0.85 1"/>
    <geom name="kitchen_cupboards" type="box" pos="14.775 14.75 1.85" size="0.175 1.25 0.35" rgba="0.9 0.88 0.85 1"/>
    <geom name="meeting_table" type="box" pos="20.6 4.9 0.74" size="1 0.5 0.02" rgba="0.72 0.62 0.48 1"/>
    <geom name="meeting_table_leg" type="cylinder" pos="20.6 4.9 0.36" size="0.08 0.36" rgba="0.3 0.3 0.3 1"/>
    <geom name="planter_0" type="cylinder" pos="1.2 6.6 0.3" size="0.3 0.3" rgba="0.45 0.35 0.25 1"/>
    <geom name="plant_0" type="cylinder" pos="1.2 6.6 0.95" size="0.18 0.35" rgba="0.2 0.5 0.2 1"/>
    <geom name="planter_1" type="cylinder" pos="22.8 9.4 0.3" size="0.3 0.3" rgba="0.45 0.35 0.25 1"/>
    <geom name="plant_1" type="cylinder" pos="22.8 9.4 0.95" size="0.18 0.35" rgba="0.2 0.5 0.2 1"/>
    <geom name="planter_2" type="cylinder" pos="9.15 12.5 0.3" size="0.3 0.3" rgba="0.45 0.35 0.25 1"/>
    <geom name="plant_2" type="cylinder" pos="9.15 12.5 0.95" size="0.18 0.35" rgba="0.2 0.5 0.2 1"/>
    <geom name="planter_3" type="cylinder" pos="11 6.4 0.3" size="0.3 0.3" rgba="0.45 0.35 0.25 1"/>
    <geom name="plant_3" type="cylinder" pos="11 6.4 0.95" size="0.18 0.35" rgba="0.2 0.5 0.2 1"/>
    <geom name="whiteboard_w" type="box" pos="0.015 10.8 1.45" size="0.015 1 0.55" rgba="0.98 0.98 0.98 1"/>
    <geom name="noticeboard_e" type="box" pos="23.985 11.75 1.45" size="0.015 0.75 0.45" rgba="0.7 0.5 0.3 1"/>
  </worldbody>
</mujoco>
