<!--
  H-frame quadrotor of Phang, Ahmed & Abdul Hamid (paper in shared/seeds, Sec. III, Fig. 6-8).

  Frames: the body frame `uav` is FLU (x forward, y left, z up). Its origin is the Pixhawk IMU,
  which sits on the spine at the geometric centre of the four rotor hubs (x = y = 0), so
  ground_truth.tum is both the body and the IMU pose. The front and rear arms run along y, i.e.
  parallel to the edges of the LiDAR's 180-degree front field of view (Fig. 6), and the whole
  vehicle packs to 600 mm wide including the 8-inch props (Fig. 7).

  Parts list (mass, position of its centre in the body frame). Heavy items forward are balanced by
  the battery and NUC behind, so the centre of gravity lands on the geometric centre (Fig. 8):
    spine + top/bottom plates (carbon)  200 g   (0, 0, -0.01)
    front arm / rear arm (carbon)        60 g each  (+/-0.14, 0, 0)
    4 motors (3110-class, 700 KV)        70 g each  (+/-0.14, +/-0.195, 0.02)
    4 props 8x4.5                        12 g each  (+/-0.14, +/-0.195, 0.045)
    4 ESCs 20 A                          25 g each  (+/-0.14, +/-0.12, -0.01)
    4 landing legs                       15 g each  (+/-0.10, +/-0.13, -0.08)
    Hokuyo UTM-30LX-EW (datasheet 210 g) 210 g  nodding body, centre on the servo axis
    aluminium U-bracket (moves)          40 g   nodding body
    Dynamixel AX-18A (datasheet 54.5 g)  55 g   (0.28, 0.062, -0.03), horn on the nod axis
    ABS servo mount                      30 g   (0.212, 0.062, -0.03), spine to servo, beside the LiDAR
    Pixhawk                              38 g   (0, 0, 0.01)
    Intel NUC board, shell removed      250 g   (-0.10, -0.010, 0.035)
    4S 5000 mAh LiPo                    530 g   (-0.1275, 0, -0.045)
    USB2Dynamixel + power module         20 g   (0, -0.10, 0)
    wiring, connectors                   60 g   (0, 0, 0)
  Total 2.041 kg. Rotor thrust is 0..10 N each, so thrust-to-weight is 40 / (2.041 * 9.81) = 2.0.
  Motor lag: first-order, 30 ms (MuJoCo's filter dynamics). Yaw reaction torque: 0.016 N m per N
  of thrust, opposite to the prop's spin (front-left and rear-right spin clockwise seen from above).

  The LiDAR nods on the AX-18A about the body y axis through (0.28, 0, -0.02); the simulator drives
  the servo joint with the AX-18A's DC-motor torque-speed line (1.8 N m stall, 97 rpm no-load), so
  each reversal's reaction reaches the airframe. A prop, the
  sensor or a leg touching anything but the landing spot ends the run. Only the outer parts collide
  (frame, battery, legs, servo, LiDAR and a sphere per prop); the parts inside that envelope carry
  mass only (contype 0), which keeps contact tests few.
-->
<mujoco model="uav_hframe">
  <compiler angle="radian"/>
  <option timestep="0.001" integrator="Euler"/>

  <worldbody>
    <body name="uav" pos="0 0 0.12">
      <freejoint name="uav_root"/>
      <site name="uav_imu" pos="0 0 0" size="0.01"/>

      <geom name="uav_spine" type="box" size="0.16 0.05 0.012" pos="0 0 -0.01" mass="0.200"
            rgba="0.15 0.15 0.15 1"/>
      <geom name="uav_arm_front" type="box" size="0.012 0.21 0.008" pos="0.14 0 0" mass="0.060"
            rgba="0.15 0.15 0.15 1"/>
      <geom name="uav_arm_rear" type="box" size="0.012 0.21 0.008" pos="-0.14 0 0" mass="0.060"
            rgba="0.15 0.15 0.15 1"/>

      <geom name="uav_motor_fl" contype="0" conaffinity="0" type="cylinder" size="0.018 0.014" pos="0.14 0.195 0.02" mass="0.070" rgba="0.6 0.6 0.65 1"/>
      <geom name="uav_motor_fr" contype="0" conaffinity="0" type="cylinder" size="0.018 0.014" pos="0.14 -0.195 0.02" mass="0.070" rgba="0.6 0.6 0.65 1"/>
      <geom name="uav_motor_rl" contype="0" conaffinity="0" type="cylinder" size="0.018 0.014" pos="-0.14 0.195 0.02" mass="0.070" rgba="0.6 0.6 0.65 1"/>
      <geom name="uav_motor_rr" contype="0" conaffinity="0" type="cylinder" size="0.018 0.014" pos="-0.14 -0.195 0.02" mass="0.070" rgba="0.6 0.6 0.65 1"/>

      <geom name="uav_prop_fl_disc" contype="0" conaffinity="0" type="cylinder" size="0.1016 0.004" pos="0.14 0.195 0.045" mass="0.012" rgba="0.9 0.5 0.1 0.12"/>
      <geom name="uav_prop_fr_disc" contype="0" conaffinity="0" type="cylinder" size="0.1016 0.004" pos="0.14 -0.195 0.045" mass="0.012" rgba="0.9 0.5 0.1 0.12"/>
      <geom name="uav_prop_rl_disc" contype="0" conaffinity="0" type="cylinder" size="0.1016 0.004" pos="-0.14 0.195 0.045" mass="0.012" rgba="0.2 0.2 0.2 0.12"/>
      <geom name="uav_prop_rr_disc" contype="0" conaffinity="0" type="cylinder" size="0.1016 0.004" pos="-0.14 -0.195 0.045" mass="0.012" rgba="0.2 0.2 0.2 0.12"/>
      <!-- Collision proxies of the prop discs: spheres collide analytically with boxes and planes
           (cylinders need MuJoCo's slow general solver); exact sideways, 0.1 m generous upward. -->
      <geom name="uav_prop_fl" type="sphere" size="0.1016" pos="0.14 0.195 0.045" mass="0" group="3" rgba="0 0 0 0"/>
      <geom name="uav_prop_fr" type="sphere" size="0.1016" pos="0.14 -0.195 0.045" mass="0" group="3" rgba="0 0 0 0"/>
      <geom name="uav_prop_rl" type="sphere" size="0.1016" pos="-0.14 0.195 0.045" mass="0" group="3" rgba="0 0 0 0"/>
      <geom name="uav_prop_rr" type="sphere" size="0.1016" pos="-0.14 -0.195 0.045" mass="0" group="3" rgba="0 0 0 0"/>

      <geom name="uav_esc_fl" contype="0" conaffinity="0" type="box" size="0.02 0.012 0.005" pos="0.14 0.12 -0.013" mass="0.025" rgba="0.1 0.3 0.6 1"/>
      <geom name="uav_esc_fr" contype="0" conaffinity="0" type="box" size="0.02 0.012 0.005" pos="0.14 -0.12 -0.013" mass="0.025" rgba="0.1 0.3 0.6 1"/>
      <geom name="uav_esc_rl" contype="0" conaffinity="0" type="box" size="0.02 0.012 0.005" pos="-0.14 0.12 -0.013" mass="0.025" rgba="0.1 0.3 0.6 1"/>
      <geom name="uav_esc_rr" contype="0" conaffinity="0" type="box" size="0.02 0.012 0.005" pos="-0.14 -0.12 -0.013" mass="0.025" rgba="0.1 0.3 0.6 1"/>

      <geom name="uav_leg_fl" type="capsule" fromto="0.10 0.13 -0.02 0.10 0.13 -0.12" size="0.006" mass="0.015" rgba="0.3 0.3 0.3 1"/>
      <geom name="uav_leg_fr" type="capsule" fromto="0.10 -0.13 -0.02 0.10 -0.13 -0.12" size="0.006" mass="0.015" rgba="0.3 0.3 0.3 1"/>
      <geom name="uav_leg_rl" type="capsule" fromto="-0.10 0.13 -0.02 -0.10 0.13 -0.12" size="0.006" mass="0.015" rgba="0.3 0.3 0.3 1"/>
      <geom name="uav_leg_rr" type="capsule" fromto="-0.10 -0.13 -0.02 -0.10 -0.13 -0.12" size="0.006" mass="0.015" rgba="0.3 0.3 0.3 1"/>

      <geom name="uav_servo" type="box" size="0.016 0.018 0.025" pos="0.28 0.062 -0.03" mass="0.055" rgba="0.1 0.1 0.1 1"/>
      <geom name="uav_servo_mount" contype="0" conaffinity="0" type="box" size="0.052 0.012 0.02" pos="0.212 0.062 -0.03" mass="0.030" rgba="0.8 0.8 0.8 1"/>
      <geom name="uav_pixhawk" contype="0" conaffinity="0" type="box" size="0.04 0.025 0.008" pos="0 0 0.01" mass="0.038" rgba="0.9 0.9 0.9 1"/>
      <geom name="uav_nuc" contype="0" conaffinity="0" type="box" size="0.05 0.05 0.012" pos="-0.10 -0.010 0.035" mass="0.250" rgba="0.1 0.5 0.2 1"/>
      <geom name="uav_battery" type="box" size="0.075 0.023 0.018" pos="-0.1275 0 -0.045" mass="0.530" rgba="0.8 0.7 0.1 1"/>
      <geom name="uav_usb2dxl" contype="0" conaffinity="0" type="box" size="0.02 0.012 0.006" pos="0 -0.10 0" mass="0.020" rgba="0.2 0.2 0.7 1"/>
      <geom name="uav_wiring" contype="0" conaffinity="0" type="sphere" size="0.02" pos="0 0 0" mass="0.060" rgba="0.5 0.1 0.1 1"/>

      <site name="uav_rotor_fl" pos="0.14 0.195 0.045"/>
      <site name="uav_rotor_fr" pos="0.14 -0.195 0.045"/>
      <site name="uav_rotor_rl" pos="-0.14 0.195 0.045"/>
      <site name="uav_rotor_rr" pos="-0.14 -0.195 0.045"/>

      <!-- The nodding LiDAR: the hinge is the AX-18A's output shaft. -->
      <body name="uav_lidar" pos="0.28 0 -0.02">
        <!-- Gear friction is in the simulator's servo model; armature: the motor's rotor seen
             through the 254:1 gear. -->
        <joint name="uav_servo" type="hinge" axis="0 1 0" range="-2.618 2.618" limited="true"
               damping="0.0005" armature="0.002"/>
        <geom name="uav_lidar_body" type="box" size="0.030 0.030 0.0435" mass="0.210" rgba="0.95 0.55 0.1 1"/>
        <geom name="uav_lidar_bracket" contype="0" conaffinity="0" type="box" size="0.034 0.036 0.004" pos="0 0 -0.0475" mass="0.040" rgba="0.7 0.7 0.75 1"/>
        <!-- Optical centre: the scan plane is this site's x-y plane. The window sits 23.5 mm above
             the nod axis (20 mm below the housing's top), so with the LiDAR level the plane clears
             the servo beside it, whose top is 15 mm above the axis. -->
        <site name="uav_lidar_optical" pos="0 0 0.0235" size="0.005"/>
      </body>
    </body>
  </worldbody>

  <actuator>
    <!-- Stateless actuators first: MuJoCo requires it. -->
    <motor name="uav_servo" joint="uav_servo" ctrllimited="true" ctrlrange="-3.6 3.6"/>
    <general name="uav_rotor_fl" site="uav_rotor_fl" gear="0 0 1 0 0 0.016" dyntype="filter" dynprm="0.03" ctrllimited="true" ctrlrange="0 10"/>
    <general name="uav_rotor_fr" site="uav_rotor_fr" gear="0 0 1 0 0 -0.016" dyntype="filter" dynprm="0.03" ctrllimited="true" ctrlrange="0 10"/>
    <general name="uav_rotor_rl" site="uav_rotor_rl" gear="0 0 1 0 0 -0.016" dyntype="filter" dynprm="0.03" ctrllimited="true" ctrlrange="0 10"/>
    <general name="uav_rotor_rr" site="uav_rotor_rr" gear="0 0 1 0 0 0.016" dyntype="filter" dynprm="0.03" ctrllimited="true" ctrlrange="0 10"/>
  </actuator>
</mujoco>
