// The SLAM core attached to a run: the sensor rig's streams go into LOAM as they are measured,
// the estimate is streamed to estimate.tum, and slam.json records what the core counted and
// logged. In lockstep, mapping runs synchronously, so every file but timing.json (and the cost
// keys of metrics.json, which include this session's CPU time) is the same from run to run.
#pragma once

#include <memory>
#include <string>

#include "cli/map_files.h"
#include "cli/sensor_export.h"
#include "cli/worker_cpu_clock.h"
#include "metrics/tum_trajectory.h"
#include "scenarios/scenario.h"
#include "sensors/sensor_rig.h"
#include "sim/simulation.h"
#include "slam/loam.h"

namespace nodlab::cli {

class SlamSession {
 public:
  // Attaches to a simulation that has not stepped yet; writes out_dir/estimate.tum, and
  // out_dir/export/ when the scenario's output.export is set.
  SlamSession(const scenario::Scenario& scenario, const sim::Simulation& sim,
              const std::string& out_dir);

  void Observe(const sim::Simulation& sim);
  // Ends the last sweep, closes estimate.tum and writes slam.json, map.pcd (the registered feature
  // map) and map.bt (the OctoMap, unless its resolution is 0).
  void Finish(const std::string& out_dir);
  const slam::Loam& loam() const { return *loam_; }
  // CPU time spent inside the SLAM core so far [s]: the caller's thread in construction, every
  // call that feeds it or takes its output, and Finish; in the threaded mode, plus the mapping
  // worker's thread in each mapping job (a job in flight counts once it ends, so all of it after
  // Finish). Not the sensors, the files or the OctoMap.
  double slam_cpu_s() const { return slam_cpu_s_ + worker_cpu_.total_s(); }
  const sensors::SensorRig& rig() const { return rig_; }
  // Sweeps written to export/, or -1 without an export.
  int exported_sweeps() const { return export_ ? export_->sweeps_written() : -1; }

 private:
  void Write(const std::vector<slam::PoseEstimate>& poses);

  sensors::SensorRig rig_;
  WorkerCpuClock worker_cpu_;  // before loam_: its worker reports here until it is gone
  std::unique_ptr<slam::Loam> loam_;
  metrics::TumWriter estimate_;
  std::unique_ptr<OccupancyMap> occupancy_;
  std::unique_ptr<SensorExport> export_;
  double written_until_s_ = -1.0;
  double slam_cpu_s_ = 0.0;  // the caller's thread
};

}  // namespace nodlab::cli
