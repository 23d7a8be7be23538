# The flight core. It must never link MuJoCo, Embree, OSMesa, the simulator or network code:
# the same library runs on recorded logs and on the UAV. Only Eigen (and later PCL, nanoflann,
# OctoMap) may be added here.
add_library(nodlab_slam INTERFACE)
target_include_directories(nodlab_slam INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(nodlab_slam INTERFACE Eigen3::Eigen)
