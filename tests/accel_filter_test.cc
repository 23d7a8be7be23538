// The accelerometer filters: measured steady-state gains of sinusoids against the design's
// response and against the analogue prototypes evaluated at the pre-warped frequency (which the
// bilinear transform maps exactly onto the digital response), gravity handling, and validation.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "slam/accel_filter.h"

using nodlab::slam::AccelFilter;
using nodlab::slam::AccelFilterConfig;
using nodlab::slam::AccelFilterKind;

namespace {

constexpr double kFs_hz = 150.0;
// Long enough for the slowest design here (the 1 Hz, Q = 2 notch, pole radius ~0.9896 per
// sample) to ring down below 1e-6 of the input: 0.9896^3000 ~ 2e-14.
constexpr int kTransientSamples = 3000;
// 10 s: a whole number of periods of every test frequency at 150 Hz (0.2 Hz: 2, 60 Hz: 600), so
// the projection below is exact for a pure sinusoid.
constexpr int kMeasureSamples = 1500;

AccelFilterConfig HighPass(double cutoff_hz) {
  AccelFilterConfig config;
  config.kind = AccelFilterKind::kHighPass;
  config.sample_rate_hz = kFs_hz;
  config.highpass_cutoff_hz = cutoff_hz;
  return config;
}

AccelFilterConfig Notch(double frequency_hz, int harmonics, double q) {
  AccelFilterConfig config;
  config.kind = AccelFilterKind::kNotch;
  config.sample_rate_hz = kFs_hz;
  config.notch_frequency_hz = frequency_hz;
  config.notch_harmonics = harmonics;
  config.notch_q = q;
  return config;
}

// Steady-state amplitude ratio of a unit sinusoid at frequency_hz on axis `axis`, from the
// projection of the output onto sin and cos over whole periods.
double MeasuredGain(const AccelFilterConfig& config, double frequency_hz, int axis = 0) {
  AccelFilter filter(config);
  double in_phase = 0.0, quadrature = 0.0;
  for (int n = 0; n < kTransientSamples + kMeasureSamples; ++n) {
    const double phase = 2.0 * M_PI * frequency_hz * n / kFs_hz;
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    a[axis] = std::sin(phase);
    const Eigen::Vector3d y = filter.Filter(a);
    if (n < kTransientSamples) continue;
    in_phase += y[axis] * std::sin(phase);
    quadrature += y[axis] * std::cos(phase);
  }
  return 2.0 / kMeasureSamples * std::hypot(in_phase, quadrature);
}

// Frequency normalised for the analogue prototype: tan(pi f / fs) / tan(pi f0 / fs).
double Prewarped(double f_hz, double f0_hz) {
  return std::tan(M_PI * f_hz / kFs_hz) / std::tan(M_PI * f0_hz / kFs_hz);
}

// |H| of the 2nd-order Butterworth high-pass s^2 / (s^2 + sqrt(2) s + 1).
double ButterworthHighPass(double w) { return w * w / std::sqrt(1.0 + w * w * w * w); }

// |H| of the notch (s^2 + 1) / (s^2 + s / Q + 1).
double AnalogueNotch(double w, double q) {
  const double num = std::abs(1.0 - w * w);
  return num / std::hypot(1.0 - w * w, w / q);
}

}  // namespace

TEST_CASE("High-pass measured gains match the design and the Butterworth prototype", "[slam]") {
  const double fc_hz = 2.0;
  const AccelFilterConfig config = HighPass(fc_hz);
  const AccelFilter filter(config);
  for (double f_hz : {0.2, 1.0, 2.0, 5.0, 20.0, 60.0}) {
    CAPTURE(f_hz);
    const double design = filter.GainAt(f_hz);
    CHECK(design == Approx(ButterworthHighPass(Prewarped(f_hz, fc_hz))).epsilon(0).margin(1e-6));
    CHECK(MeasuredGain(config, f_hz) == Approx(design).epsilon(0.01));
  }
  // A point the design formula and the prototype would not share if the pre-warping were wrong.
  CHECK(filter.GainAt(1.0) == Approx(0.2424).margin(1e-4));
}

TEST_CASE("High-pass is 3 dB down at its cut-off", "[slam]") {
  for (double fc_hz : {0.5, 2.0, 30.0}) {
    CAPTURE(fc_hz);
    const AccelFilterConfig config = HighPass(fc_hz);
    CHECK(AccelFilter(config).GainAt(fc_hz) == Approx(1.0 / std::sqrt(2.0)).margin(1e-12));
    CHECK(MeasuredGain(config, fc_hz) == Approx(1.0 / std::sqrt(2.0)).epsilon(0.01));
  }
}

TEST_CASE("High-pass removes gravity and notch keeps it", "[slam]") {
  const Eigen::Vector3d gravity_mps2(0.3, -0.2, 9.81);
  AccelFilter high_pass(HighPass(2.0));
  AccelFilter notch(Notch(1.0, 3, 2.0));
  Eigen::Vector3d hp_out, notch_out;
  for (int n = 0; n < kTransientSamples; ++n) {
    hp_out = high_pass.Filter(gravity_mps2);
    notch_out = notch.Filter(gravity_mps2);
  }
  CHECK(hp_out.norm() < 1e-9);
  CHECK((notch_out - gravity_mps2).norm() < 1e-6);
  CHECK(high_pass.GainAt(0.0) == Approx(0.0).margin(1e-15));
  CHECK(notch.GainAt(0.0) == Approx(1.0).margin(1e-12));
}

TEST_CASE("Notch attenuates its frequency by more than 40 dB", "[slam]") {
  const AccelFilterConfig config = Notch(1.0, 1, 2.0);
  const AccelFilter filter(config);
  CHECK(filter.GainAt(1.0) < 1e-9);
  CHECK(MeasuredGain(config, 1.0) < 0.01);
  // Fundamental only: the 2 Hz harmonic passes (prototype: 3 / sqrt(10) ~ 0.949).
  CHECK(MeasuredGain(config, 2.0) > 0.9);
  for (double f_hz : {0.2, 2.0, 5.0, 20.0, 60.0}) {
    CAPTURE(f_hz);
    CHECK(filter.GainAt(f_hz) == Approx(AnalogueNotch(Prewarped(f_hz, 1.0), 2.0)).margin(1e-6));
  }
  CHECK(MeasuredGain(config, 20.0) == Approx(1.0).margin(0.01));
  CHECK(MeasuredGain(config, 60.0) == Approx(1.0).margin(0.01));
}

TEST_CASE("Notch cascade attenuates the enabled harmonics", "[slam]") {
  const AccelFilterConfig config = Notch(1.0, 3, 2.0);
  for (double f_hz : {1.0, 2.0, 3.0}) {
    CAPTURE(f_hz);
    CHECK(MeasuredGain(config, f_hz) < 0.01);
  }
  CHECK(MeasuredGain(config, 4.0) > 0.5);  // the 4th line is not enabled
  CHECK(MeasuredGain(config, 20.0) == Approx(1.0).margin(0.01));
  const AccelFilter filter(config);
  CHECK(MeasuredGain(config, 5.0) == Approx(filter.GainAt(5.0)).epsilon(0.01));
}

TEST_CASE("Axes are filtered identically and independently", "[slam]") {
  const AccelFilterConfig config = HighPass(2.0);
  const double x_gain = MeasuredGain(config, 5.0, 0);
  CHECK(MeasuredGain(config, 5.0, 1) == Approx(x_gain).epsilon(1e-12));
  CHECK(MeasuredGain(config, 5.0, 2) == Approx(x_gain).epsilon(1e-12));
  // An input on x alone leaves y and z at exactly zero.
  AccelFilter filter(config);
  for (int n = 0; n < 100; ++n) {
    const Eigen::Vector3d y = filter.Filter(Eigen::Vector3d(std::sin(0.1 * n), 0.0, 0.0));
    REQUIRE(y[1] == 0.0);
    REQUIRE(y[2] == 0.0);
  }
}

TEST_CASE("Reset makes the filter behave as a new one", "[slam]") {
  AccelFilter used(Notch(1.0, 2, 2.0));
  for (int n = 0; n < 500; ++n)
    used.Filter(Eigen::Vector3d(9.81, std::cos(0.05 * n), 1.0 * (n % 7)));
  used.Reset();
  AccelFilter fresh(Notch(1.0, 2, 2.0));
  for (int n = 0; n < 50; ++n) {
    const Eigen::Vector3d a(std::sin(0.2 * n), 1.0, -9.81);
    REQUIRE(used.Filter(a) == fresh.Filter(a));
  }
}

TEST_CASE("kNone is the identity", "[slam]") {
  AccelFilterConfig config;
  config.kind = AccelFilterKind::kNone;
  AccelFilter filter(config);
  for (int n = 0; n < 100; ++n) {
    const Eigen::Vector3d a(std::sin(0.3 * n), 9.81 + n, -1e-3 * n * n);
    REQUIRE(filter.Filter(a) == a);
  }
  CHECK(filter.GainAt(0.0) == 1.0);
  CHECK(filter.GainAt(37.0) == 1.0);
}

TEST_CASE("Bad configs throw naming the field", "[slam]") {
  using Catch::Matchers::Contains;
  AccelFilterConfig config = HighPass(75.0);  // at Nyquist
  CHECK_THROWS_WITH(AccelFilter(config), Contains("highpass_cutoff_hz"));
  config.highpass_cutoff_hz = 0.0;
  CHECK_THROWS_WITH(AccelFilter(config), Contains("highpass_cutoff_hz"));
  config.highpass_cutoff_hz = -1.0;
  CHECK_THROWS_WITH(AccelFilter(config), Contains("highpass_cutoff_hz"));
  config.highpass_cutoff_hz = std::nan("");
  CHECK_THROWS_WITH(AccelFilter(config), Contains("highpass_cutoff_hz"));

  config = HighPass(2.0);
  config.sample_rate_hz = 0.0;
  CHECK_THROWS_WITH(AccelFilter(config), Contains("sample_rate_hz"));

  CHECK_THROWS_WITH(AccelFilter(Notch(1.0, 1, 0.0)), Contains("notch_q"));
  CHECK_THROWS_WITH(AccelFilter(Notch(1.0, 1, -2.0)), Contains("notch_q"));
  CHECK_THROWS_WITH(AccelFilter(Notch(1.0, 0, 2.0)), Contains("notch_harmonics"));
  CHECK_THROWS_WITH(AccelFilter(Notch(0.0, 1, 2.0)), Contains("notch_frequency_hz"));
  CHECK_THROWS_WITH(AccelFilter(Notch(80.0, 1, 2.0)), Contains("notch_frequency_hz"));
  // 30 Hz is fine; its 3rd harmonic at 90 Hz is above the 75 Hz Nyquist frequency.
  CHECK_NOTHROW(AccelFilter(Notch(30.0, 2, 2.0)));
  CHECK_THROWS_WITH(AccelFilter(Notch(30.0, 3, 2.0)),
                    Contains("notch_harmonics") && Contains("90 Hz"));
  // Exactly at Nyquist has no notch to place (sin(w0) = 0).
  CHECK_THROWS_WITH(AccelFilter(Notch(25.0, 3, 2.0)), Contains("notch_harmonics"));

  // Fields of the kinds not selected are not used, so they are not checked.
  config = HighPass(2.0);
  config.notch_q = -1.0;
  CHECK_NOTHROW(AccelFilter(config));
}
