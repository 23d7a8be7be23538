#include "slam/sweep_detector.h"

#include <cmath>

namespace nodlab::slam {

std::optional<double> SweepDetector::Add(double t_s, double angle_rad) {
  if (!started_) {
    started_ = true;
    start_angle_rad_ = extreme_rad_ = angle_rad;
    extreme_first_s_ = extreme_last_s_ = t_s;
    return std::nullopt;
  }
  if (direction_ == 0) {
    if (std::abs(angle_rad - start_angle_rad_) < hysteresis_rad_) return std::nullopt;
    direction_ = angle_rad > start_angle_rad_ ? 1 : -1;
    extreme_rad_ = angle_rad;
    extreme_first_s_ = extreme_last_s_ = t_s;
    return std::nullopt;
  }
  const double ahead = direction_ * (angle_rad - extreme_rad_);
  if (ahead > 0.0) {
    extreme_rad_ = angle_rad;
    extreme_first_s_ = extreme_last_s_ = t_s;
  } else if (ahead == 0.0) {
    extreme_last_s_ = t_s;
  } else if (-ahead >= hysteresis_rad_) {
    const double reversal_s = 0.5 * (extreme_first_s_ + extreme_last_s_);
    direction_ = -direction_;
    extreme_rad_ = angle_rad;
    extreme_first_s_ = extreme_last_s_ = t_s;
    return reversal_s;
  }
  return std::nullopt;
}

}  // namespace nodlab::slam
