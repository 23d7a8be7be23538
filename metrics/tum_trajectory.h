// Trajectories in the TUM RGB-D format, one pose per line: "t x y z qx qy qz qw" (time [s],
// position [m], unit quaternion of the body frame in the world frame, scalar last).
#pragma once

#include <cstdio>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace nodlab::metrics {

// Streams poses to a file as they come, so a run that stops early keeps what it has.
class TumWriter {
 public:
  // Throws std::runtime_error naming the file if it cannot be created.
  explicit TumWriter(const std::string& path);
  ~TumWriter();
  TumWriter(const TumWriter&) = delete;
  TumWriter& operator=(const TumWriter&) = delete;

  void Write(double t_s, const Eigen::Vector3d& p_m, const Eigen::Quaterniond& q);
  // Flushes and closes; throws if anything failed to reach the disk.
  void Close();

 private:
  std::string path_;
  std::FILE* file_;
};

}  // namespace nodlab::metrics
