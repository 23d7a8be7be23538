// Trajectories in the TUM RGB-D format, one pose per line: "t x y z qx qy qz qw" (time [s],
// position [m], unit quaternion of the body frame in the world frame, scalar last).
#pragma once

#include <cstdio>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "metrics/trajectory.h"

namespace nodlab::metrics {

// Reads a TUM file: '#' comment lines and blank lines are skipped, quaternions are normalised.
// Throws TrajectoryError "FILE:LINE: what is wrong" for a line without exactly eight numbers, a
// number that is not finite, a time not after the previous one or a zero quaternion; "FILE: ..."
// for a file that cannot be opened or holds no pose.
Trajectory ReadTum(const std::string& path);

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
