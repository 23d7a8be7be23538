#include "sensors/servo_encoder.h"

#include <algorithm>
#include <cmath>

namespace nodlab::sensors {

ServoEncoder::ServoEncoder(const EncoderConfig& config, uint64_t seed)
    : config_(config), rng_(seed) {}

uint16_t ServoEncoder::Read(double angle_rad) {
  double jitter_rad = 0.0;
  if (config_.jitter_ticks > 0.0) {
    jitter_rad = config_.jitter_ticks * Ax18a::kRadPerTick *
                 std::normal_distribution<double>(0.0, 1.0)(rng_);
  }
  return AngleToTick(angle_rad + jitter_rad);
}

uint16_t AngleToTick(double angle_rad) {
  const long tick = Ax18a::kCentreTick + std::lround(angle_rad / Ax18a::kRadPerTick);
  return static_cast<uint16_t>(std::clamp(tick, 0l, long{Ax18a::kMaxTick}));
}

}  // namespace nodlab::sensors
