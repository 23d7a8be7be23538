// The SLAM core's sweeps from the same sensor streams, for exporting them raw: the same
// slam::SweepAssembler as slam::Loam's (boundaries at the servo's reversals, points placed with
// the measured servo angle at each step's instant, the airframe's own returns dropped), fed the
// same way (a scan is taken once the IMU covers it, when the SLAM uses the IMU). Nothing is
// motion-compensated.
//
// Fed the same samples in the same order as the SLAM, it gives the SLAM's sweep count (tested
// against slam.json) and its boundaries.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "sensors/sensor_types.h"
#include "slam/loam.h"
#include "slam/sweep_assembler.h"

namespace nodlab::cli {

struct SweepPoint {
  Eigen::Vector3d p_body;  // the return in the body frame at its own instant [m]
  double t_s = 0.0;        // its step's instant
  uint32_t intensity = 0;  // first echo's, 18-bit unitless
};

struct RawSweep {
  int index = 0;
  // The SLAM's boundaries: the servo reversals (or the first scan, or the last point at the end).
  double slam_t0_s = 0.0;
  double slam_t1_s = 0.0;
  // Step 0 of the sweep's first scan and the last step of its last: every point lies within.
  double t_start_s = 0.0;
  double t_end_s = 0.0;
  int scans = 0;
  std::vector<SweepPoint> points;  // time order
};

class SweepSplitter {
 public:
  SweepSplitter(const slam::SlamConfig& config, const sensors::LidarMount& mount);

  void AddImu(const sensors::ImuSample& sample);
  void AddServo(const sensors::ServoSample& sample);
  void AddScan(const sensors::LidarScan& scan);
  // Ends the open sweep at its last point, as slam::Loam::Finish does.
  void Finish();

  // The sweeps completed since the last call, in order.
  std::vector<RawSweep> TakeSweeps();
  // The sweep being filled, once its first scan line is in: its start is then known.
  const RawSweep* open_sweep() const { return open_ && open_->scans > 0 ? &*open_ : nullptr; }

 private:
  void Process();
  void Take(const slam::SweepItem& item);

  slam::SlamConfig config_;
  slam::SweepAssembler assembler_;
  // What slam::ImuSpanCovers needs: the first and last sample time, and how many.
  double imu_first_s_ = 0.0;
  double imu_last_s_ = 0.0;
  size_t imu_count_ = 0;
  std::optional<RawSweep> open_;
  int next_index_ = 0;
  std::vector<RawSweep> done_;
};

}  // namespace nodlab::cli
