// The airframe's structural mode that the servo's nod reversals excite (issue 3 of the paper: at
// each reversal the accelerometer sees a burst the hardware could not damp, repeating at the
// sweep rate). The gear backlash knocks at every reversal whichever the direction, so the mode is
// driven by the rectified servo angular acceleration: the bursts all have one sign and their
// spectrum has lines at the reversal (sweep) frequency and its harmonics, shaped by the mode.
//
//   q'' + 2 zeta w q' + w^2 q = |d(servo rate)/dt|,    a_body = direction * gain * w * q / P
//
// P = exp(-zeta / sqrt(1 - zeta^2) * atan2(sqrt(1 - zeta^2), zeta)) is the first peak of w * q
// after a unit impulse, so a rate change of dw (rad/s) applied within one step rings with a first
// peak of exactly gain * dw [m/s^2] in continuous time (P = 0.925 at zeta = 0.05).
#pragma once

#include <optional>

#include <Eigen/Core>

namespace nodlab::sensors {

struct VibrationConfig {
  // Whether reversals shake the airframe; when false Step returns zero.
  bool enabled = true;
  // Undamped natural frequency of the mode [Hz] (assumed: first bending mode of a 600 mm carbon
  // H-frame with the LiDAR mount; must be > 0).
  double frequency_hz = 30.0;
  // Damping ratio zeta, in [0, 1) (assumed: lightly damped carbon structure).
  double damping_ratio = 0.05;
  // First burst peak per rad/s of servo rate change [m/s^2 per rad/s]. The default +-90 deg nod
  // at 1 sweep/s reverses from +pi to -pi rad/s, dw = 2 pi, so it gives bursts of about 1.9 m/s^2.
  double gain_mps2_per_radps = 0.3;
  // Direction of the disturbance in the body frame (FLU); normalised on construction. The nod
  // reaction about body y bends the frame in the x-z plane.
  Eigen::Vector3d direction_body{0.6, 0.0, 0.8};
};

class ReversalVibration {
 public:
  // Throws std::invalid_argument, naming the field, for a configuration outside the ranges above.
  explicit ReversalVibration(const VibrationConfig& config);

  // Advances the mode over one physics step of dt_s > 0 [s] whose servo rate is servo_rate_radps,
  // and returns the acceleration disturbance at the end of the step, body frame [m/s^2]. The
  // change of rate since the previous call (zero on the first) acts as an impulse at the start
  // of the step; the mode is then propagated in closed form, so any dt is exact.
  Eigen::Vector3d Step(double servo_rate_radps, double dt_s);

  const VibrationConfig& config() const { return config_; }

 private:
  VibrationConfig config_;
  Eigen::Vector3d direction_body_;  // unit
  double omega_radps_ = 0.0;
  double output_scale_ = 0.0;  // gain * w / P
  double mode_rad_ = 0.0;      // q
  double mode_rate_radps_ = 0.0;
  std::optional<double> previous_rate_radps_;
};

}  // namespace nodlab::sensors
