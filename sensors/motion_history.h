// The recent motion of the airframe and the servo, one sample per physics step, from which every
// sensor reads the state at its own instants: each LiDAR step, each encoder latch. Between
// physics steps position and servo angle are interpolated linearly and attitude by normalised
// linear interpolation of quaternions, which over one 1 ms step differs from slerp by far less
// than a micro-radian.
#pragma once

#include <deque>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace nodlab::sensors {

struct MotionSample {
  double t_s = 0.0;
  Eigen::Vector3d p_world_body = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_world_body = Eigen::Quaterniond::Identity();
  double servo_angle_rad = 0.0;
};

class MotionHistory {
 public:
  // Keeps at least `span_s` of the most recent samples.
  explicit MotionHistory(double span_s) : span_s_(span_s) {}

  // Samples must come in increasing time.
  void Add(const MotionSample& sample);
  bool empty() const { return samples_.empty(); }
  double earliest_t_s() const { return samples_.front().t_s; }
  double latest_t_s() const { return samples_.back().t_s; }
  bool Covers(double t_s) const {
    return !samples_.empty() && t_s >= earliest_t_s() && t_s <= latest_t_s();
  }
  // The state at t_s; asserts Covers(t_s).
  MotionSample At(double t_s) const;
  // The recorded samples that bracket [from_s, to_s] (both covered): the last at or before
  // from_s through the first at or after to_s.
  std::vector<MotionSample> Bracket(double from_s, double to_s) const;

 private:
  double span_s_;
  std::deque<MotionSample> samples_;
};

MotionSample Interpolate(const MotionSample& a, const MotionSample& b, double t_s);

}  // namespace nodlab::sensors
