// The AX-18A's Present Position: its quantisation to ticks and its potentiometer jitter, against
// the distribution a Gaussian jitter before rounding must give.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>

#include "sensors/servo_encoder.h"

using namespace nodlab;
using sensors::Ax18a;

namespace {

// P(N(mean, sigma) < x).
double NormalCdf(double x, double mean, double sigma) {
  return 0.5 * std::erfc(-(x - mean) / (sigma * std::sqrt(2.0)));
}

// How often each tick is read for a shaft `offset_ticks` from the centre tick's angle.
std::map<int, double> ReadFrequencies(double offset_ticks, double jitter_ticks, int reads) {
  sensors::EncoderConfig config;
  config.jitter_ticks = jitter_ticks;
  sensors::ServoEncoder encoder(config, 7);
  std::map<int, double> frequency;
  for (int i = 0; i < reads; ++i) {
    const int tick = encoder.Read(offset_ticks * Ax18a::kRadPerTick) - Ax18a::kCentreTick;
    frequency[tick] += 1.0 / reads;
  }
  return frequency;
}

}  // namespace

TEST_CASE("the encoder rounds to the nearest of 1024 ticks and clamps at the ends", "[sensors]") {
  CHECK(sensors::AngleToTick(0.0) == Ax18a::kCentreTick);
  CHECK(sensors::AngleToTick(0.49 * Ax18a::kRadPerTick) == Ax18a::kCentreTick);
  CHECK(sensors::AngleToTick(0.51 * Ax18a::kRadPerTick) == Ax18a::kCentreTick + 1);
  CHECK(sensors::AngleToTick(-1.51 * Ax18a::kRadPerTick) == Ax18a::kCentreTick - 2);
  // 150 degrees either side of the centre is the servo's whole range.
  CHECK(sensors::AngleToTick(-3.0) == 0);
  CHECK(sensors::AngleToTick(3.0) == Ax18a::kMaxTick);
  sensors::EncoderConfig still;
  still.jitter_ticks = 0.0;
  sensors::ServoEncoder encoder(still, 1);
  for (int i = 0; i < 100; ++i) CHECK(encoder.Read(0.3) == sensors::AngleToTick(0.3));
}

TEST_CASE("the encoder's jitter spreads reads over neighbouring ticks as a Gaussian would",
          "[sensors]") {
  const double sigma = 0.3;  // the default, in ticks
  REQUIRE(sensors::EncoderConfig{}.jitter_ticks == sigma);
  const int reads = 40'000;
  // Tick k is read when offset + jitter falls in [k - 0.5, k + 0.5).
  const auto p_tick = [&](int tick, double offset) {
    return NormalCdf(tick + 0.5, offset, sigma) - NormalCdf(tick - 0.5, offset, sigma);
  };
  for (const double offset : {0.0, 0.25, 0.5}) {
    const std::map<int, double> frequency = ReadFrequencies(offset, sigma, reads);
    double mean = 0.0, expected_mean = 0.0, expected_square = 0.0;
    for (int tick = -3; tick <= 3; ++tick) {
      const double p = p_tick(tick, offset);
      const auto read = frequency.find(tick);
      const double f = read == frequency.end() ? 0.0 : read->second;
      CHECK(f == Approx(p).margin(4.0 * std::sqrt(p * (1.0 - p) / reads) + 1e-4));
      mean += tick * f;
      expected_mean += tick * p;
      expected_square += tick * tick * p;
    }
    double total = 0.0;
    for (const auto& [tick, f] : frequency) total += f;
    CHECK(total == Approx(1.0));  // nothing read beyond 3 ticks (8 sigma)
    const double sd = std::sqrt(expected_square - expected_mean * expected_mean);
    CHECK(mean == Approx(expected_mean).margin(4.0 * sd / std::sqrt(reads)));
  }
  // Half a tick off, the two ticks either side are read equally often; at the centre, about one
  // read in ten leaves it (2 (1 - Phi(0.5 / 0.3)) = 0.096).
  CHECK(p_tick(0, 0.5) == Approx(p_tick(1, 0.5)));
  CHECK(1.0 - p_tick(0, 0.0) == Approx(0.0956).margin(0.001));
}
