// The accelerometer's bias, estimated where the map sees the motion, so that the IMU's prediction
// holds where it does not. Along a plain corridor nothing in the LiDAR's view fixes the motion
// along it, so the mapping follows the motion prior there, and the prior's velocity, carried from
// sweep to sweep, loses b T^2 per sweep of length T to a bias b: at the Pixhawk's 0.03 m/s^2 of
// turn-on bias and 0.2 degrees of tilt leak, 5 cm a sweep, compounding to metres along a 40 m
// corridor. Modern LiDAR-inertial odometry (LIO-SAM, FAST-LIO) keeps the bias in its state for
// the same reason.
//
// A Kalman filter on the bias b, in the body frame (where the turn-on bias lives). Each mapped
// sweep gives an innovation y = x - m: the mapped translation x minus the prior's m, which used
// the estimate b^. Linearly, y = M (b - b^) + noise, with M = dm/db^ (the prior's sensitivity to
// the estimate, through the sweep's own integration and the velocity carried from the sweep
// before). For sweeps of length T without rotation M = -T^2: the sweep's own displacement takes
// T^2/2 of the bias, and the velocity carried from the sweep before another T/2 over T. Only
// directions the map constrains well enough take part (their share of close matches,
// MappingReport::translation_information): along a degenerate one the mapping kept the prior,
// so y there says nothing about b.
#pragma once

#include <Eigen/Core>

namespace nodlab::slam {

struct AccelBiasConfig {
  bool enabled = true;
  // Per-axis sigma of the bias before any sweep [m/s^2]: the turn-on bias left after the
  // autopilot's calibration (about 0.03) and the gravity its tilt error leaks (0.2 degrees:
  // 0.034), combined.
  double initial_sigma_mps2 = 0.05;
  // How fast the bias may wander [m/s^2/sqrt(s)]: the accelerometer's own bias walks at 1.25e-5
  // (sensors/imu_model.h); this leaves room for a slow thermal drift. The tilt leak is not
  // tracked: it wanders over seconds (5 s correlation) around zero, and an estimate of it would
  // be stale by the time a corridor needs it, so it counts as innovation noise instead.
  double random_walk_mps2_per_rts = 1e-4;
  // Sigma of one sweep's innovation along a constrained direction [m]. The mapping's scatter:
  // the innovation is the second difference of the mapped positions (the velocity comes from
  // the sweep before), 0.10 m along the flight axis on the default mission, 0.03-0.05 across it.
  // The tilt leak: 0.034 m over a one-second sweep, correlated over five, so it weighs as ten
  // independent sweeps' worth, 0.11 m. Together 0.15 m.
  double innovation_sigma_m = 0.15;
  // A direction whose innovation is farther than this many of its expected sigmas takes no part
  // (0: all do). The mapping's scatter has tails: just after take-off, with a map of a few
  // sweeps, single sweeps were 0.3 m off along the flight axis.
  double innovation_gate_sigma = 3.0;
  // A translation direction takes part when the sweep's close matches constrain it at least this
  // much (the number of plane matches whose normal lies along it, lines counting across theirs).
  // A room gives 200 to 1000; a plain corridor 2 to 30 along its axis.
  double min_information = 100.0;
};

class AccelBiasEstimator {
 public:
  // Throws std::invalid_argument, naming the field, for a sigma <= 0 or a walk, gate or
  // information threshold < 0.
  explicit AccelBiasEstimator(const AccelBiasConfig& config);

  // One mapped sweep of duration_s: the innovation y [m] and its sensitivity M (both in the body
  // frame at the sweep's start), and the close matches' translation information there. Returns
  // how many directions took part (0 to 3).
  int Update(double duration_s, const Eigen::Vector3d& innovation_m,
             const Eigen::Matrix3d& innovation_per_bias,
             const Eigen::Matrix3d& translation_information);

  // The estimate [m/s^2], body frame; zero when disabled.
  const Eigen::Vector3d& bias_mps2() const { return bias_mps2_; }
  // Its covariance [(m/s^2)^2].
  const Eigen::Matrix3d& covariance() const { return covariance_; }

 private:
  int KeepConsistent(const Eigen::Vector3d& innovation_m,
                     const Eigen::Matrix3d& innovation_per_bias, double r,
                     Eigen::Matrix<double, Eigen::Dynamic, 3>* U, int used) const;

  AccelBiasConfig config_;
  Eigen::Vector3d bias_mps2_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance_;
};

}  // namespace nodlab::slam
