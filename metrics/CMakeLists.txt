# Trajectory files and, as they grow, drift metrics against ground truth and reports.
add_library(nodlab_metrics tum_trajectory.cc)
nodlab_target_options(nodlab_metrics)
target_link_libraries(nodlab_metrics PUBLIC Eigen3::Eigen)

add_subdirectory(report)
