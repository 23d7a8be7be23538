# Scenario files (*.yaml here) and the strict loader that turns them into the systems' configs.
add_library(nodlab_scenario config_schema.cc scenario.cc)
nodlab_target_options(nodlab_scenario)
target_compile_definitions(nodlab_scenario PRIVATE NODLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(nodlab_scenario PUBLIC nodlab_sim nodlab_sensors nodlab_slam Eigen3::Eigen PRIVATE yaml-cpp)
