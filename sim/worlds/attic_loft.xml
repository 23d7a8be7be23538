<mujoco model="attic_loft">
  <!-- nodlab static world (held-out validation): a loft, 20 m x 8 m under a 40 deg pitched roof, -->
  <!-- 1 m knee walls and a ridge at 4.36 m: most planes are sloped, and the rafters every 0.6 m repeat along -->
  <!-- the flight axis. Collar ties across at 3 m, a chimney breast, a water tank, stored boxes. Static geometry only. -->
  <compiler angle="radian"/>

  <worldbody>
    <light name="light_key" directional="true" castshadow="false" pos="0 0 20" dir="0.3 0.2 -1" diffuse="0.7 0.7 0.7" specular="0.1 0.1 0.1"/>
    <light name="light_fill" directional="true" castshadow="false" pos="0 0 20" dir="-0.4 -0.3 -1" diffuse="0.3 0.3 0.3" specular="0.1 0.1 0.1"/>
    <!-- boarded floor (top face z = 0); knee walls 1 m at y = 0 and 8; roof pitched 40 deg to a ridge at z 4.36; gables x = 0, 20 -->
    <geom name="floor" type="plane" pos="10 4 0" size="11 5 0.1" rgba="0.60 0.52 0.40 1"/>
    <geom name="knee_wall_south" type="box" pos="10.0000 -0.1250 0.6000" size="10.25 0.125 0.6" rgba="0.80 0.78 0.72 1"/>
    <geom name="knee_wall_north" type="box" pos="10.0000 8.1250 0.6000" size="10.25 0.125 0.6" rgba="0.80 0.78 0.72 1"/>
    <geom name="gable_west" type="box" pos="-0.1250 4.0000 2.3282" size="0.125 4.25 2.3282" rgba="0.80 0.78 0.72 1"/>
    <geom name="gable_east" type="box" pos="20.1250 4.0000 2.3282" size="0.125 4.25 2.3282" rgba="0.80 0.78 0.72 1"/>
    <geom name="roof_south" type="box" pos="10.0000 1.9679 2.7165" size="10.25 2.76081 0.05" euler="0.69813 0 0" rgba="0.55 0.50 0.45 1"/>
    <!-- south slope: rafters 50 mm x 150 mm every 0.6 m, a purlin half way up, roof lights -->
    <geom name="rafter_south_0" type="box" pos="0.3000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_1" type="box" pos="0.9000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_2" type="box" pos="1.5000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_3" type="box" pos="2.1000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_4" type="box" pos="2.7000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_5" type="box" pos="3.3000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_6" type="box" pos="3.9000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_7" type="box" pos="4.5000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_8" type="box" pos="5.1000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_9" type="box" pos="5.7000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_10" type="box" pos="6.3000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_11" type="box" pos="6.9000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_12" type="box" pos="7.5000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_13" type="box" pos="8.1000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_14" type="box" pos="8.7000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_15" type="box" pos="9.3000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_16" type="box" pos="9.9000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_17" type="box" pos="10.5000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_18" type="box" pos="11.1000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_19" type="box" pos="11.7000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_20" type="box" pos="12.3000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_21" type="box" pos="12.9000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_22" type="box" pos="13.5000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_23" type="box" pos="14.1000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_24" type="box" pos="14.7000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_25" type="box" pos="15.3000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_26" type="box" pos="15.9000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_27" type="box" pos="16.5000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_28" type="box" pos="17.1000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_29" type="box" pos="17.7000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_30" type="box" pos="18.3000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_31" type="box" pos="18.9000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_south_32" type="box" pos="19.5000 2.0482 2.6207" size="0.025 2.61081 0.075" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="purlin_south" type="box" pos="10.0000 2.1607 2.4867" size="10 0.1 0.1" euler="0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="roof_light_south_0" type="box" pos="4.5000 2.8180 3.1035" size="0.5 0.6 0.05" euler="0.69813 0 0" rgba="0.85 0.88 0.92 1"/>
    <geom name="roof_light_south_1" type="box" pos="13.5000 2.8180 3.1035" size="0.5 0.6 0.05" euler="0.69813 0 0" rgba="0.85 0.88 0.92 1"/>
    <geom name="roof_north" type="box" pos="10.0000 6.0321 2.7165" size="10.25 2.76081 0.05" euler="-0.69813 0 0" rgba="0.55 0.50 0.45 1"/>
    <!-- north slope: rafters 50 mm x 150 mm every 0.6 m, a purlin half way up, roof lights -->
    <geom name="rafter_north_0" type="box" pos="0.3000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_1" type="box" pos="0.9000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_2" type="box" pos="1.5000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_3" type="box" pos="2.1000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_4" type="box" pos="2.7000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_5" type="box" pos="3.3000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_6" type="box" pos="3.9000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_7" type="box" pos="4.5000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_8" type="box" pos="5.1000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_9" type="box" pos="5.7000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_10" type="box" pos="6.3000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_11" type="box" pos="6.9000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_12" type="box" pos="7.5000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_13" type="box" pos="8.1000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_14" type="box" pos="8.7000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_15" type="box" pos="9.3000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_16" type="box" pos="9.9000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_17" type="box" pos="10.5000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_18" type="box" pos="11.1000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_19" type="box" pos="11.7000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_20" type="box" pos="12.3000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_21" type="box" pos="12.9000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_22" type="box" pos="13.5000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_23" type="box" pos="14.1000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_24" type="box" pos="14.7000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_25" type="box" pos="15.3000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_26" type="box" pos="15.9000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_27" type="box" pos="16.5000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_28" type="box" pos="17.1000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_29" type="box" pos="17.7000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_30" type="box" pos="18.3000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_31" type="box" pos="18.9000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="rafter_north_32" type="box" pos="19.5000 5.9518 2.6207" size="0.025 2.61081 0.075" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="purlin_north" type="box" pos="10.0000 5.8393 2.4867" size="10 0.1 0.1" euler="-0.69813 0 0" rgba="0.62 0.48 0.32 1"/>
    <geom name="roof_light_north_0" type="box" pos="4.5000 5.1820 3.1035" size="0.5 0.6 0.05" euler="-0.69813 0 0" rgba="0.85 0.88 0.92 1"/>
    <geom name="roof_light_north_1" type="box" pos="13.5000 5.1820 3.1035" size="0.5 0.6 0.05" euler="-0.69813 0 0" rgba="0.85 0.88 0.92 1"/>
    <!-- ridge board, collar ties every 1.8 m at z 3.0, a chimney breast, a water tank, stored boxes, a hatch frame -->
    <geom name="ridge_board" type="box" pos="10.0000 4.0000 4.2314" size="10 0.025 0.125" rgba="0.62 0.48 0.32 1"/>
    <geom name="collar_tie_0" type="box" pos="0.9000 4.0000 2.9750" size="0.025 1.61649 0.075" rgba="0.62 0.48 0.32 1"/>
    <geom name="collar_tie_1" type="box" pos="2.7000 4.0000 2.9750" size="0.025 1.61649 0.075" rgba="0.62 0.48 0.32 1"/>
    <geom name="collar_tie_2" type="box" pos="4.5000 4.0000 2.9750" size="0.025 1.61649 0.075" rgba="0.62 0.48 0.32 1"/>
    <geom name="collar_tie_3" type="box" pos="6.3000 4.0000 2.9750" size="0.025 1.61649 0.075" rgba="0.62 0.48 0.32 1"/>
    <geom name="collar_tie_4" type="box" pos="8.1000 4.0000 2.9750" size="0.025 1.61649 0.075" rgba="0.62 0.48 0.32 1"/>
    <geom name="collar_tie_5" type="box" pos="9.9000 4.0000 2.9750" size="0.025 1.61649 0.075" rgba="0.62 0.48 0.32 1"/>
    <geom name="collar_tie_6" type="box" pos="11.7000 4.0000 2.9750" size="0.025 1.61649 0.075" rgba="0.62 0.48 0.32 1"/>
    <geom name="collar_tie_7" type="box" pos="13.5000 4.0000 2.9750" size="0.025 1.61649 0.075" rgba="0.62 0.48 0.32 1"/>
    <geom name="collar_tie_8" type="box" pos="15.3000 4.0000 2.9750" size="0.025 1.61649 0.075" rgba="0.62 0.48 0.32 1"/>
    <geom name="collar_tie_9" type="box" pos="17.1000 4.0000 2.9750" size="0.025 1.61649 0.075" rgba="0.62 0.48 0.32 1"/>
    <geom name="collar_tie_10" type="box" pos="18.9000 4.0000 2.9750" size="0.025 1.61649 0.075" rgba="0.62 0.48 0.32 1"/>
    <geom name="chimney_breast" type="box" pos="12.0000 0.8000 2.1782" size="0.5 0.8 2.1782" rgba="0.65 0.40 0.32 1"/>
    <geom name="water_tank" type="box" pos="17.2000 6.2000 0.5000" size="0.6 0.6 0.5" rgba="0.2 0.3 0.6 1"/>
    <geom name="tank_stand" type="box" pos="17.2000 6.2000 0.0750" size="0.7 0.7 0.075" rgba="0.62 0.48 0.32 1"/>
    <geom name="tank_pipe" type="cylinder" pos="17.2 5.3 0.8" size="0.03 0.8" rgba="0.7 0.5 0.3 1"/>
    <geom name="box_0" type="box" pos="1.3000 0.5500 0.2500" size="0.3 0.25 0.25" rgba="0.70 0.60 0.45 1"/>
    <geom name="box_1" type="box" pos="1.9500 0.5500 0.2000" size="0.25 0.25 0.2" rgba="0.70 0.60 0.45 1"/>
    <geom name="box_2" type="box" pos="6.4000 0.5000 0.3000" size="0.4 0.3 0.3" rgba="0.70 0.60 0.45 1"/>
    <geom name="box_3" type="box" pos="7.1000 0.5000 0.1500" size="0.2 0.2 0.15" rgba="0.70 0.60 0.45 1"/>
    <geom name="box_4" type="box" pos="3.3500 7.5000 0.2750" size="0.35 0.3 0.275" rgba="0.70 0.60 0.45 1"/>
    <geom name="box_5" type="box" pos="9.1000 7.4500 0.3500" size="0.6 0.35 0.35" rgba="0.70 0.60 0.45 1"/>
    <geom name="box_6" type="box" pos="14.3000 0.6000 0.3000" size="0.3 0.3 0.3" rgba="0.70 0.60 0.45 1"/>
    <geom name="box_7" type="box" pos="19.3500 1.6000 0.4000" size="0.35 0.6 0.4" rgba="0.70 0.60 0.45 1"/>
    <geom name="box_8" type="box" pos="10.7500 7.5500 0.2000" size="0.25 0.25 0.2" rgba="0.70 0.60 0.45 1"/>
    <geom name="hatch_frame_w" type="box" pos="8.0400 4.0000 0.0600" size="0.04 0.6 0.06" rgba="0.62 0.48 0.32 1"/>
    <geom name="hatch_frame_e" type="box" pos="8.9600 4.0000 0.0600" size="0.04 0.6 0.06" rgba="0.62 0.48 0.32 1"/>
    <geom name="hatch_frame_s" type="box" pos="8.5000 3.4400 0.0600" size="0.5 0.04 0.06" rgba="0.62 0.48 0.32 1"/>
    <geom name="hatch_frame_n" type="box" pos="8.5000 4.5600 0.0600" size="0.5 0.04 0.06" rgba="0.62 0.48 0.32 1"/>
    <geom name="rolled_carpet" type="box" pos="4.2500 1.3500 0.1500" size="1.25 0.15 0.15" rgba="0.5 0.2 0.2 1"/>
  </worldbody>
</mujoco>
