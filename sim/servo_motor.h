// The Dynamixel AX-18A as the physics sees it: a DC gear motor whose torque falls linearly with
// speed (stall torque at rest, zero at no-load speed), driven by a proportional position loop
// that saturates at full voltage. Speed and torque limits therefore arise as on the real servo,
// and the torque it applies to the LiDAR reacts on the airframe through the hinge.
#pragma once

#include <cmath>

namespace nodlab::sim {

struct ServoMotorConfig {
  // Stall torque at 12 V [N m] (AX-18A datasheet: 1.8 N m).
  double stall_torque_nm = 1.8;
  // No-load speed at 12 V [rad/s] (AX-18A datasheet: 97 rpm).
  double no_load_speed_radps = 97.0 * 2.0 * M_PI / 60.0;
  // Position error at which the servo's loop applies full voltage [rad] (a compliance slope of
  // about 3 degrees, the AX series' default of 32 steps).
  double full_voltage_error_rad = 0.05;
  // Coulomb friction of the gear train [N m]. Modelled here rather than as MuJoCo frictionloss,
  // which would add a constraint to solve at every step and cost a third of the step time.
  double gear_friction_nm = 0.002;
};

class ServoMotor {
 public:
  explicit ServoMotor(const ServoMotorConfig& config) : config_(config) {}

  // Shaft torque [N m] for a goal angle, given the shaft's angle and rate.
  double Torque(double goal_rad, double angle_rad, double rate_radps) const;
  const ServoMotorConfig& config() const { return config_; }

 private:
  ServoMotorConfig config_;
};

// The nodding pattern: the goal angle sweeps back and forth between the limits at constant rate
// (the AX-18A's moving-speed register), starting level (or at the nearest limit) and rising. One
// sweep is one half-nod.
struct NodConfig {
  // Whether the servo nods; when false it holds the LiDAR level.
  bool enabled = true;
  // Lower and upper nod limits [rad] (about the body y axis; positive tilts the beam down).
  double min_rad = -M_PI / 2.0;
  double max_rad = M_PI / 2.0;
  // Sweeps (half-nods, limit to limit) per second [Hz]; the paper nods at 1 Hz.
  double sweep_rate_hz = 1.0;
};

double NodGoal(const NodConfig& nod, double t_s);

}  // namespace nodlab::sim
