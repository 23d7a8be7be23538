cmake_minimum_required(VERSION 3.25)
project(nodlab VERSION 0.1.0 LANGUAGES C CXX)

# Release with assertions kept on: invariants are checked in the build that CI and users run.
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2" CACHE STRING "Release flags without -DNDEBUG" FORCE)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(NodlabTarget)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(mujoco 2.2 REQUIRED)
find_package(embree 3.13 REQUIRED)
# Only the parts of PCL the map files need: without COMPONENTS it drags in VTK and Qt.
find_package(PCL 1.13 REQUIRED COMPONENTS common io)
find_package(octomap 1.9 REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(slam)
add_subdirectory(sim)
add_subdirectory(sensors)
add_subdirectory(scenarios)
add_subdirectory(metrics)
add_subdirectory(cli)

option(NODLAB_BUILD_TESTS "Build the Catch2 test suite" ON)
if(NODLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
