#include "sensors/motion_history.h"

#include <algorithm>
#include <cassert>

namespace nodlab::sensors {

void MotionHistory::Add(const MotionSample& sample) {
  assert(samples_.empty() || sample.t_s > samples_.back().t_s);
  samples_.push_back(sample);
  while (samples_.size() > 2 && samples_.back().t_s - samples_[1].t_s >= span_s_) {
    samples_.pop_front();
  }
}

MotionSample MotionHistory::At(double t_s) const {
  assert(Covers(t_s));
  const auto after = std::lower_bound(samples_.begin(), samples_.end(), t_s,
                                      [](const MotionSample& s, double t) { return s.t_s < t; });
  if (after == samples_.begin()) return *after;
  return Interpolate(*(after - 1), *after, t_s);
}

std::vector<MotionSample> MotionHistory::Bracket(double from_s, double to_s) const {
  assert(Covers(from_s) && Covers(to_s) && from_s <= to_s);
  const auto by_time = [](const MotionSample& s, double t) { return s.t_s < t; };
  auto first = std::lower_bound(samples_.begin(), samples_.end(), from_s, by_time);
  if (first != samples_.begin() && first->t_s > from_s) --first;
  const auto last = std::lower_bound(first, samples_.end(), to_s, by_time);
  return std::vector<MotionSample>(first, last + 1);
}

MotionSample Interpolate(const MotionSample& a, const MotionSample& b, double t_s) {
  const double w = (t_s - a.t_s) / (b.t_s - a.t_s);
  MotionSample s;
  s.t_s = t_s;
  s.p_world_body = a.p_world_body + w * (b.p_world_body - a.p_world_body);
  // Same hemisphere, so the blend takes the short way.
  const double sign = a.q_world_body.dot(b.q_world_body) < 0.0 ? -1.0 : 1.0;
  s.q_world_body.coeffs() =
      (1.0 - w) * a.q_world_body.coeffs() + sign * w * b.q_world_body.coeffs();
  s.q_world_body.normalize();
  s.servo_angle_rad = a.servo_angle_rad + w * (b.servo_angle_rad - a.servo_angle_rad);
  return s;
}

}  // namespace nodlab::sensors
