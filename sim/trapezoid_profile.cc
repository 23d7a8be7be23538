#include "sim/trapezoid_profile.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace nodlab::sim {

TrapezoidProfile::TrapezoidProfile(double distance, double max_rate, double max_accel)
    : distance_(distance), accel_(max_accel) {
  assert(distance >= 0.0 && max_rate > 0.0 && max_accel > 0.0);
  // Triangle profile when the move is too short to reach max_rate.
  peak_rate_ = std::min(max_rate, std::sqrt(distance * max_accel));
  ramp_s_ = peak_rate_ > 0.0 ? peak_rate_ / max_accel : 0.0;
  const double ramp_distance = peak_rate_ * ramp_s_;  // both ramps together
  cruise_s_ = peak_rate_ > 0.0 ? (distance - ramp_distance) / peak_rate_ : 0.0;
}

ProfileSample TrapezoidProfile::Sample(double t_s) const {
  const double t = std::clamp(t_s, 0.0, duration_s());
  if (t < ramp_s_) {
    return {0.5 * accel_ * t * t, accel_ * t, accel_};
  }
  if (t < ramp_s_ + cruise_s_) {
    const double ramp_distance = 0.5 * peak_rate_ * ramp_s_;
    return {ramp_distance + peak_rate_ * (t - ramp_s_), peak_rate_, 0.0};
  }
  const double remaining = duration_s() - t;
  if (t >= duration_s()) return {distance_, 0.0, 0.0};
  return {distance_ - 0.5 * accel_ * remaining * remaining, accel_ * remaining, -accel_};
}

}  // namespace nodlab::sim
