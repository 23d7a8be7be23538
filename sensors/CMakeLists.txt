# The data types the sensors give: plain structs on Eigen only, shared with the SLAM core and the
# HIL drivers, which must not link the simulated sensors.
add_library(nodlab_sensor_types INTERFACE)
target_include_directories(nodlab_sensor_types INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(nodlab_sensor_types INTERFACE Eigen3::Eigen)

# The simulated sensors: Embree ray casting of the UTM-30LX, the servo encoder and the IMU.
add_library(nodlab_sensors
  embree_scene.cc
  geom_closest.cc
  geom_intersect.cc
  imu_model.cc
  lidar_mount.cc
  motion_history.cc
  ray_scene.cc
  reversal_vibration.cc
  scene_geometry.cc
  sensed_world.cc
  sensor_rig.cc
  servo_encoder.cc
  surface_distance.cc
  utm30lx_model.cc
)
nodlab_target_options(nodlab_sensors)
target_link_libraries(nodlab_sensors PUBLIC nodlab_sensor_types nodlab_sim mujoco::mujoco
                      Eigen3::Eigen PRIVATE embree)
