// One sweep's mapping as a unit of work: what the sweep's end hands over (the de-skewed
// features, the start pose, the odometry's guess and the motion prior) and what mapping gives
// back (the registered motion, the sweep projected to its end, the end pose). In lockstep the
// job runs at once on the caller's thread; in the threaded real-time mode it runs on a worker
// while odometry goes on with the next sweep, as in LOAM.
#pragma once

#include "slam/imu_compensator.h"
#include "slam/lidar_mapping.h"
#include "slam/lidar_odometry.h"

namespace nodlab::slam {

struct MappingJob {
  // Given.
  SweepFeatures deskewed;  // the less-sharp and less-flat sets (DeskewFor::kMapping)
  double t0_s = 0.0, t1_s = 0.0;
  Pose3 T_world_start = Pose3::Identity();
  Vector6d guess = Vector6d::Zero();
  MotionPrior prior;
  // How the prior's translation would change per m/s^2 more of the bias estimate [s^2].
  Eigen::Matrix3d prior_per_bias = Eigen::Matrix3d::Zero();
  ImuSweep imu;
  // Found.
  Vector12d ex = Vector12d::Zero();  // start correction e, then motion x
  MappingReport report;
  Pose3 T_world_end = Pose3::Identity();
  ProjectedSweep projected;
};

// Registers the job's sweep to the map, then adds it to the map. Touches nothing but the job and
// the mapping, so it may run on another thread while no one else uses that mapping.
void RunMappingJob(LidarMapping& mapping, MappingJob* job);

}  // namespace nodlab::slam
