// The UAV's sensors attached to the simulation: after every physics step the rig records the
// airframe's and servo's motion and emits each measurement whose instant has passed. A LiDAR scan
// is cast once the physics has run past its last step, each step from the pose interpolated at
// that step's own instant; the encoder latches the servo angle at each poll; the IMU integrates
// the true specific force and rate plus the reversal vibration.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "sensors/imu_model.h"
#include "sensors/motion_history.h"
#include "sensors/reversal_vibration.h"
#include "sensors/sensed_world.h"
#include "sensors/sensor_types.h"
#include "sensors/servo_encoder.h"
#include "sensors/utm30lx_model.h"
#include "sim/simulation.h"

namespace nodlab::sensors {

struct SensorConfig {
  LidarConfig lidar;
  EncoderConfig encoder;
  ImuConfig imu;
  VibrationConfig vibration;
  // Whether the LiDAR sees the vehicle's own airframe (self-returns).
  bool lidar_sees_airframe = true;
};

class SensorRig {
 public:
  // Attaches to a simulation that has not stepped yet; seed derives every sensor's noise.
  SensorRig(const sim::Simulation& sim, const SensorConfig& config, uint64_t seed);

  // Call after each Simulation::Step.
  void Observe(const sim::Simulation& sim);
  // Moves out what was measured so far.
  SensorStreams Drain();

  const LidarMount& mount() const { return mount_; }
  const SensedWorld& sensed_world() const { return *world_; }
  uint64_t rays_cast() const { return lidar_.rays_cast(); }

 private:
  MotionSample Sample(const sim::Simulation& sim) const;
  void ObserveImu(const sim::Simulation& sim, const MotionSample& now);
  void EmitDue();

  SensorConfig config_;
  LidarMount mount_;
  std::unique_ptr<SensedWorld> world_;
  Utm30lxModel lidar_;
  ServoEncoder encoder_;
  ImuModel imu_;
  ReversalVibration vibration_;
  MotionHistory history_;
  Eigen::Vector3d gravity_world_mps2_;
  Eigen::Vector3d previous_v_world_mps_ = Eigen::Vector3d::Zero();
  MotionSample previous_;
  uint64_t next_scan_ = 0;
  uint64_t next_poll_ = 0;
  std::vector<BeamOrigin> origins_;  // reused per scan
  SensorStreams out_;
};

// The LiDAR's pose at each step of a scan starting at t_start_s, from the recorded motion.
void ScanOrigins(const MotionHistory& history, const LidarMount& mount, double t_start_s,
                 std::vector<BeamOrigin>* origins);

}  // namespace nodlab::sensors
