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

namespace {

// The angle at t_s on the segment that ends at the first sample not before t_s.
template <typename Iterator>
double Interpolate(Iterator begin, Iterator after, double t_s) {
  if (after == begin) return after->angle_rad;
  const auto& a = *(after - 1);
  const double w = (t_s - a.t_s) / (after->t_s - a.t_s);
  return a.angle_rad + w * (after->angle_rad - a.angle_rad);
}

}  // namespace

double ServoTrack::AngleAt(double t_s) const {
  assert(Covers(t_s));
  const auto after = std::lower_bound(samples_.begin(), samples_.end(), t_s,
                                      [](const Latched& s, double t) { return s.t_s < t; });
  return Interpolate(samples_.begin(), after, t_s);
}

void ServoTrack::AnglesAt(double t0_s, double step_s, int count,
                          std::vector<double>* angles_rad) const {
  angles_rad->resize(count);
  if (count == 0) return;
  assert(Covers(t0_s) && Covers(t0_s + (count - 1) * step_s));
  auto after = std::lower_bound(samples_.begin(), samples_.end(), t0_s,
                                [](const Latched& s, double t) { return s.t_s < t; });
  for (int k = 0; k < count; ++k) {
    const double t_s = t0_s + k * step_s;
    while (after->t_s < t_s) ++after;
    (*angles_rad)[k] = Interpolate(samples_.begin(), after, t_s);
  }
}

void ServoTrack::DropBefore(double t_s) {
  while (samples_.size() > 2 && samples_[1].t_s <= t_s) samples_.pop_front();
}

}  // namespace nodlab::slam
