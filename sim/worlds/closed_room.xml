<mujoco model="closed_room">
  <!-- nodlab static world: one closed room, 7 m x 6 m x 3 m (interior), with furniture along the walls. -->
  <!-- Static geometry only; the vehicle is added by the simulator. -->
  <compiler angle="radian"/>

  <worldbody>
    <light name="light_room_key" directional="true" castshadow="false" pos="0 0 10" dir="0.3 0.2 -1" diffuse="0.7 0.7 0.7" specular="0.1 0.1 0.1"/>
    <light name="light_room_fill" directional="true" castshadow="false" pos="0 0 10" dir="-0.4 -0.3 -1" diffuse="0.3 0.3 0.3" specular="0.1 0.1 0.1"/>

    <!-- floor (top face z = 0) and ceiling (lower face z = 3.0); room interior x -3.5..3.5, y -3..3 -->
    <geom name="floor" type="plane" pos="0 0 0" size="4 3.5 0.1" rgba="0.32 0.30 0.28 1"/>
    <geom name="ceiling" type="box" pos="0 0 3.05" size="3.65 3.15 0.05" rgba="0.93 0.93 0.92 1"/>

    <!-- walls -->
    <geom name="wall_south" type="box" pos="0 -3.075 1.5" size="3.65 0.075 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_north" type="box" pos="0 3.075 1.5" size="3.65 0.075 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_west" type="box" pos="-3.575 0 1.5" size="0.075 3 1.5" rgba="0.88 0.86 0.80 1"/>
    <geom name="wall_east" type="box" pos="3.575 0 1.5" size="0.075 3 1.5" rgba="0.88 0.86 0.80 1"/>

    <!-- furniture against the walls -->
    <geom name="table_south" type="box" pos="1.5 -2.6 0.375" size="1 0.4 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="table_west" type="box" pos="-3.1 -1.5 0.375" size="0.4 1 0.375" rgba="0.55 0.38 0.22 1"/>
    <geom name="cabinet_east" type="box" pos="3.2 0 1" size="0.3 1 1" rgba="0.45 0.48 0.52 1"/>
    <geom name="shelf_north" type="box" pos="-1.5 2.8 0.9" size="1 0.2 0.9" rgba="0.45 0.48 0.52 1"/>
    <geom name="column_corner_se" type="cylinder" pos="3.1 -2.6 1.5" size="0.3 1.5" rgba="0.70 0.70 0.72 1"/>
    <geom name="bin_northeast" type="cylinder" pos="2.9 2.5 0.3" size="0.25 0.3" rgba="0.3 0.3 0.35 1"/>
    <geom name="chair_south" type="box" pos="2.2 -1.95 0.225" size="0.2 0.2 0.225" rgba="0.55 0.38 0.22 1"/>
  </worldbody>
</mujoco>
