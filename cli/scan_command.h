// `nodlab scan WORLD --lidar-pose X Y Z ROLL PITCH YAW`: one UTM-30LX scan of a world from a
// given pose of the optical centre, printed as `step angle_rad range_m intensity` lines. The
// quickest check of what the sensor sees from a place.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace nodlab::cli {

struct ScanOptions {
  std::string world;
  // x y z [m], roll pitch yaw [rad]; R = Rz(yaw) Ry(pitch) Rx(roll).
  std::array<double, 6> lidar_pose{0, 0, 1, 0, 0, 0};
  bool no_noise = false;
  uint64_t seed = 1;
};

// Throws InputError for a missing or invalid world.
int ScanWorld(const ScanOptions& options);

}  // namespace nodlab::cli
