// The paper's IMU compensator (section IV): within a sweep, the IMU says how the airframe moved
// between the constant-velocity poses that LOAM's linear interpolation assumes.
//  (i)   orientation: the IMU's attitude de-skews rotation point by point;
//  (ii)  acceleration: twice-integrated acceleration removes translational distortion;
//  (iii) the acceleration is filtered first against the servo-reversal vibration (a high-pass
//        as in the paper, a notch at the sweep frequency, or nothing), in the world frame after
//        gravity is removed through the attitude, so that a tilt's gravity is not filtered.
// Each part is switchable for ablation. The compensator gives, for a sweep [t0, t1], the
// deviation D(t) = L(s)^-1 M(t) of the IMU motion M(t) (body at t -> body at t0) from its own
// linear interpolation L(s), s = (t - t0) / (t1 - t0); the odometry then de-skews a point seen
// at t as T(s x) D(t) p. The unknown velocity at t0 cancels out of D, so none is needed.
#pragma once

#include <cstddef>
#include <deque>
#include <optional>
#include <vector>

#include "sensors/sensor_types.h"
#include "slam/accel_filter.h"
#include "slam/frames.h"

namespace nodlab::slam {

struct ImuCompensatorConfig {
  bool orientation = true;   // (i)
  bool acceleration = true;  // (ii)
  AccelFilterConfig filter;  // (iii): kind none, high-pass (the paper's) or notch (default)
  // Added to IMU timestamps to put them on the LiDAR's clock [s].
  double time_offset_s = 0.0;
  // Gravity in the world frame, removed from the acceleration before it is filtered [m/s^2].
  double gravity_mps2 = 9.81;
  // Before its first sample the IMU is held at that sample for this long, so the first sweep,
  // which starts with the data while the first 150 Hz interval is still being measured, is
  // compensated too. (Without it the first sweep had no IMU, so no motion: the vehicle, climbing
  // 0.16 m meanwhile, was put 0.8 m off 1 s after take-off.) [s]
  double hold_before_first_s = 0.02;
};

// The IMU's view of one sweep.
class ImuSweep {
 public:
  // Identity everywhere: the compensator is off.
  ImuSweep() = default;
  ImuSweep(double t0_s, double t1_s, std::vector<double> t_s, std::vector<Pose3> motion);

  // The body's motion from t0 to t: maps body-at-t coordinates to body-at-t0 coordinates.
  Pose3 MotionAt(double t_s) const;
  // D(t), the deviation from linear interpolation of the sweep's own end-to-end motion,
  // interpolated between its values at the IMU's samples (per point, it is the de-skew's cost).
  Pose3 DeviationAt(double t_s) const;
  // D(t) computed from the motion and the interpolation at t itself.
  Pose3 ExactDeviationAt(double t_s) const;
  // The IMU's end-to-end motion, a prior for the odometry.
  const Pose3& end_motion() const { return end_; }
  // Its rotation as a rotation vector [rad] (made once, with the sweep).
  Eigen::Vector3d end_rotation() const { return end_motion_.head<3>(); }
  // From unfiltered, gravity-compensated acceleration with zero velocity at t0, in the body frame
  // at t0: the displacement and the velocity change over the sweep. The velocity the sweep
  // started with adds v0 (t1 - t0) and v0.
  Eigen::Vector3d displacement_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_change_mps = Eigen::Vector3d::Zero();
  // What a body-frame accelerometer bias b takes from them: removing b gives displacement_m - B b
  // and velocity_change_mps - C b (B, C: the same integrals of the body's rotation alone) [s^2, s].
  Eigen::Matrix3d displacement_per_bias = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d velocity_change_per_bias = Eigen::Matrix3d::Zero();
  Eigen::Vector3d DisplacementWithout(const Eigen::Vector3d& bias_mps2) const {
    return displacement_m - displacement_per_bias * bias_mps2;
  }
  Eigen::Vector3d VelocityChangeWithout(const Eigen::Vector3d& bias_mps2) const {
    return velocity_change_mps - velocity_change_per_bias * bias_mps2;
  }
  // The autopilot's world up (its gravity direction) in the body frame at t0.
  Eigen::Vector3d up_start_body = Eigen::Vector3d::UnitZ();
  bool active() const { return !t_s_.empty(); }

 private:
  double t0_s_ = 0.0, t1_s_ = 1.0;
  std::vector<double> t_s_;
  std::vector<Pose3> motion_;
  std::vector<Eigen::Quaterniond> rotation_;  // of motion_, for interpolation
  Pose3 end_ = Pose3::Identity();
  Eigen::Matrix<double, 6, 1> end_motion_ = Eigen::Matrix<double, 6, 1>::Zero();  // of end_
  std::vector<Pose3> deviation_;  // ExactDeviationAt(t_s_[k]), what DeviationAt interpolates
};

// Whether an IMU stream whose samples span [first_s, last_s] (count of them) covers t_s: within
// them, or at most hold_before_first_s before the first. The one rule that holds sweeps back
// for the IMU, used by the compensator and by the export, which splits the same stream into the
// same sweeps without keeping its samples.
bool ImuSpanCovers(double first_s, double last_s, size_t count, double hold_before_first_s,
                   double t_s);

class ImuCompensator {
 public:
  explicit ImuCompensator(const ImuCompensatorConfig& config);

  // Samples in time order (LiDAR clock after the offset). Filtering is causal, as on the UAV.
  void Add(const sensors::ImuSample& sample);
  // Whether t_s lies within the samples (or hold_before_first_s before the first).
  bool Covers(double t_s) const;
  // The IMU's view of [t0, t1]; both must be covered. The motion the sweep is de-skewed with
  // integrates the acceleration less body_bias_mps2, the accelerometer bias as estimated (the
  // raw integrals take it out later, per bias: ImuSweep::DisplacementWithout). No default: a
  // caller that forgets the estimate de-skews with the bias in, which turned the heading.
  ImuSweep Sweep(double t0_s, double t1_s, const Eigen::Vector3d& body_bias_mps2) const;
  // Forgets samples no longer needed for times >= t_s.
  void DropBefore(double t_s);
  const ImuCompensatorConfig& config() const { return config_; }

 private:
  struct Sample {
    double t_s;
    Eigen::Quaterniond q_world_body;
    Eigen::Vector3d accel_mps2;      // filtered linear acceleration, world frame, gravity removed
    Eigen::Vector3d raw_accel_mps2;  // the specific force as measured, body frame
    Eigen::Quaterniond q_mid_world_body;  // the attitude halfway through the sample's interval
  };
  // The autopilot's attitude at t_s, slerped between the samples' stamps.
  Eigen::Quaterniond AttitudeAt(double t_s) const;

  ImuCompensatorConfig config_;
  AccelFilter filter_;
  std::deque<Sample> samples_;
};

}  // namespace nodlab::slam
