# Trajectory files and drift metrics against ground truth: pure computation on trajectories, no
# simulator or sensor code.
add_library(nodlab_metrics
  tum_trajectory.cc
  trajectory.cc
  pose_matching.cc
  absolute_error.cc
  relative_error.cc
  flight_figures.cc
  trajectory_metrics.cc
  metrics_json.cc
)
nodlab_target_options(nodlab_metrics)
# nlohmann-json public: metrics_json.h names nlohmann::json (through the light json_fwd.hpp).
target_link_libraries(nodlab_metrics PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)

add_subdirectory(report)
