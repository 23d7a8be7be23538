// One LiDAR scan turned into 3D points on the airframe: each step's range placed with the servo
// angle at that step's own instant and the mount's calibration. A scan is one of LOAM's scan
// lines; the points keep their step, range and time for feature extraction and de-skewing.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "sensors/sensor_types.h"
#include "slam/servo_track.h"

namespace nodlab::slam {

struct ScanPoint {
  Eigen::Vector3d p_body;  // where the return was, in the body frame at the point's instant [m]
  Eigen::Vector2d p_scan;  // the same return in the scan plane (the sensor's x, y), for eq. (1) [m]
  double t_s = 0.0;
  float range_m = 0.0f;
  int step = 0;
};

struct ScanLine {
  double t_s = 0.0;               // step 0's instant
  Eigen::Vector3d origin_body;    // the optical centre at mid-scan, body frame
  std::vector<ScanPoint> points;  // returns only, in step order
};

struct AssemblyConfig {
  // Returns inside this body-frame box are the airframe itself (arms, props, legs, servo) [m].
  Eigen::Vector3d self_box_min_m{-0.40, -0.40, -0.20};
  Eigen::Vector3d self_box_max_m{0.40, 0.40, 0.15};
  // Returns nearer than this are dropped whatever their direction [m].
  double min_range_m = 0.3;
};

// The unit direction of every step's beam in the scan plane, made once rather than a sine and a
// cosine per return.
class BeamDirections {
 public:
  BeamDirections();
  // Asserts 0 <= step < Utm30lx::kStepsPerRevolution.
  const Eigen::Vector2d& operator[](int step) const;

 private:
  std::vector<Eigen::Vector2d> unit_;
};

// Nullopt while the servo track does not yet cover the scan.
std::optional<ScanLine> AssembleScanLine(const sensors::LidarScan& scan, const ServoTrack& servo,
                                         const sensors::LidarMount& mount,
                                         const BeamDirections& beams, const AssemblyConfig& config);

}  // namespace nodlab::slam
