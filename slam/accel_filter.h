// Causal filters for the accelerometer stream against the noise a nodding servo's direction
// reversals ring into the frame. The paper (sec. IV) runs a real-time high-pass filter on the
// 150 Hz Pixhawk accelerations to remove the ~1 Hz noise at the nod rate before they de-skew the
// LiDAR sweep; a notch cascade at the nod rate and its harmonics is offered beside it because it
// keeps the vehicle's own low-frequency accelerations that a high-pass throws away. The
// compensator feeds them the world-frame linear acceleration, gravity already removed through the
// attitude: filtered in the rotating body frame, the gravity a tilt moves between the axes would
// pass as acceleration.
//
// Both are cascades of biquads (Direct Form II transposed: two state values per stage and axis,
// well conditioned for the low cut-off to sample-rate ratios used here) with coefficients from
// R. Bristow-Johnson, "Cookbook formulae for audio EQ biquad filter coefficients" (the RBJ Audio
// EQ Cookbook), i.e. the bilinear transform of the analogue prototype pre-warped so that the
// digital response at the design frequency equals the analogue one there.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace nodlab::slam {

enum class AccelFilterKind {
  kNone,      // pass-through: output = input
  kHighPass,  // 2nd-order Butterworth high-pass: removes DC (a bias, a tilt error's gravity)
  kNotch,     // notch cascade: DC gain 1, so slow manoeuvres stay in the output
};

// Fixed design of the filter; only the fields of the selected kind are validated and used.
struct AccelFilterConfig {
  // The notch, not the paper's high-pass: at and below the nod rate the vehicle's own
  // acceleration is 7 to 40 times the reversal noise, and the high-pass that removes it with the
  // noise had two to three times the trajectory error (slam/README.md, "The accelerometer
  // filter"). The high-pass stays selectable.
  AccelFilterKind kind = AccelFilterKind::kNotch;
  // Rate of the accelerometer samples [Hz]; the filter assumes they are evenly spaced at it.
  // 150 Hz is the paper's Pixhawk rate.
  double sample_rate_hz = 150.0;
  // High-pass: 2nd-order Butterworth (Q = 1/sqrt(2)) cut-off [Hz], in (0, sample_rate_hz / 2).
  // The paper gives no cut-off, only that the ~1 Hz noise at the nod rate goes; 2 Hz is our
  // choice: one octave above the nod rate, where a 2nd-order slope attenuates 1 Hz to ~0.24
  // (-12 dB) while the faster accelerations that de-skew a sweep pass. Everything slower than
  // the cut-off is lost too.
  double highpass_cutoff_hz = 2.0;
  // Notch: centre frequency [Hz] of the first notch, the nod (sweep) rate, in (0, Nyquist).
  double notch_frequency_hz = 1.0;
  // Number of cascaded notches at k * notch_frequency_hz, k = 1..n: 1 = the fundamental only,
  // n = fundamental + (n - 1) harmonics, because the reversal impulses repeat with the nod and
  // so put lines at its harmonics. Every notch must lie below Nyquist.
  int notch_harmonics = 1;
  // Quality factor of each notch (centre / -3 dB bandwidth), > 0. 2 gives a 0.5 Hz wide notch at
  // 1 Hz: wide enough for a servo whose rate drifts a little, narrow enough to leave 2 Hz at ~0.95.
  double notch_q = 2.0;
};

// One sample in, one sample out; the three axes run identical, independent filters. The
// coefficients are fixed at construction; the only mutable state is the biquad delay line.
class AccelFilter {
 public:
  // Throws std::invalid_argument naming the field for a sample rate <= 0, a cut-off or notch
  // frequency <= 0 or >= Nyquist, Q <= 0, harmonics < 1, or a harmonic at or above Nyquist.
  explicit AccelFilter(const AccelFilterConfig& config);

  // Filters the next sample [m/s^2]. With kHighPass a constant input decays to zero; with kNone
  // and kNotch it passes through unchanged.
  Eigen::Vector3d Filter(const Eigen::Vector3d& accel_mps2);

  // Clears the delay line, e.g. after a gap in the stream, so old samples do not ring on.
  void Reset();

  // Magnitude of the design's frequency response |H(exp(j 2 pi f / fs))| at frequency_hz.
  double GainAt(double frequency_hz) const;

  const AccelFilterConfig& config() const { return config_; }

 private:
  // Normalised so that a0 = 1: y = b0 x + b1 x[-1] + b2 x[-2] - a1 y[-1] - a2 y[-2].
  struct Biquad {
    double b0, b1, b2, a1, a2;
  };
  struct BiquadState {
    Eigen::Vector3d s1 = Eigen::Vector3d::Zero();
    Eigen::Vector3d s2 = Eigen::Vector3d::Zero();
  };

  AccelFilterConfig config_;
  std::vector<Biquad> stages_;      // empty for kNone
  std::vector<BiquadState> state_;  // one per stage
};

}  // namespace nodlab::slam
