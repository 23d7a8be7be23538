// The gyro's scale-factor error in the autopilot's heading, estimated where the map sees the turn,
// and taken out of the attitude before anything uses it. The MPU-6000's sensitivity is good to
// +-3 % and autopilots calibrate only the gyro's offsets; gravity corrects the attitude's tilt,
// but without a magnetometer fix its heading keeps that error of every turn. Held to the
// autopilot's heading as the SLAM is (SlamConfig::motion_sigma_imu_heading_rad), the default
// mission at 2 m/s with a gyro 5.2 % off about z (imu.gyro_scale_error 0.03, seed 4) ended 9.4
// degrees off in heading and 1.41 % in drift.
//
// A scalar Kalman filter on k, the heading's turn being (1 + k) times the true one. Each mapped
// sweep gives an innovation y = the corrected IMU turn minus the map's own turn (both about world
// z), which is (k - k^) times the turn to first order. The map's own: the mapped turn is held to
// the IMU's by the prior, so it is taken back out, by the two sigmas (MappingReport::
// turn_sigma_rad); a filter fed the mapped turn itself learnt 30-55 % of the scale on the
// held-out museum, whose curved walls fix the heading poorly, and was sure of it.
#pragma once

#include <Eigen/Geometry>

namespace nodlab::slam {

struct HeadingScaleConfig {
  // On by default: a real gyro's scale is off by up to a few percent, as is the simulated one's
  // (imu.gyro_scale_error); on an ideal gyro learning costs the default mission 0.007 m
  // (slam/README.md, "The gyro's scale").
  bool enabled = true;
  // Sigma of k before any turn: the MPU-6000's +-3 % tolerance as two sigmas.
  double initial_sigma = 0.015;
  // How fast k may wander [1/sqrt(s)]: room for the datasheet's +-2 % over temperature.
  double random_walk_per_rts = 1e-4;
  // Sigma of one sweep's innovation beyond the map's own sigma [rad]: the autopilot's heading
  // walk over a sweep (1e-3 rad a second) and the map's errors its sigma does not count.
  double innovation_sigma_rad = 0.002;
  // A sweep whose innovation is farther than this many of its expected sigmas takes no part.
  double innovation_gate_sigma = 3.0;
  // While it is on, the share of a sweep's turn the motion prior's heading sigma grows by is the
  // estimate's sigma and this, for what it does not model (the MPU-6000's 0.2 % nonlinearity, its
  // cross-axis sensitivity); in place of SlamConfig::motion_sigma_imu_heading_per_turn.
  double unmodelled_per_turn = 0.003;
};

class HeadingScaleEstimator {
 public:
  // Throws std::invalid_argument, naming the field, for a sigma <= 0 or a walk or gate < 0.
  explicit HeadingScaleEstimator(const HeadingScaleConfig& config);

  // The next attitude sample (world from body) with the heading error of the scale estimate
  // taken out of its turns since the last: the correction accumulates sample by sample, so a new
  // estimate changes no attitude already given out.
  Eigen::Quaterniond Correct(const Eigen::Quaterniond& q_world_body);

  // One mapped sweep of duration_s: the IMU's corrected turn and the map's own turn about world
  // z, with the map's sigma [rad]. Returns whether it took part (not gated out).
  bool Update(double duration_s, double imu_turn_rad, double map_turn_rad, double map_sigma_rad);

  // k^, and its sigma; zero while disabled.
  double scale_error() const { return scale_error_; }
  double sigma() const { return config_.enabled ? std::sqrt(variance_) : 0.0; }
  const HeadingScaleConfig& config() const { return config_; }

 private:
  HeadingScaleConfig config_;
  double scale_error_ = 0.0;
  double variance_;
  bool started_ = false;
  Eigen::Quaterniond previous_q_world_body_ = Eigen::Quaterniond::Identity();
  double correction_rad_ = 0.0;
};

// The turn of a world-frame rotation about world z [rad]: the z component of its rotation vector.
double TurnAboutWorldZ(const Eigen::Quaterniond& q_world);

}  // namespace nodlab::slam
