// The SLAM core fed with sensor streams, and the files it writes: estimate.tum as the poses come,
// then slam.json (what the core counted and logged), map.pcd (the registered feature map) and
// map.bt (the OctoMap). Knows nothing of where the streams come from: a simulated run's sensor
// rig (SlamSession) or a recorded log (`nodlab replay`) feed it the same way.
#pragma once

#include <memory>
#include <string>

#include "cli/map_files.h"
#include "cli/worker_cpu_clock.h"
#include "metrics/tum_trajectory.h"
#include "scenarios/scenario.h"
#include "slam/loam.h"

namespace nodlab::cli {

class SlamFeed {
 public:
  // Starts the core at the given pose, which is estimate.tum's first row, so the estimate shares
  // the ground truth's frame; out_dir receives the files.
  SlamFeed(const scenario::Scenario& scenario, const sensors::LidarMount& mount, double t_start_s,
           const slam::Pose3& T_world_body_start, const std::string& out_dir);

  // The samples in the order the core takes them (IMU, encoder, scans).
  void Add(const sensors::SensorStreams& streams);
  // Ends the last sweep, closes estimate.tum and writes slam.json, map.pcd and map.bt (unless the
  // OctoMap's resolution is 0).
  void Finish(const std::string& out_dir);

  const slam::Loam& loam() const { return *loam_; }
  // CPU time spent inside the SLAM core so far [s]: the caller's thread in construction, every
  // call that feeds it or takes its output, and Finish; in the threaded mode, plus the mapping
  // worker's thread in each mapping job (a job in flight counts once it ends, so all of it after
  // Finish). Not the sensors, the files or the OctoMap.
  double slam_cpu_s() const { return slam_cpu_s_ + worker_cpu_.total_s(); }
  // The one-line summary of what the core counted, as `nodlab run` and `nodlab replay` print it.
  std::string SummaryLine() const;

 private:
  void Write(const std::vector<slam::PoseEstimate>& poses);

  WorkerCpuClock worker_cpu_;  // before loam_: its worker reports here until it is gone
  std::unique_ptr<slam::Loam> loam_;
  metrics::TumWriter estimate_;
  std::unique_ptr<OccupancyMap> occupancy_;
  double written_until_s_ = -1.0;
  double slam_cpu_s_ = 0.0;  // the caller's thread
};

}  // namespace nodlab::cli
