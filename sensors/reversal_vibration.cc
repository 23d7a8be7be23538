#include "sensors/reversal_vibration.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace nodlab::sensors {
namespace {

void Require(bool ok, const std::string& field, const std::string& rule) {
  if (!ok) throw std::invalid_argument("VibrationConfig." + field + " must be " + rule);
}

// First peak of w * q(t) after a unit impulse on q' (see the header).
double FirstPeakFactor(double zeta) {
  const double root = std::sqrt(1.0 - zeta * zeta);
  return std::exp(-zeta / root * std::atan2(root, zeta));
}

}  // namespace

ReversalVibration::ReversalVibration(const VibrationConfig& config) : config_(config) {
  Require(config.frequency_hz > 0.0 && std::isfinite(config.frequency_hz), "frequency_hz", "> 0");
  Require(config.damping_ratio >= 0.0 && config.damping_ratio < 1.0, "damping_ratio",
          "in [0, 1) (the closed form is for an underdamped mode)");
  Require(std::isfinite(config.gain_mps2_per_radps), "gain_mps2_per_radps", "finite");
  Require(config.direction_body.allFinite() && config.direction_body.norm() > 0.0, "direction_body",
          "a finite non-zero vector");
  direction_body_ = config.direction_body.normalized();
  omega_radps_ = 2.0 * M_PI * config.frequency_hz;
  output_scale_ = config.gain_mps2_per_radps * omega_radps_ / FirstPeakFactor(config.damping_ratio);
}

Eigen::Vector3d ReversalVibration::Step(double servo_rate_radps, double dt_s) {
  if (!(dt_s > 0.0)) throw std::invalid_argument("ReversalVibration::Step: dt_s must be > 0");
  if (!config_.enabled) return Eigen::Vector3d::Zero();
  // Rectified: backlash knocks the frame the same way at every reversal.
  if (previous_rate_radps_) mode_rate_radps_ += std::abs(servo_rate_radps - *previous_rate_radps_);
  previous_rate_radps_ = servo_rate_radps;

  // Exact transition of the free damped oscillator over dt; explicit schemes would need dt well
  // below 1 / w to stay accurate at a 100 Hz mode.
  const double sigma = config_.damping_ratio * omega_radps_;
  const double omega_d =
      omega_radps_ * std::sqrt(1.0 - config_.damping_ratio * config_.damping_ratio);
  const double decay = std::exp(-sigma * dt_s);
  const double c = std::cos(omega_d * dt_s);
  const double s = std::sin(omega_d * dt_s) / omega_d;
  const double q = mode_rad_;
  const double v = mode_rate_radps_;
  mode_rad_ = decay * ((c + sigma * s) * q + s * v);
  mode_rate_radps_ = decay * (-omega_radps_ * omega_radps_ * s * q + (c - sigma * s) * v);
  return direction_body_ * (output_scale_ * mode_rad_);
}

}  // namespace nodlab::sensors
