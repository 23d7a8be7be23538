#include "slam/imu_compensator.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "slam/registration.h"

namespace nodlab::slam {
ImuSweep::ImuSweep(double t0_s, double t1_s, std::vector<double> t_s, std::vector<Pose3> motion)
    : t0_s_(t0_s), t1_s_(t1_s), t_s_(std::move(t_s)), motion_(std::move(motion)) {
  rotation_.reserve(motion_.size());
  for (const Pose3& T : motion_) rotation_.emplace_back(T.linear());
  end_ = MotionAt(t1_s);
  end_motion_ = PoseToMotion(end_);
  deviation_.reserve(t_s_.size());
  for (double t : t_s_) deviation_.push_back(ExactDeviationAt(t));
}

Pose3 ImuSweep::MotionAt(double t_s) const {
  if (t_s_.empty()) return Pose3::Identity();
  if (t_s <= t_s_.front()) return motion_.front();
  if (t_s >= t_s_.back()) return motion_.back();
  const size_t k = std::upper_bound(t_s_.begin(), t_s_.end(), t_s) - t_s_.begin();
  const double w = (t_s - t_s_[k - 1]) / (t_s_[k] - t_s_[k - 1]);
  Pose3 T = Pose3::Identity();
  T.linear() = rotation_[k - 1].slerp(w, rotation_[k]).toRotationMatrix();
  T.translation() =
      motion_[k - 1].translation() + w * (motion_[k].translation() - motion_[k - 1].translation());
  return T;
}

Pose3 ImuSweep::ExactDeviationAt(double t_s) const {
  const double s = (t_s - t0_s_) / (t1_s_ - t0_s_);
  return MotionToPose(end_motion_, s).inverse() * MotionAt(t_s);
}

// Between two IMU samples the deviation changes by the difference of two nearly equal motions
// over 6.7 ms, so interpolating its matrix entries moves a point 30 m away by micrometres
// (tests/imu_compensator_test.cc), against a slerp, an exponential and a product per point.
Pose3 ImuSweep::DeviationAt(double t_s) const {
  if (t_s_.empty()) return Pose3::Identity();
  if (t_s <= t_s_.front() || t_s >= t_s_.back()) return ExactDeviationAt(t_s);
  const size_t k = std::upper_bound(t_s_.begin(), t_s_.end(), t_s) - t_s_.begin();
  const double w = (t_s - t_s_[k - 1]) / (t_s_[k] - t_s_[k - 1]);
  Pose3 D = Pose3::Identity();
  D.affine() = (1.0 - w) * deviation_[k - 1].affine() + w * deviation_[k].affine();
  return D;
}

namespace {

// One step of dt of a quantity held at `value`: its integral into `once` and its double
// integral into `twice`, exactly.
template <typename Value>
void IntegrateTwice(const Value& value, double dt, Value* twice, Value* once) {
  *twice += *once * dt + 0.5 * value * dt * dt;
  *once += value * dt;
}

}  // namespace

ImuCompensator::ImuCompensator(const ImuCompensatorConfig& config)
    : config_(config), filter_(config.filter) {}

void ImuCompensator::Add(const sensors::ImuSample& sample) {
  const double t = sample.t_s + config_.time_offset_s;
  if (!samples_.empty() && t <= samples_.back().t_s) return;
  // The acceleration is the mean over the interval since the previous sample: turned to the
  // world by the attitude at that interval's middle.
  const Eigen::Quaterniond q_mid =
      samples_.empty() ? sample.q_world_body
                       : samples_.back().q_world_body.slerp(0.5, sample.q_world_body);
  const Eigen::Vector3d linear_world =
      q_mid * sample.accel_mps2 + Eigen::Vector3d(0, 0, -config_.gravity_mps2);
  samples_.push_back(
      {t, sample.q_world_body, filter_.Filter(linear_world), sample.accel_mps2, q_mid});
}

bool ImuSpanCovers(double first_s, double last_s, size_t count, double hold_before_first_s,
                   double t_s) {
  return count >= 2 && t_s >= first_s - hold_before_first_s && t_s <= last_s;
}

bool ImuCompensator::Covers(double t_s) const {
  return !samples_.empty() && ImuSpanCovers(samples_.front().t_s, samples_.back().t_s,
                                            samples_.size(), config_.hold_before_first_s, t_s);
}

Eigen::Quaterniond ImuCompensator::AttitudeAt(double t_s) const {
  const auto after = std::lower_bound(samples_.begin(), samples_.end(), t_s,
                                      [](const Sample& s, double t) { return s.t_s < t; });
  if (after == samples_.begin()) return after->q_world_body;
  const Sample& a = *(after - 1);
  const double w = (t_s - a.t_s) / (after->t_s - a.t_s);
  return a.q_world_body.slerp(w, after->q_world_body);
}

// Integrates from t0 with zero velocity (it cancels out of the deviation): attitude from the
// autopilot's estimate, position twice from the acceleration in the body-at-t0 frame. A sample's
// acceleration is the mean over the interval that ends at its stamp, so each piece between
// stamps is integrated with its own sample's value held: the velocity is then exact.
// Interpolating the samples linearly between stamps instead (a trapezoid on interval means)
// carried half of the first sample into every later velocity: the simulated take-off's first
// 6.7 ms are near free fall, and the velocity 0.5 s later came out 0.03 m/s short, which the
// first mapping turned into 4 mrad of pitch (slam/README.md).
ImuSweep ImuCompensator::Sweep(double t0_s, double t1_s,
                               const Eigen::Vector3d& body_bias_mps2) const {
  assert(Covers(t0_s) && Covers(t1_s));
  if (!config_.orientation && !config_.acceleration) return ImuSweep();
  // The pieces between t0, the stamps inside the sweep and t1; held[k - 1] is the sample whose
  // interval holds the piece that ends at times[k] (Covers(t1) makes one stamped at or after t1).
  std::vector<double> times{t0_s};
  std::vector<const Sample*> held;
  for (const Sample& s : samples_) {
    if (s.t_s <= t0_s) continue;
    held.push_back(&s);
    if (s.t_s >= t1_s) break;
    times.push_back(s.t_s);
  }
  times.push_back(t1_s);
  const Eigen::Quaterniond q0_inv = AttitudeAt(t0_s).conjugate();
  const Eigen::Vector3d g0 = q0_inv * Eigen::Vector3d(0, 0, -config_.gravity_mps2);
  std::vector<Pose3> motion;
  Eigen::Vector3d v = Eigen::Vector3d::Zero(), p = Eigen::Vector3d::Zero();
  Eigen::Vector3d raw_v = Eigen::Vector3d::Zero(), raw_p = Eigen::Vector3d::Zero();
  // The same integrals of the rotation alone: how a body-frame bias moves raw_p and raw_v.
  Eigen::Matrix3d B = Eigen::Matrix3d::Zero(), C = Eigen::Matrix3d::Zero();
  for (size_t k = 0; k < times.size(); ++k) {
    if (k > 0) {
      const double dt = times[k] - times[k - 1];
      const Sample& piece = *held[k - 1];
      // Turned by the attitude at its interval's middle, as Add turned it to the world.
      const Eigen::Matrix3d R_held = (q0_inv * piece.q_mid_world_body).toRotationMatrix();
      // A bias left in would bow the sweep by b T^2 / 8 (1.1 cm at 0.09 m/s^2 over 1 s) and
      // turn each registration a little toward the side it pushes.
      const Eigen::Vector3d a = q0_inv * piece.accel_mps2 - R_held * body_bias_mps2;
      const Eigen::Vector3d raw = R_held * piece.raw_accel_mps2 + g0;
      IntegrateTwice(a, dt, &p, &v);
      IntegrateTwice(raw, dt, &raw_p, &raw_v);
      IntegrateTwice(R_held, dt, &B, &C);
    }
    // Inside the sweep each time is a held sample's own stamp: no search for its attitude.
    const bool inside = k > 0 && k + 1 < times.size();
    const Eigen::Quaterniond q = inside ? held[k - 1]->q_world_body : AttitudeAt(times[k]);
    const Eigen::Matrix3d R = (q0_inv * q).toRotationMatrix();
    Pose3 T = Pose3::Identity();
    if (config_.orientation) T.linear() = R;
    if (config_.acceleration) T.translation() = p;
    motion.push_back(T);
  }
  ImuSweep sweep(t0_s, t1_s, std::move(times), std::move(motion));
  sweep.displacement_m = raw_p;
  sweep.velocity_change_mps = raw_v;
  sweep.displacement_per_bias = B;
  sweep.velocity_change_per_bias = C;
  sweep.up_start_body = q0_inv * Eigen::Vector3d::UnitZ();
  return sweep;
}

void ImuCompensator::DropBefore(double t_s) {
  while (samples_.size() > 2 && samples_[1].t_s <= t_s) samples_.pop_front();
}

}  // namespace nodlab::slam
