// The vehicle's velocity and the accelerometer's errors, estimated from the mapped positions, so
// that the IMU's prediction holds where the map does not fix the motion. Along a plain corridor
// nothing in the LiDAR's view fixes the motion along it, so the mapping follows the motion prior
// there, and the prior's velocity, carried from sweep to sweep, loses e T^2 per sweep of length T
// to an acceleration error e: at the Pixhawk's 0.03 m/s^2 of turn-on bias and 0.2 degrees of
// tilt leak, 5 cm a sweep, compounding to metres along a 40 m corridor. Modern LiDAR-inertial
// odometry (LIO-SAM, FAST-LIO) keeps the velocity and bias in its state for the same reason.
//
// A Kalman filter over the world position p and velocity v, the body-frame bias b and the tilt
// leak l (gravity through the autopilot's roll and pitch error: body x and y, Gauss-Markov). The
// IMU drives it over each sweep, through the sweep's integrals (ImuSweep): with R the body's
// rotation at the sweep's start and e = b + (l, 0) the body-frame acceleration error,
//   p' = p + T v + R (D - B e),   v' = v + R (dV - C e).
// The mapped end position measures p' along the directions the map constrains well (their share
// of close matches, MappingReport::translation_information): along a degenerate one the mapping
// kept the prior, so its position there says nothing. Position states make the scatter of the
// mapped positions average out: a velocity taken from each sweep's mapped translation alone
// carries two sweeps' scatter into the next prior.
#pragma once

#include <Eigen/Core>

#include "slam/imu_compensator.h"

namespace nodlab::slam {

struct VelocityFilterConfig {
  // Whether the bias is estimated (scenario slam.accel_bias); false holds it at zero.
  bool estimate_bias = true;
  // Per-axis sigma of the turn-on bias left after the autopilot's calibration [m/s^2]
  // (sensors/imu_model.h: 0.03).
  double bias_sigma_mps2 = 0.03;
  // How fast the bias may wander [m/s^2/sqrt(s)]: the accelerometer's own bias walks at 1.25e-5;
  // this leaves room for a slow thermal drift.
  double bias_random_walk_mps2_per_rts = 1e-4;
  // The tilt leak: gravity times the autopilot's roll and pitch error, 0.2 degrees (0.034
  // m/s^2), correlated over 5 s.
  double leak_sigma_mps2 = 0.034;
  double leak_correlation_s = 5.0;
  // White acceleration noise [m/s^2/sqrt(Hz)]: the accelerometer's 0.004 and what the
  // reversal-vibration filter leaves, with the attitude's error in rotating the integrals.
  double accel_noise_mps2_per_rthz = 0.02;
  // Sigma of the velocity at the first sweep's start [m/s] (on the ground, at rest).
  double initial_velocity_sigma_mps = 0.05;
  // Sigma of a mapped end position along a well-constrained direction [m]. The second difference
  // of the mapped positions scatters by 0.10 m along the flight axis on the default mission,
  // about sqrt(6) times each position's own scatter.
  double position_sigma_m = 0.04;
  // A direction whose innovation is farther than this many of its expected sigmas is not used
  // (0: all are). Just after take-off, with a map of a few sweeps, single sweeps were 0.3 m off
  // along the flight axis.
  double innovation_gate_sigma = 3.0;
  // How much a direction's mapped position weighs, by the sweep's close matches along it (the
  // number of plane matches whose normal lies along it, lines counting across theirs): a room
  // gives 200 to 1000, a plain corridor 2 to 30 along its axis. From min_information up, the
  // position has position_sigma_m; below, its sigma grows as 1/sqrt(information), down to
  // min_weak_information, below which it stays: there the mapping keeps the odometry's guess
  // (slam/lidar_mapping.h), which still follows the corridor's doors and ends from sweep to
  // sweep, so it counts as that many close matches.
  double min_information = 100.0;
  double min_weak_information = 10.0;
};

class VelocityFilter {
 public:
  // At rest at p_world_m. Throws std::invalid_argument, naming the field, for a sigma, noise or
  // correlation time <= 0 (the walk, gate and information threshold may be 0).
  VelocityFilter(const VelocityFilterConfig& config, const Eigen::Vector3d& p_world_m);

  // Over one sweep of duration_s, from the IMU's integrals and the body's rotation at its start.
  void Predict(double duration_s, const Eigen::Matrix3d& R_world_start, const ImuSweep& imu);
  // The mapped end position, and the close matches' translation information in the body frame
  // at the sweep's start. Returns how many directions were used (0 to 3).
  int Update(const Eigen::Vector3d& p_world_end_m, const Eigen::Matrix3d& R_world_start,
             const Eigen::Matrix3d& translation_information);
  // Starts again from a pose and velocity known without the IMU (the errors are kept).
  void Restart(const Eigen::Vector3d& p_world_m, const Eigen::Vector3d& v_world_mps);

  Eigen::Vector3d VelocityInBody(const Eigen::Matrix3d& R_world_body) const {
    return R_world_body.transpose() * state_.segment<3>(kV);
  }
  // The body-frame acceleration error e = b + (l, 0) [m/s^2], and the bias alone.
  Eigen::Vector3d accel_error_mps2() const;
  Eigen::Vector3d bias_mps2() const { return state_.segment<3>(kB); }
  Eigen::Vector3d position_m() const { return state_.segment<3>(kP); }
  static constexpr int kN = 11;
  using Vector = Eigen::Matrix<double, kN, 1>;
  using Matrix = Eigen::Matrix<double, kN, kN>;
  const Matrix& covariance() const { return covariance_; }

 private:
  static constexpr int kP = 0, kV = 3, kB = 6, kL = 9;
  bool UpdateAlong(const Eigen::Vector3d& u_world, double z_m, double sigma_m);

  VelocityFilterConfig config_;
  Vector state_ = Vector::Zero();
  Matrix covariance_ = Matrix::Zero();
};

}  // namespace nodlab::slam
