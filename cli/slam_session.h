// The SLAM core attached to a run: the sensor rig's streams go into LOAM as they are measured
// (SlamFeed), and, when the scenario asks, to export/ and to the sensor log sensors.nlog. In
// lockstep, mapping runs synchronously, so every file but timing.json (and the cost keys of
// metrics.json, which include this session's CPU time) is the same from run to run.
#pragma once

#include <memory>
#include <string>

#include "cli/sensor_export.h"
#include "cli/slam_feed.h"
#include "io/sensor_log_writer.h"
#include "scenarios/scenario.h"
#include "sensors/sensor_rig.h"
#include "sim/simulation.h"

namespace nodlab::cli {

class SlamSession {
 public:
  // Attaches to a simulation that has not stepped yet; writes out_dir/estimate.tum, and
  // out_dir/export/ and out_dir/sensors.nlog when the scenario's output.export and output.record
  // are set.
  SlamSession(const scenario::Scenario& scenario, const sim::Simulation& sim,
              const std::string& out_dir);

  void Observe(const sim::Simulation& sim);
  // Ends the last sweep and writes the SLAM's files (SlamFeed::Finish); completes the export and
  // the log.
  void Finish(const std::string& out_dir);
  const SlamFeed& feed() const { return *feed_; }
  const slam::Loam& loam() const { return feed_->loam(); }
  double slam_cpu_s() const { return feed_->slam_cpu_s(); }
  const sensors::SensorRig& rig() const { return rig_; }
  // Sweeps written to export/, or -1 without an export.
  int exported_sweeps() const { return export_ ? export_->sweeps_written() : -1; }
  bool recording() const { return log_ != nullptr; }

 private:
  sensors::SensorRig rig_;
  std::unique_ptr<SlamFeed> feed_;
  std::unique_ptr<SensorExport> export_;
  std::unique_ptr<io::SensorLogWriter> log_;
};

}  // namespace nodlab::cli
