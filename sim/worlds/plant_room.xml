<mujoco model="plant_room">
  <!-- nodlab static world (held-out validation): a building's plant room, 16 m x 12 m under a 4.5 m roof. -->
  <!-- Six tanks (r 0.9 m) in two rows either side of a 3 m aisle, pipe runs of 0.12-0.4 m diameter along and -->
  <!-- across it at 3.3-4.2 m, drops to four pumps, a duct, a cable tray, panels. Mostly curved surfaces and -->
  <!-- thin cylinders: few planes but the floor, the roof and the walls. Static geometry only. -->
  <compiler angle="radian"/>

  <worldbody>
    <light name="light_key" directional="true" castshadow="false" pos="0 0 20" dir="0.3 0.2 -1" diffuse="0.7 0.7 0.7" specular="0.1 0.1 0.1"/>
    <light name="light_fill" directional="true" castshadow="false" pos="0 0 20" dir="-0.4 -0.3 -1" diffuse="0.3 0.3 0.3" specular="0.1 0.1 0.1"/>
    <!-- floor (top face z = 0), roof slab z 4.5 .. 4.75; walls 0.25 m, inner faces x = 0, 16 and y = 0, 12 -->
    <geom name="floor" type="plane" pos="8 6 0" size="10 8 0.1" rgba="0.55 0.55 0.52 1"/>
    <geom name="roof" type="box" pos="8 6 4.625" size="8.25 6.25 0.125" rgba="0.70 0.70 0.68 1"/>
    <geom name="wall_south" type="box" pos="8 -0.125 2.25" size="8.25 0.125 2.25" rgba="0.80 0.80 0.78 1"/>
    <geom name="wall_north" type="box" pos="8 12.125 2.25" size="8.25 0.125 2.25" rgba="0.80 0.80 0.78 1"/>
    <geom name="wall_west" type="box" pos="-0.125 6 2.25" size="0.125 6 2.25" rgba="0.80 0.80 0.78 1"/>
    <geom name="wall_east" type="box" pos="16.125 6 2.25" size="0.125 6 2.25" rgba="0.80 0.80 0.78 1"/>
    <!-- two rows of three tanks (r 0.9 m, 3 m tall) on plinths, aisle y 4.5 .. 7.5 between them -->
    <geom name="plinth_0_0" type="box" pos="3.5 2.2 0.1" size="1 1 0.1" rgba="0.6 0.6 0.6 1"/>
    <geom name="tank_0_0" type="cylinder" pos="3.5 2.2 1.7" size="0.9 1.5" rgba="0.6 0.62 0.65 1"/>
    <geom name="tank_outlet_0_0" type="cylinder" pos="3.5 3.5 0.8" size="0.08 0.3" euler="1.5708 0 0" rgba="0.30 0.45 0.60 1"/>
    <geom name="plinth_0_1" type="box" pos="3.5 9.8 0.1" size="1 1 0.1" rgba="0.6 0.6 0.6 1"/>
    <geom name="tank_0_1" type="cylinder" pos="3.5 9.8 1.7" size="0.9 1.5" rgba="0.6 0.62 0.65 1"/>
    <geom name="tank_outlet_0_1" type="cylinder" pos="3.5 8.5 0.8" size="0.08 0.3" euler="1.5708 0 0" rgba="0.30 0.45 0.60 1"/>
    <geom name="plinth_1_0" type="box" pos="8 2.2 0.1" size="1 1 0.1" rgba="0.6 0.6 0.6 1"/>
    <geom name="tank_1_0" type="cylinder" pos="8 2.2 1.7" size="0.9 1.5" rgba="0.6 0.62 0.65 1"/>
    <geom name="tank_outlet_1_0" type="cylinder" pos="8 3.5 0.8" size="0.08 0.3" euler="1.5708 0 0" rgba="0.30 0.45 0.60 1"/>
    <geom name="plinth_1_1" type="box" pos="8 9.8 0.1" size="1 1 0.1" rgba="0.6 0.6 0.6 1"/>
    <geom name="tank_1_1" type="cylinder" pos="8 9.8 1.7" size="0.9 1.5" rgba="0.6 0.62 0.65 1"/>
    <geom name="tank_outlet_1_1" type="cylinder" pos="8 8.5 0.8" size="0.08 0.3" euler="1.5708 0 0" rgba="0.30 0.45 0.60 1"/>
    <geom name="plinth_2_0" type="box" pos="12.5 2.2 0.1" size="1 1 0.1" rgba="0.6 0.6 0.6 1"/>
    <geom name="tank_2_0" type="cylinder" pos="12.5 2.2 1.7" size="0.9 1.5" rgba="0.6 0.62 0.65 1"/>
    <geom name="tank_outlet_2_0" type="cylinder" pos="12.5 3.5 0.8" size="0.08 0.3" euler="1.5708 0 0" rgba="0.30 0.45 0.60 1"/>
    <geom name="plinth_2_1" type="box" pos="12.5 9.8 0.1" size="1 1 0.1" rgba="0.6 0.6 0.6 1"/>
    <geom name="tank_2_1" type="cylinder" pos="12.5 9.8 1.7" size="0.9 1.5" rgba="0.6 0.62 0.65 1"/>
    <geom name="tank_outlet_2_1" type="cylinder" pos="12.5 8.5 0.8" size="0.08 0.3" euler="1.5708 0 0" rgba="0.30 0.45 0.60 1"/>
    <!-- pipe runs along the aisle at 3.4-4.1 m, cross pipes, drops to pumps -->
    <geom name="main_supply" type="cylinder" pos="8 5 3.9" size="0.2 8" euler="0 1.5708 0" rgba="0.55 0.35 0.25 1"/>
    <geom name="main_return" type="cylinder" pos="8 7 3.9" size="0.2 8" euler="0 1.5708 0" rgba="0.30 0.45 0.60 1"/>
    <geom name="steam" type="cylinder" pos="8 6 4.2" size="0.1 8" euler="0 1.5708 0" rgba="0.8 0.8 0.8 1"/>
    <geom name="condensate" type="cylinder" pos="8 5.5 3.5" size="0.06 8" euler="0 1.5708 0" rgba="0.4 0.6 0.4 1"/>
    <geom name="cross_0" type="cylinder" pos="2 6 3.3" size="0.12 6" euler="1.5708 0 0" rgba="0.55 0.35 0.25 1"/>
    <geom name="cross_1" type="cylinder" pos="5.75 6 3.3" size="0.12 6" euler="1.5708 0 0" rgba="0.55 0.35 0.25 1"/>
    <geom name="cross_2" type="cylinder" pos="10.25 6 3.3" size="0.12 6" euler="1.5708 0 0" rgba="0.55 0.35 0.25 1"/>
    <geom name="cross_3" type="cylinder" pos="14 6 3.3" size="0.12 6" euler="1.5708 0 0" rgba="0.55 0.35 0.25 1"/>
    <geom name="drop_0" type="cylinder" pos="5.75 4.2 2.1" size="0.07 1.2" rgba="0.55 0.35 0.25 1"/>
    <geom name="pump_0" type="box" pos="5.75 4.2 0.45" size="0.4 0.25 0.45" rgba="0.25 0.35 0.55 1"/>
    <geom name="drop_1" type="cylinder" pos="10.25 4.2 2.1" size="0.07 1.2" rgba="0.55 0.35 0.25 1"/>
    <geom name="pump_1" type="box" pos="10.25 4.2 0.45" size="0.4 0.25 0.45" rgba="0.25 0.35 0.55 1"/>
    <geom name="drop_2" type="cylinder" pos="5.75 7.8 2.1" size="0.07 1.2" rgba="0.55 0.35 0.25 1"/>
    <geom name="pump_2" type="box" pos="5.75 7.8 0.45" size="0.4 0.25 0.45" rgba="0.25 0.35 0.55 1"/>
    <geom name="drop_3" type="cylinder" pos="10.25 7.8 2.1" size="0.07 1.2" rgba="0.55 0.35 0.25 1"/>
    <geom name="pump_3" type="box" pos="10.25 7.8 0.45" size="0.4 0.25 0.45" rgba="0.25 0.35 0.55 1"/>
    <!-- duct along the north wall, cable tray along the south wall, electrical panels on the east wall, valve wheel -->
    <geom name="duct_north" type="box" pos="8 11.5 3.8" size="8 0.5 0.4" rgba="0.85 0.85 0.88 1"/>
    <geom name="cable_tray_south" type="box" pos="8 0.2 3.05" size="8 0.2 0.05" rgba="0.5 0.5 0.5 1"/>
    <geom name="panel_0" type="box" pos="15.75 3.6 1.25" size="0.25 0.6 0.95" rgba="0.70 0.70 0.60 1"/>
    <geom name="panel_1" type="box" pos="15.75 5.6 1.25" size="0.25 0.6 0.95" rgba="0.70 0.70 0.60 1"/>
    <geom name="panel_2" type="box" pos="15.75 7.6 1.25" size="0.25 0.6 0.95" rgba="0.70 0.70 0.60 1"/>
    <geom name="workbench" type="box" pos="0.4 6 0.45" size="0.4 1.2 0.45" rgba="0.50 0.40 0.30 1"/>
    <geom name="door_west" type="box" pos="-0.025 6 1.1" size="0.025 0.6 1.1" rgba="0.50 0.40 0.30 1"/>
  </worldbody>
</mujoco>
