// `nodlab run --export`: the sensor data the SLAM core sees, written for other SLAM systems
// (KISS-ICP, FAST-LIO2) to run on exactly the same data, with the true LiDAR poses to score them.
// DIR/export/ holds:
//   sweeps/NNNNNN.pcd        one per SLAM sweep (a half-nod between servo reversals): binary PCD,
//                            float32 fields x y z intensity t; raw points (no motion
//                            compensation, airframe returns dropped as the SLAM drops them) in
//                            the lidar_base frame; t = seconds since the sweep's t_start_s
//   sweeps.csv               index,file,t_start_s,t_end_s,points,slam_t0_s,slam_t1_s
//   lidar_poses_true.tum     true T_world_lidar_base at each sweep's t_start_s (TUM: t x y z qx
//                            qy qz qw); lidar_poses_true_end.tum the same at t_end_s
//   imu.csv, servo.csv       every IMU and encoder sample the SLAM gets, as it gets them
//   extrinsics.json          T_body_lidar_base, the servo axis, the encoder latency
//   README.md                these conventions (export_readme.h)
// lidar_base is the LiDAR's optical frame at servo angle 0, fixed on the airframe.
//
// Files are streamed as the run goes, each kept whole: a sweep's PCD is written under a temporary
// name and renamed, and the CSV and TUM rows reach their files together at each sweep's end, so
// a run that stops early keeps whole files up to its last sweep. The bytes depend only on the
// scenario and seed.
#pragma once

#include <memory>
#include <string>

#include "scenarios/scenario.h"
#include "sensors/sensor_rig.h"
#include "sim/simulation.h"

namespace nodlab::cli {

class SensorExport {
 public:
  // Attaches to a simulation that has not stepped yet; creates dir and its files. Throws
  // std::runtime_error naming a file that cannot be written.
  SensorExport(const std::string& dir, const scenario::Scenario& scenario,
               const sensors::LidarMount& mount, const sim::Simulation& sim);
  ~SensorExport();

  // After each physics step, before the streams measured up to it: records the true motion.
  void ObserveTruth(const sim::Simulation& sim);
  // The streams the SLAM gets, in the order it gets them (IMU, encoder, scans).
  void Add(const sensors::SensorStreams& streams);
  // Ends the last sweep as the SLAM does and completes every file.
  void Finish();
  int sweeps_written() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace nodlab::cli
