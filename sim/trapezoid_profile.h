// A rest-to-rest move with bounded rate and acceleration (trapezoidal rate profile): the shape of
// every leg, climb and turn that the trajectory generator emits.
#pragma once

namespace nodlab::sim {

struct ProfileSample {
  double s = 0.0;  // distance covered
  double v = 0.0;  // rate
  double a = 0.0;  // acceleration
};

class TrapezoidProfile {
 public:
  // distance >= 0, max_rate > 0, max_accel > 0, in any consistent units (m or rad).
  TrapezoidProfile(double distance, double max_rate, double max_accel);

  double duration_s() const { return 2.0 * ramp_s_ + cruise_s_; }
  // Peak rate actually reached (below max_rate when the move is too short to reach it).
  double peak_rate() const { return peak_rate_; }
  ProfileSample Sample(double t_s) const;

 private:
  double distance_;
  double accel_;
  double peak_rate_;
  double ramp_s_;
  double cruise_s_;
};

}  // namespace nodlab::sim
