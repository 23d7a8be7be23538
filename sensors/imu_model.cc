#include "sensors/imu_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace nodlab::sensors {
namespace {

void Require(bool ok, const std::string& field, const std::string& rule) {
  if (!ok) throw std::invalid_argument("ImuConfig." + field + " must be " + rule);
}

void Validate(const ImuConfig& c) {
  Require(c.rate_hz > 0.0 && std::isfinite(c.rate_hz), "rate_hz", "> 0");
  Require(c.gyro_noise_density_radps_per_rthz >= 0.0, "gyro_noise_density_radps_per_rthz", ">= 0");
  Require(c.accel_noise_density_mps2_per_rthz >= 0.0, "accel_noise_density_mps2_per_rthz", ">= 0");
  Require(c.gyro_bias_random_walk_radps_per_rts >= 0.0, "gyro_bias_random_walk_radps_per_rts",
          ">= 0");
  Require(c.accel_bias_random_walk_mps2_per_rts >= 0.0, "accel_bias_random_walk_mps2_per_rts",
          ">= 0");
  Require(c.gyro_turn_on_bias_radps >= 0.0, "gyro_turn_on_bias_radps", ">= 0");
  Require(c.accel_turn_on_bias_mps2 >= 0.0, "accel_turn_on_bias_mps2", ">= 0");
  Require(c.tilt_error_rad >= 0.0, "tilt_error_rad", ">= 0");
  Require(c.tilt_correlation_time_s > 0.0, "tilt_correlation_time_s", "> 0");
  Require(c.yaw_random_walk_rad_per_rts >= 0.0, "yaw_random_walk_rad_per_rts", ">= 0");
  Require(c.gyro_scale_error >= 0.0 && c.gyro_scale_error < 1.0, "gyro_scale_error",
          ">= 0 and < 1");
}

Eigen::Vector3d Gaussian3(std::mt19937_64& rng, std::normal_distribution<double>& normal,
                          double sigma) {
  // Separate statements: the order of evaluation inside one expression is unspecified.
  const double x = normal(rng);
  const double y = normal(rng);
  const double z = normal(rng);
  return sigma * Eigen::Vector3d(x, y, z);
}

// The scale factors' own stream: drawing them from the main one would shift every later draw,
// so that a seed's noise, bias and attitude-error paths would change with the scale's sigma.
Eigen::Vector3d DrawScaleError(double sigma, uint64_t seed) {
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  std::normal_distribution<double> normal(0.0, 1.0);
  return Gaussian3(rng, normal, sigma);
}

}  // namespace

ImuModel::ImuModel(const ImuConfig& config, uint64_t seed) : config_(config), rng_(seed) {
  Validate(config);
  period_s_ = 1.0 / config.rate_hz;
  gyro_scale_error_ = DrawScaleError(config.gyro_scale_error, seed);
  gyro_bias_radps_ = Gaussian3(config.gyro_turn_on_bias_radps);
  accel_bias_mps2_ = Gaussian3(config.accel_turn_on_bias_mps2);
  // Start the Gauss-Markov tilt in its stationary distribution, so sigma holds from t = 0.
  roll_error_rad_ = config.tilt_error_rad * normal_(rng_);
  pitch_error_rad_ = config.tilt_error_rad * normal_(rng_);
}

std::optional<ImuSample> ImuModel::Add(const ImuTruth& truth) {
  if (!(truth.dt_s > 0.0 && truth.dt_s < period_s_)) {
    throw std::invalid_argument("ImuModel::Add: dt_s must be > 0 and shorter than 1 / rate_hz");
  }
  const double start_s = truth.t_s - truth.dt_s;
  if (!started_) {
    // The attitude before the first step is not given; hold the first one.
    previous_t_s_ = start_s;
    previous_q_world_body_ = truth.q_world_body;
    while (SampleTime(next_k_) <= start_s) ++next_k_;
    started_ = true;
  }
  std::optional<ImuSample> sample;
  double remaining_s = truth.dt_s;
  const double t_k = SampleTime(next_k_);
  if (truth.t_s >= t_k) {
    const double before_s = std::clamp(t_k - start_s, 0.0, truth.dt_s);
    Accumulate(truth, before_s);
    remaining_s -= before_s;
    sample = Emit(t_k, TruthAt(truth, t_k));
    ++next_k_;
    if (truth.t_s >= SampleTime(next_k_)) {
      throw std::invalid_argument("ImuModel::Add: steps must be contiguous (one output per step)");
    }
  }
  Accumulate(truth, remaining_s);
  previous_t_s_ = truth.t_s;
  previous_q_world_body_ = truth.q_world_body;
  return sample;
}

void ImuModel::Accumulate(const ImuTruth& truth, double duration_s) {
  angle_sum_rad_ += truth.angular_velocity_body_radps * duration_s;
  velocity_sum_mps_ += truth.specific_force_body_mps2 * duration_s;
  accumulated_s_ += duration_s;
}

Eigen::Quaterniond ImuModel::TruthAt(const ImuTruth& truth, double t_s) const {
  const double span_s = truth.t_s - previous_t_s_;
  const double fraction = span_s > 0.0 ? std::clamp((t_s - previous_t_s_) / span_s, 0.0, 1.0) : 1.0;
  return previous_q_world_body_.slerp(fraction, truth.q_world_body);
}

ImuSample ImuModel::Emit(double t_s, const Eigen::Quaterniond& q_world_body_true) {
  // Drawn unconditionally, in a fixed order, so the switches do not shift the other streams.
  const Eigen::Vector3d gyro_noise =
      Gaussian3(config_.gyro_noise_density_radps_per_rthz / std::sqrt(period_s_));
  const Eigen::Vector3d accel_noise =
      Gaussian3(config_.accel_noise_density_mps2_per_rthz / std::sqrt(period_s_));
  AdvanceErrors();
  // The estimator's heading integrates the scaled rates; the tilt's share is corrected by gravity.
  const Eigen::Vector3d angle_error_rad = gyro_scale_error_.cwiseProduct(angle_sum_rad_);
  yaw_error_rad_ += (q_world_body_true * angle_error_rad).z();

  ImuSample sample;
  sample.t_s = t_s;
  sample.gyro_radps =
      (Eigen::Vector3d::Ones() + gyro_scale_error_).cwiseProduct(angle_sum_rad_ / accumulated_s_);
  sample.accel_mps2 = velocity_sum_mps_ / accumulated_s_;
  if (config_.white_noise) {
    sample.gyro_radps += gyro_noise;
    sample.accel_mps2 += accel_noise;
  }
  if (config_.bias) {
    sample.gyro_radps += gyro_bias_radps_;
    sample.accel_mps2 += accel_bias_mps2_;
  }
  sample.q_world_body = q_world_body_true;
  if (config_.attitude_error) {
    // Heading error about world z, tilt error about the body axes: the tilt is what gravity in the
    // body frame reveals, unaffected by the heading.
    const Eigen::Quaterniond yaw(Eigen::AngleAxisd(yaw_error_rad_, Eigen::Vector3d::UnitZ()));
    const Eigen::Vector3d tilt(roll_error_rad_, pitch_error_rad_, 0.0);
    const Eigen::Quaterniond tilt_q =
        tilt.norm() > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(tilt.norm(), tilt.normalized()))
                          : Eigen::Quaterniond::Identity();
    sample.q_world_body = (yaw * q_world_body_true * tilt_q).normalized();
  }
  angle_sum_rad_.setZero();
  velocity_sum_mps_.setZero();
  accumulated_s_ = 0.0;
  return sample;
}

void ImuModel::AdvanceErrors() {
  const double root_period = std::sqrt(period_s_);
  gyro_bias_radps_ += Gaussian3(config_.gyro_bias_random_walk_radps_per_rts * root_period);
  accel_bias_mps2_ += Gaussian3(config_.accel_bias_random_walk_mps2_per_rts * root_period);
  // Exact discretisation of the Gauss-Markov process, so sigma does not depend on the rate.
  const double a = std::exp(-period_s_ / config_.tilt_correlation_time_s);
  const double drive = config_.tilt_error_rad * std::sqrt(1.0 - a * a);
  roll_error_rad_ = a * roll_error_rad_ + drive * normal_(rng_);
  pitch_error_rad_ = a * pitch_error_rad_ + drive * normal_(rng_);
  yaw_error_rad_ += config_.yaw_random_walk_rad_per_rts * root_period * normal_(rng_);
}

Eigen::Vector3d ImuModel::Gaussian3(double sigma) {
  return nodlab::sensors::Gaussian3(rng_, normal_, sigma);
}

}  // namespace nodlab::sensors
