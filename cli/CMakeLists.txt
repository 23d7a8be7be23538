# The `nodlab` program: thin wrappers that translate between the command line and the libraries.
add_library(nodlab_cli_lib prepared_run.cc output_folder.cc interrupt_watch.cc run_command.cc bench_command.cc bench_rays.cc bench_slam.cc
            scan_command.cc slam_feed.cc slam_session.cc replay_command.cc map_files.cc metrics_command.cc run_scoring.cc run_gate.cc
            report_command.cc map_accuracy.cc sensor_export.cc
            sweep_splitter.cc)
nodlab_target_options(nodlab_cli_lib)
target_link_libraries(nodlab_cli_lib PUBLIC nodlab_scenario nodlab_sensors nodlab_slam nodlab_sim nodlab_metrics nodlab_report
                      PRIVATE nodlab_io nlohmann_json::nlohmann_json octomap ${PCL_LIBRARIES})
target_include_directories(nodlab_cli_lib PRIVATE ${PCL_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS})

add_executable(nodlab main.cc)
nodlab_target_options(nodlab)
target_link_libraries(nodlab PRIVATE nodlab_cli_lib CLI11::CLI11)
