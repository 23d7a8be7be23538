// The servo angle over time as the host knows it: encoder samples placed at the instant the
// servo latched them (receipt time minus the known latency), interpolated linearly between.
// Between two 10 ms polls the nod moves about 1.8 degrees at its rated rate, so linear
// interpolation is exact on the straight parts of the nod and errs only around reversals.
#pragma once

#include <deque>
#include <vector>

#include "sensors/sensor_types.h"

namespace nodlab::slam {

class ServoTrack {
 public:
  explicit ServoTrack(double latency_s) : latency_s_(latency_s) {}

  // Samples in increasing time. Returns false (and ignores it) for one out of order.
  bool Add(const sensors::ServoSample& sample);
  bool Covers(double t_s) const {
    return samples_.size() >= 2 && t_s >= samples_.front().t_s && t_s <= samples_.back().t_s;
  }
  // Latch time of the newest sample [s]; -inf when empty.
  double latest_s() const;
  // Asserts Covers(t_s).
  double AngleAt(double t_s) const;
  // AngleAt(t0_s + k step_s) for k = 0 .. count - 1, in one pass over the samples. Asserts that
  // the track covers them all.
  void AnglesAt(double t0_s, double step_s, int count, std::vector<double>* angles_rad) const;
  // Forgets samples no longer needed for times >= t_s.
  void DropBefore(double t_s);

 private:
  struct Latched {
    double t_s;
    double angle_rad;
  };
  double latency_s_;
  std::deque<Latched> samples_;
};

}  // namespace nodlab::slam
