// Finds the servo's direction changes in the encoder stream, which bound the sweeps (one sweep is
// one half-nod). The encoder is quantised to 0.29 degree ticks and jitters by a tick, so a
// reversal is declared only once the angle has come back from its extreme by a hysteresis, and
// it is placed in the middle of the run of samples at the extreme tick.
#pragma once

#include <optional>

namespace nodlab::slam {

class SweepDetector {
 public:
  // hysteresis_rad: how far the angle must come back from an extreme to count as a reversal.
  explicit SweepDetector(double hysteresis_rad) : hysteresis_rad_(hysteresis_rad) {}

  // Takes the next latched encoder angle; returns the time of a reversal once it is certain.
  std::optional<double> Add(double t_s, double angle_rad);

 private:
  double hysteresis_rad_;
  int direction_ = 0;  // +1 rising, -1 falling, 0 not yet known
  bool started_ = false;
  double start_angle_rad_ = 0.0;
  double extreme_rad_ = 0.0;
  double extreme_first_s_ = 0.0;  // first and last sample at the extreme value
  double extreme_last_s_ = 0.0;
};

}  // namespace nodlab::slam
