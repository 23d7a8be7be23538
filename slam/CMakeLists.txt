# The flight core: LOAM with the IMU compensator. It must never link MuJoCo, Embree, OSMesa, the
# simulator or network code: the same library runs on recorded logs and on the UAV. Time comes
# with the data; nothing here reads a clock.
find_package(nanoflann REQUIRED)
find_package(Threads REQUIRED)
add_library(nodlab_slam
  accel_bias_estimator.cc
  accel_filter.cc
  feature_extractor.cc
  heading_scale_estimator.cc
  imu_compensator.cc
  kd_tree.cc
  lidar_mapping.cc
  lidar_odometry.cc
  local_map.cc
  loam.cc
  map_lookup.cc
  mapping_job.cc
  mapping_worker.cc
  registration.cc
  scan_line.cc
  servo_track.cc
  sweep_assembler.cc
  sweep_detector.cc
  unseen_velocity.cc
  voxel_map.cc
)
nodlab_target_options(nodlab_slam)
# The core runs its residuals and neighbour searches millions of times per flight minute: -O3
# inlines and vectorises them (13% fewer instructions, outputs byte-identical to -O2).
target_compile_options(nodlab_slam PRIVATE -O3)
target_link_libraries(nodlab_slam PUBLIC nodlab_sensor_types Eigen3::Eigen
                      PRIVATE nanoflann::nanoflann Threads::Threads)
