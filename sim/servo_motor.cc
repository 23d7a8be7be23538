#include "sim/servo_motor.h"

#include <algorithm>
#include <cmath>

namespace nodlab::sim {
namespace {
constexpr double kFrictionSmoothing_radps = 0.01;
}  // namespace

double ServoMotor::Torque(double goal_rad, double angle_rad, double rate_radps) const {
  const double voltage_fraction =
      std::clamp((goal_rad - angle_rad) / config_.full_voltage_error_rad, -1.0, 1.0);
  // DC motor: torque = stall torque * (applied voltage - back EMF), both as fractions of 12 V.
  const double motor =
      config_.stall_torque_nm * (voltage_fraction - rate_radps / config_.no_load_speed_radps);
  // Friction smoothed over +-0.01 rad/s so the shaft settles instead of chattering at rest.
  return motor - config_.gear_friction_nm * std::tanh(rate_radps / kFrictionSmoothing_radps);
}

double NodGoal(const NodConfig& nod, double t_s) {
  if (!nod.enabled) return 0.0;
  const double width = nod.max_rad - nod.min_rad;
  const double rate = width * nod.sweep_rate_hz;
  // Unfold the back-and-forth into a line that starts as near level as the limits allow.
  const double start = std::clamp(0.0, nod.min_rad, nod.max_rad) - nod.min_rad;
  const double unfolded = std::fmod(start + rate * t_s, 2.0 * width);
  return unfolded < width ? nod.min_rad + unfolded : nod.max_rad - (unfolded - width);
}

}  // namespace nodlab::sim
