// The servo-reversal vibration: one reversal rings the frame's mode with the configured peak,
// frequency and damping; a nodding servo seen through the 150 Hz IMU has spectral lines at the
// sweep rate's harmonics, strongest near the mode.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <vector>

#include "sensors/imu_model.h"
#include "sensors/reversal_vibration.h"

using nodlab::sensors::ImuConfig;
using nodlab::sensors::ImuModel;
using nodlab::sensors::ImuTruth;
using nodlab::sensors::ReversalVibration;
using nodlab::sensors::VibrationConfig;

namespace {

constexpr double kDt_s = 1e-3;

// The response, projected on the configured direction, to one reversal +pi -> -pi rad/s at the
// start of step 1, sampled at the end of steps 1..steps.
std::vector<double> Ring(const VibrationConfig& config, double dt_s, int steps) {
  ReversalVibration vibration(config);
  REQUIRE(vibration.Step(M_PI, dt_s).norm() == 0.0);  // first call: no previous rate
  const Eigen::Vector3d direction = config.direction_body.normalized();
  std::vector<double> out;
  for (int i = 0; i < steps; ++i) {
    const Eigen::Vector3d a = vibration.Step(-M_PI, dt_s);
    const double along = a.dot(direction);
    REQUIRE((a - along * direction).norm() <= 1e-12 * (1.0 + std::abs(along)));
    out.push_back(along);
  }
  return out;
}

struct Peak {
  double t_s;
  double value;
};

// Local maxima refined by a parabola through the three samples around each.
std::vector<Peak> Peaks(const std::vector<double>& x, double dt_s) {
  std::vector<Peak> peaks;
  for (size_t i = 1; i + 1 < x.size(); ++i) {
    if (x[i] <= x[i - 1] || x[i] < x[i + 1]) continue;
    const double curvature = x[i - 1] - 2.0 * x[i] + x[i + 1];
    const double offset = 0.5 * (x[i - 1] - x[i + 1]) / curvature;
    // Sample i is at the end of step i + 1, i.e. (i + 1) dt after the impulse.
    peaks.push_back({(i + 1 + offset) * dt_s, x[i] - 0.25 * (x[i - 1] - x[i + 1]) * offset});
  }
  return peaks;
}

// |DFT|^2 at bin j of a real series, by direct summation with an exact twiddle table.
class Dft {
 public:
  explicit Dft(const std::vector<double>& x) : x_(x), twiddle_(x.size()) {
    for (size_t n = 0; n < x.size(); ++n) twiddle_[n] = std::polar(1.0, -2.0 * M_PI * n / x.size());
  }
  double Power(size_t j) const {
    std::complex<double> sum = 0.0;
    for (size_t n = 0; n < x_.size(); ++n) sum += x_[n] * twiddle_[(j * n) % x_.size()];
    return std::norm(sum);
  }

 private:
  const std::vector<double>& x_;
  std::vector<std::complex<double>> twiddle_;
};

}  // namespace

TEST_CASE("one reversal rings with peak gain * dw at the mode's frequency and damping",
          "[vibration]") {
  const VibrationConfig config;  // 30 Hz, zeta 0.05, 0.3 m/s^2 per rad/s
  const auto ring = Ring(config, kDt_s, 1000);
  const double dw_radps = 2.0 * M_PI;
  const double peak = *std::max_element(ring.begin(), ring.end());
  // Sampling at 1 ms can miss the crest of a 30 Hz wave by at most 1 - cos(pi * 30 / 1000).
  CHECK(peak == Approx(config.gain_mps2_per_radps * dw_radps).epsilon(0.006));
  CHECK(peak == Approx(1.885).epsilon(0.01));  // the header's ~1.9 m/s^2 default burst

  const auto peaks = Peaks(ring, kDt_s);
  REQUIRE(peaks.size() >= 11);
  const double zeta = config.damping_ratio;
  const double damped_hz = config.frequency_hz * std::sqrt(1.0 - zeta * zeta);
  CHECK((peaks[10].t_s - peaks[0].t_s) / 10.0 == Approx(1.0 / damped_hz).epsilon(0.002));
  const double decay = std::exp(-2.0 * M_PI * zeta / std::sqrt(1.0 - zeta * zeta));
  for (int i = 0; i < 10; ++i) {
    INFO("peak " << i);
    CHECK(peaks[i + 1].value / peaks[i].value == Approx(decay).epsilon(0.01));
  }
  CHECK(peaks[0].value == Approx(config.gain_mps2_per_radps * dw_radps).epsilon(0.002));
}

TEST_CASE("the closed-form step is exact against the analytic impulse response", "[vibration]") {
  VibrationConfig stiff;
  stiff.frequency_hz = 100.0;  // 10 steps per period at 1 ms
  stiff.damping_ratio = 0.02;
  stiff.gain_mps2_per_radps = 0.5;
  stiff.direction_body = Eigen::Vector3d(0.0, 3.0, 4.0);  // normalised by the model
  for (const VibrationConfig& config : {VibrationConfig{}, stiff}) {
    const double w = 2.0 * M_PI * config.frequency_hz;
    const double zeta = config.damping_ratio;
    const double wd = w * std::sqrt(1.0 - zeta * zeta);
    // First crest of w/wd e^(-zeta w t) sin(wd t), found numerically rather than by the header's
    // closed form.
    double crest = 0.0;
    for (double t = 0.0; t < 1.0 / config.frequency_hz; t += 1e-7) {
      crest = std::max(crest, w / wd * std::exp(-zeta * w * t) * std::sin(wd * t));
    }
    for (double dt_s : {1e-3, 1e-4}) {
      const auto ring = Ring(config, dt_s, static_cast<int>(0.2 / dt_s));
      for (size_t i = 0; i < ring.size(); ++i) {
        const double t = (i + 1) * dt_s;
        const double expected = config.gain_mps2_per_radps * 2.0 * M_PI / crest * w / wd *
                                std::exp(-zeta * w * t) * std::sin(wd * t);
        REQUIRE(ring[i] == Approx(expected).margin(1e-6));
      }
    }
  }
}

TEST_CASE("a nodding servo seen by the IMU has lines at the sweep harmonics, largest near the mode",
          "[vibration]") {
  const VibrationConfig config;
  ReversalVibration vibration(config);
  ImuConfig quiet;
  quiet.white_noise = quiet.bias = quiet.attitude_error = false;
  ImuModel imu(quiet, 1);
  // +-pi/2 at 1 sweep/s: the rate is +-pi rad/s, reversing every second. Integer step counts keep
  // the reversals exactly on the 1 ms grid.
  const int steps_per_sweep = 1000, skip_samples = 300;  // let the start transient decay 2 s
  std::vector<double> x;
  for (int i = 0; i < 34 * steps_per_sweep; ++i) {
    const double rate_radps = (i / steps_per_sweep) % 2 == 0 ? M_PI : -M_PI;
    ImuTruth truth;
    truth.t_s = (i + 1) * kDt_s;
    truth.dt_s = kDt_s;
    truth.specific_force_body_mps2 =
        Eigen::Vector3d(0.0, 0.0, 9.81) + vibration.Step(rate_radps, kDt_s);
    if (auto s = imu.Add(truth)) x.push_back(s->accel_mps2.x());
  }
  REQUIRE(x.size() == 34 * 150);
  x.erase(x.begin(), x.begin() + skip_samples);  // 32 s: bins are 1/32 Hz
  const Dft dft(x);
  const int bins_per_hz = 32;
  for (int harmonic = 1; harmonic <= 5; ++harmonic) {
    INFO("harmonic " << harmonic << " Hz");
    const double line = dft.Power(harmonic * bins_per_hz);
    CHECK(line > 1e3 * dft.Power(harmonic * bins_per_hz + bins_per_hz / 2));
    CHECK(line > 1e3 * dft.Power(harmonic * bins_per_hz + bins_per_hz / 4));
  }
  size_t strongest = 1;
  for (size_t j = 1; j < x.size() / 2; ++j) {
    if (dft.Power(j) > dft.Power(strongest)) strongest = j;
  }
  CHECK(static_cast<double>(strongest) / bins_per_hz == Approx(config.frequency_hz).margin(1.0));
}

TEST_CASE("disabled, or without reversals, the vibration is exactly zero", "[vibration]") {
  VibrationConfig off;
  off.enabled = false;
  ReversalVibration disabled(off);
  ReversalVibration steady{VibrationConfig{}};
  for (int i = 0; i < 3000; ++i) {
    const double rate_radps = (i / 1000) % 2 == 0 ? M_PI : -M_PI;
    REQUIRE(disabled.Step(rate_radps, kDt_s) == Eigen::Vector3d::Zero());
    REQUIRE(steady.Step(1.5, kDt_s) == Eigen::Vector3d::Zero());
  }
}

TEST_CASE("bad vibration configuration is rejected with the field's name", "[vibration]") {
  VibrationConfig bad;
  bad.damping_ratio = 1.0;
  CHECK_THROWS_WITH(ReversalVibration(bad), Catch::Contains("damping_ratio"));
  bad = VibrationConfig{};
  bad.frequency_hz = 0.0;
  CHECK_THROWS_WITH(ReversalVibration(bad), Catch::Contains("frequency_hz"));
  bad = VibrationConfig{};
  bad.direction_body = Eigen::Vector3d::Zero();
  CHECK_THROWS_WITH(ReversalVibration(bad), Catch::Contains("direction_body"));
  ReversalVibration ok{VibrationConfig{}};
  CHECK_THROWS_AS(ok.Step(0.0, 0.0), std::invalid_argument);
}
