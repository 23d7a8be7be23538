// The Pixhawk's IMU output (HIGHRES_IMU plus ATTITUDE_QUATERNION) built from the simulator's
// per-physics-step truth: interval means at the output rate, plus white noise, a drifting bias
// and the attitude estimator's error. Figures are from shared/reference/protocols.md section 5.
//
// Noise follows the Kalibr convention (ethz-asl/kalibr wiki, "IMU Noise Model"): a sample that is
// the mean over a period T has white-noise sigma = density / sqrt(T) and its bias takes a random
// walk step of sigma = rw_density * sqrt(T) per sample.
//
// Every random draw is made whether or not its effect is switched on, so one seed gives the same
// bias and attitude-error paths with the white noise on or off (ablations compare like with like).
#pragma once

#include <cstdint>
#include <optional>
#include <random>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sensors/sensor_types.h"

namespace nodlab::sensors {

// One physics step [t_s - dt_s, t_s] of truth.
struct ImuTruth {
  // End of the step [s].
  double t_s = 0.0;
  // Step length [s]; must be > 0 and shorter than the IMU period.
  double dt_s = 0.0;
  // Mean specific force over the step, body frame [m/s^2]; +9.81 on z at rest. Already includes
  // any vibration the caller adds.
  Eigen::Vector3d specific_force_body_mps2 = Eigen::Vector3d::Zero();
  // Mean angular velocity over the step, body frame [rad/s].
  Eigen::Vector3d angular_velocity_body_radps = Eigen::Vector3d::Zero();
  // Attitude at t_s, world from body.
  Eigen::Quaterniond q_world_body = Eigen::Quaterniond::Identity();
};

struct ImuConfig {
  // Output rate [Hz] (the paper's Pixhawk; reachable on PX4 by configuration, protocols.md 5).
  double rate_hz = 150.0;
  // Gyro white-noise density [rad/s/sqrt(Hz)]: MPU-6000 (Pixhawk 1) datasheet 0.005 deg/s/sqrt(Hz),
  // equal to Greenheck 2009's ARW of 0.30 deg/sqrt(h).
  double gyro_noise_density_radps_per_rthz = 8.7e-5;
  // Accel white-noise density [m/s^2/sqrt(Hz)]: MPU-6000 datasheet 400 ug/sqrt(Hz). Greenheck
  // measured 0.24 mg/sqrt(Hz); we keep the datasheet's more pessimistic figure.
  double accel_noise_density_mps2_per_rthz = 3.9e-3;
  // Gyro bias random walk [rad/s/sqrt(s)]: bias instability 4.6 deg/h with 500 s correlation
  // (Greenheck 2009 via AirSim ImuSimpleParams), converted as AirSim does, sigma / sqrt(tau).
  // An approximation: it treats the flicker floor as a random walk, right near tau only.
  double gyro_bias_random_walk_radps_per_rts = 1.0e-6;
  // Accel bias random walk [m/s^2/sqrt(s)]: 36 ug with 800 s correlation, same source and
  // approximation.
  double accel_bias_random_walk_mps2_per_rts = 1.25e-5;
  // Per-axis sigma of the bias left after the autopilot's boot calibration, drawn once [rad/s]
  // (assumed; the raw zero-rate offset of +-20 deg/s is calibrated out).
  double gyro_turn_on_bias_radps = 2.0e-3;
  // Same for the accelerometer [m/s^2] (assumed).
  double accel_turn_on_bias_mps2 = 0.03;
  // Roll and pitch error of the attitude estimate: first-order Gauss-Markov, stationary sigma
  // [rad] and correlation time [s] (assumed: 0.2 deg, 5 s).
  double tilt_error_rad = 0.0035;
  double tilt_correlation_time_s = 5.0;
  // Heading error random walk [rad/sqrt(s)]: the estimate drifts about world z without a
  // magnetometer fix (assumed).
  double yaw_random_walk_rad_per_rts = 1.0e-3;
  // Per-axis sigma of the gyro's scale-factor error, drawn once [fraction of the rate]. The
  // MPU-6000 datasheet gives a sensitivity tolerance of +-3 % at 25 C and +-2 % over temperature,
  // and PX4 and ArduPilot calibrate only the gyro's offsets, so a real unit's rates are off by up
  // to a few percent. The attitude estimate integrates them: gravity corrects the tilt, but
  // without a magnetometer fix the heading keeps the scale error of every turn. 0.01: a unit
  // within its tolerance at 3 sigma. Drawn from a stream of its own, so it moves no other error's
  // path, and 0 gives the ideal gyro.
  double gyro_scale_error = 0.01;
  // Switches, so each effect can be turned off for tests and ablations.
  bool white_noise = true;
  bool bias = true;  // turn-on bias and its random walk
  bool attitude_error = true;
};

class ImuModel {
 public:
  // Throws std::invalid_argument, naming the field, for a rate <= 0, a negative sigma or a
  // correlation time <= 0. All randomness but the scale factors' comes from one stream seeded
  // with `seed`.
  ImuModel(const ImuConfig& config, uint64_t seed);

  // Takes the next physics step (contiguous with the previous one; the run starts at t = 0) and
  // returns output sample k once the step reaches t_k = k / rate_hz, k = 1, 2, ... Its gyro and
  // accel are the truth means over [t_k - 1/rate_hz, t_k] (a step straddling t_k is split by time
  // fraction) plus errors; its attitude is the truth slerped to t_k times the estimate's error.
  // Throws std::invalid_argument for a step of dt_s <= 0 or >= the period, or a gap that would
  // need two outputs.
  std::optional<ImuSample> Add(const ImuTruth& truth);

  const ImuConfig& config() const { return config_; }
  // The gyro's scale-factor error per body axis, drawn at construction: it reads (1 + s) times
  // the true rate.
  const Eigen::Vector3d& gyro_scale_error() const { return gyro_scale_error_; }

 private:
  double SampleTime(int64_t k) const { return static_cast<double>(k) / config_.rate_hz; }
  void Accumulate(const ImuTruth& truth, double duration_s);
  Eigen::Quaterniond TruthAt(const ImuTruth& truth, double t_s) const;
  ImuSample Emit(double t_s, const Eigen::Quaterniond& q_world_body_true);
  void AdvanceErrors();
  Eigen::Vector3d Gaussian3(double sigma);

  ImuConfig config_;
  double period_s_ = 0.0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};

  int64_t next_k_ = 1;
  bool started_ = false;
  double previous_t_s_ = 0.0;
  Eigen::Quaterniond previous_q_world_body_ = Eigen::Quaterniond::Identity();
  // Integrals over the current output interval, and its length so far.
  Eigen::Vector3d angle_sum_rad_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_sum_mps_ = Eigen::Vector3d::Zero();
  double accumulated_s_ = 0.0;

  Eigen::Vector3d gyro_scale_error_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias_radps_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_mps2_ = Eigen::Vector3d::Zero();
  double roll_error_rad_ = 0.0;
  double pitch_error_rad_ = 0.0;
  double yaw_error_rad_ = 0.0;
};

}  // namespace nodlab::sensors
