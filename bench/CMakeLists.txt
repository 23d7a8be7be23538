# Benchmark executables for decisions the figures must back: nanoflann against PCL's FLANN
# k-d tree for the SLAM core's neighbour searches.
find_package(PCL 1.13 REQUIRED COMPONENTS common kdtree)
add_executable(nodlab_kdtree_bench kd_tree_bench.cc)
nodlab_target_options(nodlab_kdtree_bench)
target_include_directories(nodlab_kdtree_bench PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(nodlab_kdtree_bench PRIVATE nodlab_slam ${PCL_LIBRARIES})
