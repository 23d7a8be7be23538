// HeadingScaleEstimator against an autopilot heading whose turns are (1 + k) times the truth:
// fed the turns a map would measure, it learns k, and the attitude it corrects then turns as the
// truth does; outliers and turnless sweeps teach it nothing.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <stdexcept>

#include "slam/heading_scale_estimator.h"

using nodlab::slam::HeadingScaleConfig;
using nodlab::slam::HeadingScaleEstimator;
using nodlab::slam::TurnAboutWorldZ;

namespace {

constexpr double kRate_hz = 150.0;

// The true heading: back and forth, 1.6 rad a swing, over 20 s, with a constant pitch so that
// the world's z is not the body's.
double TrueHeading(double t_s) { return 0.8 * std::sin(0.6 * t_s); }

Eigen::Quaterniond Attitude(double heading_rad) {
  return Eigen::AngleAxisd(heading_rad, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY());
}

struct Flown {
  double final_scale_error = 0.0;
  double final_sigma = 0.0;
  double worst_late_error_rad = 0.0;  // corrected heading's error over the last 5 s
  int used = 0;
};

// Sweeps of 1 s; the map's turn is the truth's plus white noise of map_sigma_rad.
HeadingScaleConfig On() {
  HeadingScaleConfig config;
  config.enabled = true;
  return config;
}

Flown Fly(double k, double map_sigma_rad, double seconds) {
  HeadingScaleEstimator estimator(On());
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, map_sigma_rad);
  Flown f;
  Eigen::Quaterniond sweep_start = Eigen::Quaterniond::Identity();
  double true_start_rad = 0.0;
  double offset_rad = 0.0;  // corrected minus true heading at the last sweep's start
  const int per_sweep = static_cast<int>(kRate_hz);
  for (int i = 0; i <= static_cast<int>(seconds * kRate_hz); ++i) {
    const double t_s = i / kRate_hz;
    const double truth_rad = TrueHeading(t_s);
    const Eigen::Quaterniond corrected = estimator.Correct(Attitude((1.0 + k) * truth_rad));
    const double error_rad = TurnAboutWorldZ(corrected * Attitude(truth_rad).conjugate());
    if (i == 0) offset_rad = error_rad;
    if (t_s > seconds - 5.0) {
      f.worst_late_error_rad = std::max(f.worst_late_error_rad, std::abs(error_rad - offset_rad));
    }
    if (i % per_sweep == 0) {
      if (i > 0) {
        const double imu_turn_rad = TurnAboutWorldZ(corrected * sweep_start.conjugate());
        const double mapped_turn_rad = truth_rad - true_start_rad + noise(rng);
        f.used += estimator.Update(1.0, imu_turn_rad, mapped_turn_rad, 0.0);
      }
      // The late window measures drift from where the heading stood when it began.
      if (t_s <= seconds - 5.0) offset_rad = error_rad;
      sweep_start = corrected;
      true_start_rad = truth_rad;
    }
  }
  f.final_scale_error = estimator.scale_error();
  f.final_sigma = estimator.sigma();
  return f;
}

}  // namespace

TEST_CASE("the heading scale is learnt from mapped turns and taken out of the attitude", "[slam]") {
  for (const double k : {0.03, -0.05, 0.0}) {
    INFO("k = " << k);
    const Flown f = Fly(k, 0.002, 60.0);
    // Corrected turns are (1 + k)(1 - k^) times the truth's: k^ tends to k / (1 + k).
    CHECK(f.final_scale_error == Approx(k / (1.0 + k)).margin(3.0 * f.final_sigma));
    CHECK(f.final_sigma < 0.002);
    CHECK(f.used >= 55);
    // Over the last 5 s, swings of up to 1.6 rad: uncorrected, 0.03 of that is 0.05 rad.
    CHECK(f.worst_late_error_rad < 0.004);
  }
  // Disabled, it passes the attitude through and learns nothing.
  HeadingScaleConfig off;
  off.enabled = false;
  HeadingScaleEstimator disabled(off);
  const Eigen::Quaterniond q = Attitude(1.03 * 0.8);
  CHECK(disabled.Correct(q).coeffs() == q.coeffs());
  CHECK_FALSE(disabled.Update(1.0, 0.824, 0.8, 0.0));
  CHECK(disabled.sigma() == 0.0);
}

TEST_CASE("an outlying mapped turn is refused, and a sweep without a turn teaches nothing",
          "[slam]") {
  HeadingScaleEstimator estimator(On());
  // Initial sigma 0.015: a 0.5 rad turn's innovation has sigma hypot(0.0075, 0.002) = 0.0078 rad.
  CHECK_FALSE(estimator.Update(1.0, 0.55, 0.5, 0.0));  // 6 sigma
  CHECK(estimator.scale_error() == 0.0);
  CHECK(estimator.sigma() == Approx(0.015).epsilon(1e-3));
  CHECK(estimator.Update(1.0, 0.0, 0.0, 0.0));
  CHECK(estimator.scale_error() == 0.0);
  CHECK(estimator.Update(1.0, 0.51, 0.5, 0.0));  // 1.3 sigma: 0.02 of the turn
  CHECK(estimator.scale_error() > 0.01);
  CHECK(estimator.scale_error() < 0.02);
  // A gain on a turn does not move an attitude given out before it: correction accrues from the
  // next sample's turn on.
  HeadingScaleEstimator fresh(On());
  const Eigen::Quaterniond a = Attitude(0.2), b = Attitude(0.3);
  CHECK(fresh.Correct(a).isApprox(a, 1e-15));
  fresh.Update(1.0, 0.51, 0.5, 0.0);
  const double k = fresh.scale_error();
  CHECK(TurnAboutWorldZ(fresh.Correct(b) * b.conjugate()) == Approx(-k * 0.1).margin(1e-12));
}

TEST_CASE("a heading scale configuration out of range names its field", "[slam]") {
  HeadingScaleConfig bad = On();
  bad.initial_sigma = 0.0;
  CHECK_THROWS_WITH(HeadingScaleEstimator(bad), Catch::Contains("initial_sigma"));
  bad = On();
  bad.innovation_sigma_rad = -1.0;
  CHECK_THROWS_WITH(HeadingScaleEstimator(bad), Catch::Contains("innovation_sigma_rad"));
  bad = On();
  bad.random_walk_per_rts = -1.0;
  CHECK_THROWS_AS(HeadingScaleEstimator(bad), std::invalid_argument);
}
