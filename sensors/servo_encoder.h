// The AX-18A's Present Position as the host reads it: the host polls at a fixed rate, the servo
// latches its potentiometer, and the reply arrives `latency_s` later (return delay, bus and USB
// adapter). The reading is quantised to the servo's 1024 ticks over 300 degrees, with a little
// potentiometer jitter, and clamps at the ends of the tick range.
#pragma once

#include <cstdint>
#include <random>

#include "sensors/sensor_types.h"

namespace nodlab::sensors {

struct EncoderConfig {
  // Present Position reads per second [Hz].
  double poll_rate_hz = 100.0;
  // From the position latch to the host's receipt [s]: 0.5 ms return delay (the AX-18A's
  // default Return Delay Time of 250 x 2 us), the 1 Mbps transfer, and a USB adapter with its
  // latency timer at 1 ms.
  double latency_s = 0.002;
  // Potentiometer jitter before quantisation [ticks, 1 sigma]; assumed, not from a datasheet.
  double jitter_ticks = 0.3;
};

class ServoEncoder {
 public:
  ServoEncoder(const EncoderConfig& config, uint64_t seed);

  // The tick the servo reports for a shaft at this angle (0 = LiDAR level).
  uint16_t Read(double angle_rad);
  const EncoderConfig& config() const { return config_; }

 private:
  EncoderConfig config_;
  std::mt19937_64 rng_;
};

// Quantisation alone: the nearest tick, clamped to 0..1023.
uint16_t AngleToTick(double angle_rad);

}  // namespace nodlab::sensors
