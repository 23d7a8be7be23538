# The drift report: reads a finished run's files, plots with gnuplot (a subprocess, svg terminal),
# renders the vehicle at take-off off-screen (MuJoCo + OSMesa) and writes one self-contained HTML.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET GLOBAL osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET GLOBAL stb)

add_library(nodlab_report
  base64.cc
  drift_report.cc
  error_figures.cc
  gnuplot_figure.cc
  map_figures.cc
  map_thinning.cc
  plot_support.cc
  report_html.cc
  run_folder.cc
  scene_render.cc
  summary_table.cc)
nodlab_target_options(nodlab_report)
# nodlab_metrics public: run_folder.h holds its poses (metrics/trajectory.h) and metrics.json
# (metrics/run_metrics.h), both read by it. nodlab_io reads map.pcd and writes the page whole.
target_link_libraries(nodlab_report
  PUBLIC nodlab_metrics Eigen3::Eigen mujoco::mujoco
  PRIVATE nodlab_io nodlab_scenario nodlab_sim nlohmann_json::nlohmann_json
          PkgConfig::STB ${CMAKE_DL_LIBS})
# OSMesa's header only: the library is opened at render time (scene_render.cc says why).
target_include_directories(nodlab_report PRIVATE ${OSMESA_INCLUDE_DIRS})
