#include "slam/servo_track.h"

#include <algorithm>
#include <cassert>
#include <limits>

namespace nodlab::slam {

bool ServoTrack::Add(const sensors::ServoSample& sample) {
  const double t = sample.t_s - latency_s_;
  if (!samples_.empty() && t <= samples_.back().t_s) return false;
  samples_.push_back({t, sensors::Ax18a::TickToRad(sample.position_tick)});
  return true;
}

double ServoTrack::latest_s() const {
  return samples_.empty() ? -std::numeric_limits<double>::infinity() : samples_.back().t_s;
}

double ServoTrack::AngleAt(double t_s) const {
  assert(Covers(t_s));
  const auto after = std::lower_bound(samples_.begin(), samples_.end(), t_s,
                                      [](const Latched& s, double t) { return s.t_s < t; });
  if (after == samples_.begin()) return after->angle_rad;
  const Latched& a = *(after - 1);
  const double w = (t_s - a.t_s) / (after->t_s - a.t_s);
  return a.angle_rad + w * (after->angle_rad - a.angle_rad);
}

void ServoTrack::DropBefore(double t_s) {
  while (samples_.size() > 2 && samples_[1].t_s <= t_s) samples_.pop_front();
}

}  // namespace nodlab::slam
