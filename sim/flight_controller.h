// Geometric tracking controller on SE(3) (Lee, Leok & McClamroch, CDC 2010) with a position
// integrator, the kind of controller an autopilot runs: position and velocity errors give a thrust
// vector, the thrust vector and the reference yaw give a desired attitude, and the attitude and
// rate errors give body torques. The allocation to the four rotors is RotorMixer's job.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/trajectory.h"

namespace nodlab::sim {

struct ControllerConfig {
  // Natural frequency and damping of the translational loop [rad/s], [-].
  double position_bandwidth_radps = 2.5;
  double position_damping = 1.0;
  // Integral gain on position error [1/s^3]; removes steady offsets (servo reaction, CG offset).
  double position_integral_gain = 1.0;
  // Natural frequency and damping of the attitude loop [rad/s], [-].
  double attitude_bandwidth_radps = 20.0;
  double attitude_damping = 0.9;
  // Tilt limit of the commanded thrust direction [rad].
  double max_tilt_rad = 0.6;
};

// What the controller needs to know of the airframe.
struct RigidBodyParams {
  double mass_kg = 1.0;
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Identity();  // about the COM, body axes
  double gravity_mps2 = 9.81;
};

struct VehicleState {
  Eigen::Vector3d p_world_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_world_mps = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_world_body = Eigen::Quaterniond::Identity();
  Eigen::Vector3d w_body_radps = Eigen::Vector3d::Zero();
};

struct Wrench {
  double thrust_n = 0.0;  // along body +z
  Eigen::Vector3d torque_body_nm = Eigen::Vector3d::Zero();
};

class FlightController {
 public:
  FlightController(const ControllerConfig& config, const RigidBodyParams& body);

  Wrench Update(const Reference& ref, const VehicleState& state, double dt_s);
  void Reset() { position_error_integral_.setZero(); }

 private:
  Eigen::Vector3d DesiredAcceleration(const Reference& ref, const VehicleState& state, double dt_s);

  ControllerConfig config_;
  RigidBodyParams body_;
  Eigen::Vector3d position_error_integral_ = Eigen::Vector3d::Zero();
};

}  // namespace nodlab::sim
