# Files written whole (temporary name, then rename), the run's PCD point clouds and the sensor log
# (.nlog): shared by the command line and the drift report, and by neither's logic.
add_library(nodlab_io atomic_file.cc point_cloud_file.cc sensor_log_format.cc sensor_log_reader.cc
            sensor_log_writer.cc)
nodlab_target_options(nodlab_io)
# PCL public for pcl_cloud_writer.h, the template for a caller's own point type.
target_link_libraries(nodlab_io PUBLIC nodlab_sensor_types Eigen3::Eigen ${PCL_LIBRARIES}
                      PRIVATE ZLIB::ZLIB nlohmann_json::nlohmann_json)
target_include_directories(nodlab_io PUBLIC ${PCL_INCLUDE_DIRS})
