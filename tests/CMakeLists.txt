# Catch2 tests, one file per concept, run by ctest. They need the nodlab binary for end-to-end
# checks of the command line.
find_package(Catch2 2 REQUIRED)
include(CTest)
include(Catch)

add_executable(nodlab_tests
  test_support.cc
  ray_scene_test.cc
  registration_test.cc
  so3_test.cc
  lidar_odometry_test.cc
  lidar_mapping_test.cc
  mapping_faces_test.cc
  mapping_turn_test.cc
  reversal_vibration_test.cc
  accel_bias_estimator_test.cc
  heading_scale_estimator_test.cc
  accel_filter_test.cc
  atomic_file_test.cc
  config_schema_test.cc
  contact_culler_test.cc
  flight_test.cc
  gnuplot_figure_test.cc
  gyro_scale_model_test.cc
  imu_compensator_test.cc
  imu_model_test.cc
  kd_tree_test.cc
  local_map_test.cc
  loam_flight_test.cc
  metrics_cli_test.cc
  metrics_json_test.cc
  map_thinning_test.cc
  mapping_worker_test.cc
  replay_cli_test.cc
  report_cli_test.cc
  report_html_test.cc
  map_accuracy_test.cc
  point_cloud_file_test.cc
  rotor_mixer_test.cc
  bench_cli_test.cc
  run_cli_test.cc
  scan_cli_test.cc
  scan_timing_test.cc
  scenario_gates_test.cc
  scene_render_test.cc
  scratch_dir_test.cc
  sensor_export_test.cc
  sensor_log_test.cc
  sensor_rig_test.cc
  servo_encoder_test.cc
  servo_motor_test.cc
  slam_frontend_test.cc
  surface_distance_test.cc
  threaded_mapping_test.cc
  trajectory_metrics_test.cc
  trajectory_test.cc
  unseen_velocity_test.cc
  tum_trajectory_test.cc
  utm30lx_model_test.cc
  voxel_map_test.cc
  vehicle_test.cc
  world_model_test.cc
)
nodlab_target_options(nodlab_tests)
target_compile_definitions(nodlab_tests PRIVATE
  NODLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  NODLAB_BINARY="$<TARGET_FILE:nodlab>")
target_link_libraries(nodlab_tests PRIVATE nodlab_cli_lib nodlab_scenario nodlab_sensors nodlab_slam nodlab_sim
                      nodlab_metrics nodlab_report nodlab_io PkgConfig::STB nlohmann_json::nlohmann_json
                      octomap Catch2::Catch2WithMain)
target_include_directories(nodlab_tests PRIVATE ${OCTOMAP_INCLUDE_DIRS})
add_dependencies(nodlab_tests nodlab)
catch_discover_tests(nodlab_tests)
