// The fixed-step lockstep loop: each Step() samples the reference, runs the flight controller and
// the servo, advances MuJoCo by one timestep and checks contacts. Nothing reads a clock, and every
// input is part of the FlightSetup, so the same setup gives the same trajectory bit for bit.
#pragma once

#include <memory>
#include <optional>

#include <mujoco/mujoco.h>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/collision_monitor.h"
#include "sim/contact_culler.h"
#include "sim/flight_controller.h"
#include "sim/mission.h"
#include "sim/rotor_mixer.h"
#include "sim/route_check.h"
#include "sim/servo_motor.h"
#include "sim/trajectory.h"
#include "sim/vehicle.h"
#include "sim/world_model.h"

namespace nodlab::sim {

struct SimConfig {
  // Physics timestep [s]; the controller and servo run at the same rate.
  double timestep_s = 0.001;
  // Contacts with the take-off surface within this radius of the take-off point are a landing,
  // anything else a crash [m].
  double landing_radius_m = 0.5;
  // How long past the planned mission end the vehicle may take to land before the run fails [s].
  double time_margin_s = 30.0;
  // How long the vehicle stays on the spot after touchdown before the run ends [s].
  double after_landing_s = 1.0;
};

struct FlightSetup {
  MissionConfig mission;
  SimConfig sim;
  ControllerConfig controller;
  ServoMotorConfig servo;
  NodConfig nod;
  VehicleEnvelope envelope;
};

enum class FlightStatus { kFlying, kLanded, kCrashed, kTimedOut };

// What the vehicle actually did, from the simulated truth.
struct FlightStats {
  double path_length_m = 0.0;
  double max_speed_mps = 0.0;         // horizontal
  double max_turn_rate_radps = 0.0;   // about world z
  double max_tracking_error_m = 0.0;  // while airborne
  double landing_error_m = 0.0;       // horizontal distance from the take-off point at the end
};

struct BodyPose {
  Eigen::Vector3d p_world_m;
  Eigen::Quaterniond q_world_body;
};

class Simulation {
 public:
  // Throws SimError (RouteError for an obstructed route) before anything is simulated.
  Simulation(const WorldModel& world, const FlightSetup& setup);

  void Step();
  FlightStatus status() const { return status_; }
  bool running() const { return status_ == FlightStatus::kFlying; }
  const std::optional<Contact>& crash() const { return crash_; }
  int64_t step_count() const { return steps_; }
  double time_s() const { return static_cast<double>(steps_) * timestep_s_; }
  BodyPose body_pose() const;
  double servo_angle_rad() const { return data_->qpos[vehicle_.servo_qpos_adr]; }
  const FlightStats& stats() const { return stats_; }
  const Trajectory& trajectory() const { return *trajectory_; }
  const VehicleLayout& vehicle() const { return vehicle_; }
  const mjModel* model() const { return model_.get(); }
  const mjData* data() const { return data_.get(); }

 private:
  VehicleState ReadState() const;
  void ApplyControls(const Reference& ref, const VehicleState& state);
  void UpdateStats(const Reference& ref);
  void UpdateStatus(const Reference& ref);

  FlightSetup setup_;
  std::unique_ptr<mjModel, void (*)(mjModel*)> model_;
  std::unique_ptr<mjData, void (*)(mjData*)> data_;
  VehicleLayout vehicle_;
  double timestep_s_;
  std::unique_ptr<Trajectory> trajectory_;
  std::unique_ptr<CollisionMonitor> monitor_;
  std::unique_ptr<ContactCuller> culler_;
  FlightController controller_;
  std::unique_ptr<RotorMixer> mixer_;
  ServoMotor servo_;
  LandingSpot spot_;
  FlightStatus status_ = FlightStatus::kFlying;
  std::optional<Contact> crash_;
  std::optional<int64_t> touchdown_step_;
  int64_t steps_ = 0;
  Eigen::Vector3d last_position_m_;
  VehicleState state_;  // after the latest step, which is the input of the next one
  FlightStats stats_;
};

const char* FlightStatusName(FlightStatus status);

}  // namespace nodlab::sim
