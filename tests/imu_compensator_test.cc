// The IMU compensator against motions with known answers: a constant turn has no deviation from
// LOAM's linear interpolation, a constant acceleration deviates by the parabola's sag, gravity is
// removed through the attitude before any filter, and each part switches off.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "slam/imu_compensator.h"
#include "slam/registration.h"

using namespace nodlab;
using Eigen::Vector3d;

namespace {

// The de-skew's bias estimate where a case is not about it.
const Vector3d kNoBias = Vector3d::Zero();

const double kImuStep_s = 1.0 / 150.0;

// The mean of f over [t0, t1], as an IMU sample reports its interval (sensors/sensor_types.h),
// by five-point Gauss-Legendre: exact to rounding for these smooth motions.
template <typename Function>
Vector3d MeanOver(const Function& f, double t0, double t1) {
  const double x[3] = {0.0, 0.5384693101056831, 0.9061798459386640};
  const double w[3] = {0.5688888888888889, 0.4786286704993665, 0.2369268850561891};
  const double mid = 0.5 * (t0 + t1), half = 0.5 * (t1 - t0);
  Vector3d sum = w[0] * f(mid);
  for (int i = 1; i < 3; ++i) sum += w[i] * (f(mid - half * x[i]) + f(mid + half * x[i]));
  return 0.5 * sum;
}

// A body yawing at `rate` and accelerating along world x at `accel`, sampled at 150 Hz: the
// IMU's attitude at each stamp and its specific force (gravity included) averaged over the
// interval that ends there. `bias` is added to every specific force, in the body frame, as an
// accelerometer's would be.
slam::ImuCompensator Feed(const slam::ImuCompensatorConfig& config, double rate, double accel,
                          double duration_s, const Vector3d& bias = Vector3d::Zero()) {
  const auto attitude = [rate](double t) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(rate * t, Vector3d::UnitZ()));
  };
  const auto specific_force = [&](double t) {
    return Vector3d(attitude(t).conjugate() * Vector3d(accel, 0, 9.81) + bias);
  };
  slam::ImuCompensator c(config);
  for (int k = 0; k <= static_cast<int>(duration_s * 150); ++k) {
    sensors::ImuSample s;
    s.t_s = k * kImuStep_s;
    s.q_world_body = attitude(s.t_s);
    s.accel_mps2 = MeanOver(specific_force, s.t_s - kImuStep_s, s.t_s);
    s.gyro_radps = Vector3d(0, 0, rate);
    c.Add(s);
  }
  return c;
}

slam::ImuCompensatorConfig Unfiltered() {
  slam::ImuCompensatorConfig config;
  config.filter.kind = slam::AccelFilterKind::kNone;
  return config;
}

}  // namespace

TEST_CASE("a constant turn deviates nothing from the linear interpolation", "[slam]") {
  const slam::ImuCompensator c = Feed(Unfiltered(), 1.0, 0.0, 3.0);
  const slam::ImuSweep sweep = c.Sweep(1.0, 2.0, kNoBias);
  REQUIRE(sweep.active());
  CHECK(slam::PoseToMotion(sweep.end_motion()).head<3>().isApprox(Vector3d(0, 0, 1.0), 1e-9));
  for (double t : {1.1, 1.37, 1.5, 1.93}) {
    const slam::Pose3 d = sweep.DeviationAt(t);
    CHECK(Eigen::AngleAxisd(d.linear()).angle() < 1e-9);
    CHECK(d.translation().norm() < 1e-9);
  }
}

TEST_CASE("a constant acceleration deviates by the parabola's sag", "[slam]") {
  const double a = 1.5;
  const slam::ImuCompensator c = Feed(Unfiltered(), 0.0, a, 3.0);
  const slam::ImuSweep sweep = c.Sweep(1.0, 2.0, kNoBias);
  // From rest at t0 (the velocity cancels): x(t) = a t^2 / 2 against the chord s x(T).
  for (double s : {0.25, 0.5, 0.8}) {
    const double t = s * 1.0;
    const double expected = 0.5 * a * t * t - s * 0.5 * a;
    // Positions are interpolated linearly between the 150 Hz samples: a h^2 / 8 = 8e-6 m.
    CHECK(sweep.DeviationAt(1.0 + t).translation().x() == Approx(expected).margin(1e-5));
  }
  CHECK(sweep.displacement_m.x() == Approx(0.5 * a).margin(1e-9));
  CHECK(sweep.velocity_change_mps.x() == Approx(a).margin(1e-9));
  // Gravity left in the unfiltered stream is removed through the attitude.
  CHECK(std::abs(sweep.displacement_m.z()) < 1e-9);
}

TEST_CASE("a step in acceleration, fed as interval means, gives the exact velocity", "[slam]") {
  // At rest until t_step, then 2 m/s^2 along x: the sample whose interval holds the step reads
  // only the part after it. Each piece between stamps held at its own sample's mean, the
  // velocity is exact. Interpolating the means linearly between stamps (a trapezoid) was off by
  // half an interval times the last sample less the first, 6.7 mm/s here, for good: that is how
  // the simulated take-off's near-free-fall first sample pitched the first map.
  const double a = 2.0, t_step = 0.5031, t0 = 0.2, t1 = 1.2071;
  slam::ImuCompensator c(Unfiltered());
  for (int k = 0; k <= 300; ++k) {
    sensors::ImuSample s;
    s.t_s = k * kImuStep_s;
    const double after_step_s = std::clamp(s.t_s - t_step, 0.0, kImuStep_s);
    s.accel_mps2 = Vector3d(a * after_step_s / kImuStep_s, 0, 9.81);
    c.Add(s);
  }
  const slam::ImuSweep sweep = c.Sweep(t0, t1, kNoBias);
  CHECK(sweep.velocity_change_mps.x() == Approx(a * (t1 - t_step)).margin(1e-12));
  // The position is exact too, but for the step's own interval, over which the mean spreads the
  // step: with f of it after the step, that adds a h^2 f (1 - f) / 2 for good.
  const double f = (std::ceil(t_step / kImuStep_s) * kImuStep_s - t_step) / kImuStep_s;
  const double spread_m = 0.5 * a * kImuStep_s * kImuStep_s * f * (1.0 - f);
  CHECK(sweep.displacement_m.x() ==
        Approx(0.5 * a * (t1 - t_step) * (t1 - t_step) + spread_m).margin(1e-12));
  CHECK(sweep.displacement_m.tail<2>().norm() < 1e-12);
}

TEST_CASE("no gravity is left through the high-pass, and each part switches off", "[slam]") {
  slam::ImuCompensatorConfig config;
  config.filter.kind = slam::AccelFilterKind::kHighPass;
  const slam::ImuCompensator c = Feed(config, 0.5, 0.0, 20.0);
  const slam::ImuSweep sweep = c.Sweep(15.0, 16.0, kNoBias);
  CHECK(sweep.DeviationAt(15.5).translation().norm() < 1e-3);  // no 9.81 m/s^2 left in
  slam::ImuCompensatorConfig no_rotation = Unfiltered();
  no_rotation.orientation = false;
  const slam::ImuSweep flat = Feed(no_rotation, 1.0, 0.0, 3.0).Sweep(1.0, 2.0, kNoBias);
  CHECK(Eigen::AngleAxisd(flat.end_motion().linear()).angle() < 1e-12);
  slam::ImuCompensatorConfig none = Unfiltered();
  none.orientation = none.acceleration = false;
  CHECK(!Feed(none, 1.0, 1.0, 3.0).Sweep(1.0, 2.0, kNoBias).active());
}

// A hovering body rocking in roll, 10 deg at 0.5 Hz, and not moving: its accelerometer sees
// gravity swing by 1.7 m/s^2 across the body axes. Filtered in the body frame, that swing is
// 0.5 Hz "acceleration" a 2 Hz high-pass lets through a sixteenth of; filtered after gravity
// has been removed in the world frame, nothing is left to pass.
TEST_CASE("a rocking body that does not move gets no translation from any filter", "[slam]") {
  for (const slam::AccelFilterKind kind :
       {slam::AccelFilterKind::kHighPass, slam::AccelFilterKind::kNotch,
        slam::AccelFilterKind::kNone}) {
    slam::ImuCompensatorConfig config;
    config.filter.kind = kind;
    slam::ImuCompensator c(config);
    const double amplitude_rad = 10.0 * M_PI / 180.0, w = 2.0 * M_PI * 0.5;
    const auto attitude = [&](double t) {
      return Eigen::Quaterniond(
          Eigen::AngleAxisd(amplitude_rad * std::sin(w * t), Vector3d::UnitX()));
    };
    const auto specific_force = [&](double t) {
      return Vector3d(attitude(t).conjugate() * Vector3d(0, 0, 9.81));
    };
    for (int k = 0; k <= 20 * 150; ++k) {
      sensors::ImuSample s;
      s.t_s = k * kImuStep_s;
      s.q_world_body = attitude(s.t_s);
      s.accel_mps2 = MeanOver(specific_force, s.t_s - kImuStep_s, s.t_s);
      s.gyro_radps = Vector3d(amplitude_rad * w * std::cos(w * s.t_s), 0, 0);
      c.Add(s);
    }
    const slam::ImuSweep sweep = c.Sweep(15.0, 16.0, kNoBias);
    for (double t : {15.25, 15.5, 15.75}) {
      CAPTURE(static_cast<int>(kind), t);
      CHECK(sweep.DeviationAt(t).translation().norm() < 1e-4);
    }
  }
}

// The de-skew interpolates the deviation between its values at the IMU's samples; against the
// deviation computed at each instant, on a sweep whose turn rate swings 0.5-1.5 rad/s at 2 Hz
// while the body pitches and accelerates at 2 m/s^2, the two move a point 30 m away by less
// than 0.1 mm (60 um at most), a hundredth of the range noise. The deviation itself reaches
// centimetres, so it is compared, not only small.
TEST_CASE("the interpolated deviation matches the deviation at each instant", "[slam]") {
  slam::ImuCompensator c(Unfiltered());
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  Vector3d force_sum = Vector3d::Zero();  // over the sample's interval, by its four sub-steps
  for (int k = 0; k <= 3 * 600; ++k) {    // attitude integrated at 600 Hz, sampled at 150 Hz
    const double t = k / 600.0;
    const Vector3d rate(0.0, 0.3 * std::cos(3.0 * t), 1.0 + 0.5 * std::sin(4.0 * M_PI * t));
    force_sum += q.conjugate() * Vector3d(2.0 * std::sin(5.0 * t), 1.0, 9.81);
    if (k % 4 == 0) {
      sensors::ImuSample s;
      s.t_s = t;
      s.q_world_body = q;
      s.accel_mps2 = force_sum / (k == 0 ? 1.0 : 4.0);
      s.gyro_radps = rate;
      c.Add(s);
      force_sum.setZero();
    }
    q = (q * Eigen::Quaterniond(Eigen::AngleAxisd(rate.norm() / 600.0, rate.normalized())))
            .normalized();
  }
  const slam::ImuSweep sweep = c.Sweep(1.0, 2.0, kNoBias);
  double largest_m = 0.0;
  for (double t = 1.0005; t < 2.0; t += 0.0031) {
    const slam::Pose3 exact = sweep.ExactDeviationAt(t);
    const slam::Pose3 fast = sweep.DeviationAt(t);
    largest_m = std::max(largest_m, exact.translation().norm());
    const Vector3d far(30.0, 0.0, 0.0);
    CAPTURE(t);
    CHECK((fast * far - exact * far).norm() < 1e-4);
  }
  CHECK(largest_m > 0.01);
}

TEST_CASE("the sweep residual's 12 Jacobian columns match finite differences", "[slam]") {
  slam::Correspondence c;
  c.kind = slam::Correspondence::Kind::kLine;
  c.point = Vector3d(2.0, -1.0, 0.5);
  c.s = 0.6;
  c.anchor = Vector3d(0.3, 0.2, -0.1);
  c.axis = Vector3d(1, 2, 0.5).normalized();
  for (int kind = 0; kind < 2; ++kind) {
    c.kind = kind ? slam::Correspondence::Kind::kPlane : slam::Correspondence::Kind::kLine;
    slam::Vector12d ex;
    ex << 0.02, -0.01, 0.03, 0.05, -0.02, 0.01, 0.1, -0.2, 0.7, 0.9, 0.3, -0.1;
    Eigen::Matrix<double, 1, 12> J;
    slam::SweepResidual(c, ex, &J);
    for (int k = 0; k < 12; ++k) {
      slam::Vector12d p = ex, m = ex;
      p[k] += 1e-6;
      m[k] -= 1e-6;
      const double fd =
          (slam::SweepResidual(c, p, nullptr) - slam::SweepResidual(c, m, nullptr)) / 2e-6;
      INFO("kind " << kind << " column " << k);
      CHECK(J[k] == Approx(fd).margin(1e-6));
    }
  }
}

TEST_CASE("a sweep that starts just before the IMU's first sample still gets its motion",
          "[slam]") {
  // Samples from t = 0; the first sweep starts with the data, a little before. Accelerating
  // at 2 m/s^2 from rest, the vehicle moves 0.25 m in 0.5 s: the IMU must say so, holding its
  // first sample over the short lead, rather than give the sweep no IMU at all.
  const slam::ImuCompensator c = Feed(Unfiltered(), 0.0, 2.0, 1.0);
  const double lead_s = 1.0 / 150.0;
  REQUIRE(c.Covers(-lead_s));
  CHECK_FALSE(c.Covers(-slam::ImuCompensatorConfig{}.hold_before_first_s - 1e-3));
  const slam::ImuSweep sweep = c.Sweep(-lead_s, 0.5, kNoBias);
  REQUIRE(sweep.active());
  // Held over the lead at its first value, the acceleration adds 2 * lead * 0.5 + lead^2 of
  // displacement to the 0.25 m of the half second after it.
  const double expected_m = 0.25 + 2.0 * lead_s * 0.5 + lead_s * lead_s;
  CHECK(sweep.displacement_m.x() == Approx(expected_m).epsilon(1e-6));
}

TEST_CASE("a body-frame accelerometer bias moves the prior's integrals by B b and C b", "[slam]") {
  // Yawing at 1 rad/s, the bias turns with the body: B and C must carry that turn. Removing the
  // bias from the biased stream gives the unbiased stream's integrals.
  const Vector3d bias(0.04, -0.03, 0.02);
  const slam::ImuSweep clean = Feed(Unfiltered(), 1.0, 0.5, 3.0).Sweep(1.0, 2.0, kNoBias);
  const slam::ImuSweep biased = Feed(Unfiltered(), 1.0, 0.5, 3.0, bias).Sweep(1.0, 2.0, kNoBias);
  CHECK((biased.displacement_m - clean.displacement_m).norm() > 0.02);
  CHECK((biased.DisplacementWithout(bias) - clean.displacement_m).norm() < 1e-12);
  CHECK((biased.VelocityChangeWithout(bias) - clean.velocity_change_mps).norm() < 1e-12);
  // Against the closed forms for a turn about z at w = 1 rad/s over T = 1 s: C = int R(t) dt,
  // B = int int R. Their x-y blocks: C = [[sin T, cos T - 1], [1 - cos T, sin T]] / w and
  // B = [[1 - cos T, sin T - T], [T - sin T, 1 - cos T]] / w^2.
  const double T = 1.0;
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero(), B = Eigen::Matrix3d::Zero();
  C << std::sin(T), std::cos(T) - 1.0, 0, 1.0 - std::cos(T), std::sin(T), 0, 0, 0, T;
  B << 1.0 - std::cos(T), std::sin(T) - T, 0, T - std::sin(T), 1.0 - std::cos(T), 0, 0, 0,
      0.5 * T * T;
  CHECK((biased.velocity_change_per_bias - C).cwiseAbs().maxCoeff() < 1e-5);
  CHECK((biased.displacement_per_bias - B).cwiseAbs().maxCoeff() < 1e-5);
}

TEST_CASE("the de-skew takes the estimated accelerometer bias out", "[slam]") {
  // Turning at 1 rad/s with no acceleration, an accelerometer biased by b along body y: left in,
  // the bias bows the sweep by the sag of its rotating pull; taken out, nothing deviates from the
  // linear interpolation, as for the unbiased turn above.
  const Vector3d b(0.0, 0.09, 0.0);
  const slam::ImuCompensator c = Feed(Unfiltered(), 1.0, 0.0, 3.0, b);
  const slam::ImuSweep kept = c.Sweep(1.0, 2.0, kNoBias);
  const slam::ImuSweep taken_out = c.Sweep(1.0, 2.0, b);
  for (double t : {1.25, 1.5, 1.8}) {
    CAPTURE(t);
    CHECK(taken_out.DeviationAt(t).translation().norm() < 1e-9);
    CHECK(kept.DeviationAt(t).translation().norm() > 0.005);
  }
  // Without the turn the sag is the parabola's: b s (1 - s) T^2 / 2 at fraction s, toward -b.
  const slam::ImuSweep straight = Feed(Unfiltered(), 0.0, 0.0, 3.0, b).Sweep(1.0, 2.0, kNoBias);
  const Vector3d sag = straight.DeviationAt(1.5).translation();
  CHECK(sag.y() == Approx(-0.09 * 0.125).margin(1e-5));
  CHECK(std::abs(sag.x()) + std::abs(sag.z()) < 1e-9);
}
