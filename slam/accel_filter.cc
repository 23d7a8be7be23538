#include "slam/accel_filter.h"

#include <cmath>
#include <complex>
#include <sstream>
#include <stdexcept>
#include <string>

#include "slam/config_rule.h"

namespace nodlab::slam {
namespace {

void Require(bool ok, const std::string& field, const std::string& rule) {
  RequireField(ok, "AccelFilterConfig", field, rule);
}

std::string NyquistRule(double nyquist_hz) {
  std::ostringstream rule;
  rule << "> 0 and below the Nyquist frequency " << nyquist_hz << " Hz";
  return rule.str();
}

// RBJ Audio EQ Cookbook, common terms: w0 = 2 pi f0 / Fs, alpha = sin(w0) / (2 Q). Using sin and
// cos of w0 directly is the bilinear transform pre-warped at f0 (s = (z - 1) / (z + 1) /
// tan(w0/2)).
struct CookbookTerms {
  double cos_w0;
  double alpha;
};

CookbookTerms Terms(double f0_hz, double sample_rate_hz, double q) {
  const double w0 = 2.0 * M_PI * f0_hz / sample_rate_hz;
  return {std::cos(w0), std::sin(w0) / (2.0 * q)};
}

}  // namespace

AccelFilter::AccelFilter(const AccelFilterConfig& config) : config_(config) {
  const double fs = config.sample_rate_hz;
  Require(fs > 0.0 && std::isfinite(fs), "sample_rate_hz", "> 0 and finite");
  const double nyquist_hz = 0.5 * fs;

  switch (config.kind) {
    case AccelFilterKind::kNone:
      break;
    case AccelFilterKind::kHighPass: {
      const double fc = config.highpass_cutoff_hz;
      Require(fc > 0.0 && fc < nyquist_hz, "highpass_cutoff_hz", NyquistRule(nyquist_hz));
      // Cookbook HPF with Q = 1/sqrt(2): the maximally flat (Butterworth) 2nd-order high-pass.
      const CookbookTerms t = Terms(fc, fs, 1.0 / std::sqrt(2.0));
      const double a0 = 1.0 + t.alpha;
      const double b0 = 0.5 * (1.0 + t.cos_w0) / a0;
      stages_.push_back({b0, -2.0 * b0, b0, -2.0 * t.cos_w0 / a0, (1.0 - t.alpha) / a0});
      break;
    }
    case AccelFilterKind::kNotch: {
      const double f0 = config.notch_frequency_hz;
      Require(f0 > 0.0 && f0 < nyquist_hz, "notch_frequency_hz", NyquistRule(nyquist_hz));
      Require(config.notch_q > 0.0 && std::isfinite(config.notch_q), "notch_q", "> 0 and finite");
      Require(config.notch_harmonics >= 1, "notch_harmonics", ">= 1");
      for (int k = 1; k <= config.notch_harmonics; ++k) {
        const double fk = k * f0;
        if (!(fk < nyquist_hz)) {
          std::ostringstream rule;
          rule << "small enough that every notch is below the Nyquist frequency " << nyquist_hz
               << " Hz, but notch " << k << " is at " << fk << " Hz";
          Require(false, "notch_harmonics", rule.str());
        }
        // Cookbook notch: zeros on the unit circle at +-w0, so the gain there is exactly 0 and
        // 1 at DC and Nyquist.
        const CookbookTerms t = Terms(fk, fs, config.notch_q);
        const double a0 = 1.0 + t.alpha;
        const double b1 = -2.0 * t.cos_w0 / a0;
        stages_.push_back({1.0 / a0, b1, 1.0 / a0, b1, (1.0 - t.alpha) / a0});
      }
      break;
    }
    default:
      Require(false, "kind", "one of kNone, kHighPass, kNotch");
  }
  state_.resize(stages_.size());
}

Eigen::Vector3d AccelFilter::Filter(const Eigen::Vector3d& accel_mps2) {
  Eigen::Vector3d x = accel_mps2;
  for (size_t i = 0; i < stages_.size(); ++i) {
    const Biquad& c = stages_[i];
    BiquadState& s = state_[i];
    const Eigen::Vector3d y = c.b0 * x + s.s1;
    s.s1 = c.b1 * x - c.a1 * y + s.s2;
    s.s2 = c.b2 * x - c.a2 * y;
    x = y;
  }
  return x;
}

void AccelFilter::Reset() {
  for (BiquadState& s : state_) s = BiquadState();
}

double AccelFilter::GainAt(double frequency_hz) const {
  const double w = 2.0 * M_PI * frequency_hz / config_.sample_rate_hz;
  const std::complex<double> z1 = std::polar(1.0, -w);  // z^-1 on the unit circle
  const std::complex<double> z2 = z1 * z1;
  std::complex<double> h = 1.0;
  for (const Biquad& c : stages_) {
    h *= (c.b0 + c.b1 * z1 + c.b2 * z2) / (1.0 + c.a1 * z1 + c.a2 * z2);
  }
  return std::abs(h);
}

}  // namespace nodlab::slam
