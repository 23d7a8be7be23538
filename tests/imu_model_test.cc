// The Pixhawk IMU model: interval means at 150 Hz, Kalibr-convention white noise and bias random
// walk (checked by Allan deviation and increment variances), turn-on bias, attitude error, and
// seeded determinism. Statistical tolerances are several standard errors of the estimate.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <utility>
#include <vector>

#include "sensors/imu_model.h"
#include "tests/imu_test_support.h"

using namespace nodlab::test::imu;

namespace {

// Non-overlapping Allan deviation at cluster size m.
double AllanDeviation(const std::vector<double>& x, int m) {
  std::vector<double> means;
  for (size_t i = 0; i + m <= x.size(); i += m) {
    double sum = 0.0;
    for (int j = 0; j < m; ++j) sum += x[i + j];
    means.push_back(sum / m);
  }
  double sum_sq = 0.0;
  for (size_t i = 1; i < means.size(); ++i) sum_sq += std::pow(means[i] - means[i - 1], 2);
  return std::sqrt(sum_sq / (2.0 * (means.size() - 1)));
}

double MeanSquare(const std::vector<double>& x) {
  double sum = 0.0;
  for (double v : x) sum += v * v;
  return sum / x.size();
}

}  // namespace

TEST_CASE("white noise has the datasheet density in its Allan deviation", "[imu]") {
  ImuConfig config = Quiet();
  config.white_noise = true;
  ImuModel imu(config, 7);
  const auto samples = Run(imu, 2'000'000, kDt_s);  // 2000 s
  REQUIRE(samples.size() == 300'000);
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> gyro, accel;
    for (const auto& s : samples) {
      gyro.push_back(s.gyro_radps[axis]);
      accel.push_back(s.accel_mps2[axis]);
    }
    for (int m : {1, 15, 150}) {  // tau = 1/150 s, 0.1 s, 1 s
      const double tau_s = m / config.rate_hz;
      INFO("axis " << axis << " tau " << tau_s);
      CHECK(AllanDeviation(gyro, m) ==
            Approx(config.gyro_noise_density_radps_per_rthz / std::sqrt(tau_s)).epsilon(0.10));
      CHECK(AllanDeviation(accel, m) ==
            Approx(config.accel_noise_density_mps2_per_rthz / std::sqrt(tau_s)).epsilon(0.10));
    }
  }
}

TEST_CASE("the bias random walk grows its variance as rw^2 T with independent increments",
          "[imu]") {
  ImuConfig config = Quiet();
  config.bias = true;
  const int64_t k10 = 1500, k40 = 6000;  // samples 10 s and 40 s after the first
  std::vector<double> gyro10, gyro40, accel10, accel40, gyro_late;
  for (uint64_t seed = 1; seed <= 300; ++seed) {
    ImuModel imu(config, seed);
    const auto s = Run(imu, 40'010, kDt_s);
    REQUIRE(s.size() == k40 + 1);
    for (int axis = 0; axis < 3; ++axis) {
      // The turn-on bias has no switch of its own: differences against the first sample drop it.
      gyro10.push_back(s[k10].gyro_radps[axis] - s[0].gyro_radps[axis]);
      gyro40.push_back(s[k40].gyro_radps[axis] - s[0].gyro_radps[axis]);
      gyro_late.push_back(s[k40].gyro_radps[axis] - s[k10].gyro_radps[axis]);
      accel10.push_back(s[k10].accel_mps2[axis] - s[0].accel_mps2[axis]);
      accel40.push_back(s[k40].accel_mps2[axis] - s[0].accel_mps2[axis]);
    }
  }
  // 900 draws each: the variance estimate has a relative standard error of 4.7 %.
  const double rw_g = config.gyro_bias_random_walk_radps_per_rts;
  const double rw_a = config.accel_bias_random_walk_mps2_per_rts;
  CHECK(MeanSquare(gyro10) == Approx(rw_g * rw_g * 10.0).epsilon(0.2));
  CHECK(MeanSquare(gyro40) == Approx(rw_g * rw_g * 40.0).epsilon(0.2));
  CHECK(MeanSquare(accel10) == Approx(rw_a * rw_a * 10.0).epsilon(0.2));
  CHECK(MeanSquare(accel40) == Approx(rw_a * rw_a * 40.0).epsilon(0.2));
  // Increments over [0, 10] and [10, 40] s are uncorrelated (a walk, not a Gauss-Markov drift).
  double cross = 0.0;
  for (size_t i = 0; i < gyro10.size(); ++i) cross += gyro10[i] * gyro_late[i];
  const double correlation =
      cross / gyro10.size() / std::sqrt(MeanSquare(gyro10) * MeanSquare(gyro_late));
  CHECK(std::abs(correlation) < 0.12);  // 3.6 standard errors
}

TEST_CASE("the turn-on bias has the configured sigma across seeds", "[imu]") {
  ImuConfig config = Quiet();
  config.bias = true;
  std::vector<double> gyro, accel;
  for (uint64_t seed = 1; seed <= 2000; ++seed) {
    ImuModel imu(config, seed);
    const auto s = Run(imu, 7, kDt_s);
    REQUIRE(s.size() == 1);
    for (int axis = 0; axis < 3; ++axis) {
      gyro.push_back(s[0].gyro_radps[axis]);
      accel.push_back(s[0].accel_mps2[axis] - (axis == 2 ? kGravity_mps2 : 0.0));
    }
  }
  // 6000 draws: the sigma estimate has a relative standard error of 0.9 %.
  CHECK(StdDev(gyro) == Approx(config.gyro_turn_on_bias_radps).epsilon(0.04));
  CHECK(StdDev(accel) == Approx(config.accel_turn_on_bias_mps2).epsilon(0.04));
  double gyro_mean = 0.0;
  for (double v : gyro) gyro_mean += v / gyro.size();
  CHECK(std::abs(gyro_mean) < 4.0 * config.gyro_turn_on_bias_radps / std::sqrt(gyro.size()));
}

TEST_CASE("samples fall exactly at k / rate and average the truth over their interval", "[imu]") {
  // A truth that is linear in time: its mean over any interval is its value at the midpoint.
  const Eigen::Vector3d w0(0.5, 0.0, 2.0), w1(1.0, -0.2, 0.0);            // rad/s, rad/s^2
  const Eigen::Vector3d f0(1.0, 0.0, kGravity_mps2), f1(0.3, 0.0, -0.5);  // m/s^2, m/s^3
  const auto linear = [&](double a_s, double b_s) {
    ImuTruth truth;
    truth.angular_velocity_body_radps = w0 + w1 * (a_s + b_s) / 2.0;
    truth.specific_force_body_mps2 = f0 + f1 * (a_s + b_s) / 2.0;
    return truth;
  };
  const double period_s = 1.0 / 150.0;
  SECTION("physics steps that divide the period give the exact mean") {
    ImuModel imu(Quiet(), 1);
    const auto s = Run(imu, 15'000, 1.0 / 1500.0, linear);
    REQUIRE(s.size() == 1500);
    for (size_t i = 0; i < s.size(); ++i) {
      const double k = static_cast<double>(i + 1);
      REQUIRE(s[i].t_s == k / 150.0);
      const double mid_s = (k - 0.5) / 150.0;
      CHECK((s[i].gyro_radps - (w0 + w1 * mid_s)).norm() < 1e-12);
      CHECK((s[i].accel_mps2 - (f0 + f1 * mid_s)).norm() < 1e-12);
    }
  }
  SECTION("straddling steps split by time fraction, within a hand-derived bound") {
    ImuModel imu(Quiet(), 1);
    const auto s = Run(imu, 10'000, kDt_s, linear);
    REQUIRE(s.size() == 1500);
    // A straddling step lends its own mean to both sides: at most |slope| dt^2 / 8 per boundary,
    // over one period, from each end of the interval.
    const double bound = kDt_s * kDt_s / (4.0 * period_s);
    for (size_t i = 0; i < s.size(); ++i) {
      const double k = static_cast<double>(i + 1);
      REQUIRE(s[i].t_s == k / 150.0);
      const double mid_s = (k - 0.5) / 150.0;
      CHECK((s[i].gyro_radps - (w0 + w1 * mid_s)).norm() < w1.norm() * bound + 1e-12);
      CHECK((s[i].accel_mps2 - (f0 + f1 * mid_s)).norm() < f1.norm() * bound + 1e-12);
    }
  }
  SECTION("at rest the accelerometer reads +g on z, errors and all") {
    ImuModel imu(ImuConfig{}, 3);
    const auto s = Run(imu, 20'000, kDt_s);
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& x : s) mean += x.accel_mps2 / s.size();
    CHECK((mean - Eigen::Vector3d(0, 0, kGravity_mps2)).norm() < 4.0 * 0.03 * std::sqrt(3.0));
    CHECK(mean.z() == Approx(kGravity_mps2).epsilon(0.02));
  }
}

TEST_CASE("the attitude is the truth at t_k, with tilt and heading errors when enabled", "[imu]") {
  SECTION("without error it is the rotating truth slerped to t_k") {
    const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, 3).normalized();
    const double rate_radps = 0.7;
    const Eigen::Quaterniond q0(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY()));
    const auto q_at = [&](double t_s) { return Eigen::AngleAxisd(rate_radps * t_s, axis) * q0; };
    ImuModel imu(Quiet(), 1);
    const auto s = Run(imu, 5'000, kDt_s, [&](double, double b_s) {
      ImuTruth truth;
      truth.q_world_body = q_at(b_s);
      return truth;
    });
    REQUIRE(s.size() == 750);
    for (const auto& x : s) CHECK(x.q_world_body.angularDistance(q_at(x.t_s)) < 1e-9);
  }
  SECTION("with error the tilt is Gauss-Markov and the heading walks") {
    ImuConfig config = Quiet();
    config.attitude_error = true;
    ImuModel imu(config, 11);
    const auto s = Run(imu, 2'000'000, kDt_s);  // 2000 s, 400 correlation times
    std::vector<double> roll, pitch, yaw1, yaw10;
    for (const auto& x : s) {
      const Eigen::Vector3d rpy = RollPitchYaw(x.q_world_body);
      roll.push_back(rpy.x());
      pitch.push_back(rpy.y());
    }
    for (size_t i = 150; i < s.size(); i += 150) {
      yaw1.push_back(RollPitchYaw(s[i].q_world_body).z() -
                     RollPitchYaw(s[i - 150].q_world_body).z());
    }
    for (size_t i = 1500; i < s.size(); i += 1500) {
      yaw10.push_back(RollPitchYaw(s[i].q_world_body).z() -
                      RollPitchYaw(s[i - 1500].q_world_body).z());
    }
    // About T / (2 tau) = 200 independent draws: sigma to about 5 %.
    CHECK(StdDev(roll) == Approx(config.tilt_error_rad).epsilon(0.15));
    CHECK(StdDev(pitch) == Approx(config.tilt_error_rad).epsilon(0.15));
    // Autocorrelation at one correlation time (750 samples) is 1/e.
    double lag = 0.0;
    for (size_t i = 750; i < roll.size(); ++i) lag += roll[i] * roll[i - 750];
    lag /= (roll.size() - 750) * MeanSquare(roll);
    CHECK(lag == Approx(std::exp(-1.0)).margin(0.12));
    const double rw = config.yaw_random_walk_rad_per_rts;
    CHECK(MeanSquare(yaw1) == Approx(rw * rw * 1.0).epsilon(0.10));    // 2000 increments
    CHECK(MeanSquare(yaw10) == Approx(rw * rw * 10.0).epsilon(0.30));  // 200 increments
  }
}

TEST_CASE("one seed gives byte-identical samples and another seed differs", "[imu]") {
  const auto run = [](uint64_t seed) {
    ImuModel imu(ImuConfig{}, seed);
    return Run(imu, 20'000, kDt_s, [](double a_s, double) {
      ImuTruth truth = AtRest(0, 0);
      truth.angular_velocity_body_radps = Eigen::Vector3d(0.1, std::sin(a_s), 0.0);
      return truth;
    });
  };
  const auto a = run(42), b = run(42), c = run(43);
  REQUIRE(a.size() == 3000);
  REQUIRE(b.size() == a.size());
  const auto same = [](const ImuSample& x, const ImuSample& y) {
    return std::memcmp(&x.t_s, &y.t_s, sizeof(double)) == 0 &&
           std::memcmp(x.gyro_radps.data(), y.gyro_radps.data(), 3 * sizeof(double)) == 0 &&
           std::memcmp(x.accel_mps2.data(), y.accel_mps2.data(), 3 * sizeof(double)) == 0 &&
           std::memcmp(x.q_world_body.coeffs().data(), y.q_world_body.coeffs().data(),
                       4 * sizeof(double)) == 0;
  };
  int identical = 0, identical_other_seed = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    identical += same(a[i], b[i]);
    identical_other_seed += same(a[i], c[i]);
  }
  CHECK(identical == static_cast<int>(a.size()));
  CHECK(identical_other_seed == 0);
}

TEST_CASE("switching white noise off leaves the bias and attitude error paths unchanged", "[imu]") {
  ImuConfig quiet_noise;
  quiet_noise.white_noise = false;
  ImuModel with(ImuConfig{}, 5), without(quiet_noise, 5);
  const auto a = Run(with, 10'000, kDt_s), b = Run(without, 10'000, kDt_s);
  REQUIRE(a.size() == b.size());
  std::vector<double> gyro_difference;
  for (size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].q_world_body.coeffs() == b[i].q_world_body.coeffs());
    gyro_difference.push_back(a[i].gyro_radps.x() - b[i].gyro_radps.x());
  }
  // The difference is the white noise alone: zero-mean, sigma = density * sqrt(rate).
  CHECK(StdDev(gyro_difference) ==
        Approx(ImuConfig{}.gyro_noise_density_radps_per_rthz * std::sqrt(150.0)).epsilon(0.15));
}

TEST_CASE("bad configuration and bad steps are rejected with the field's name", "[imu]") {
  ImuConfig bad;
  bad.rate_hz = 0.0;
  CHECK_THROWS_WITH(ImuModel(bad, 1), Catch::Contains("rate_hz"));
  bad = ImuConfig{};
  bad.tilt_correlation_time_s = 0.0;
  CHECK_THROWS_WITH(ImuModel(bad, 1), Catch::Contains("tilt_correlation_time_s"));
  bad = ImuConfig{};
  bad.accel_noise_density_mps2_per_rthz = -1.0;
  CHECK_THROWS_WITH(ImuModel(bad, 1), Catch::Contains("accel_noise_density"));

  ImuModel imu(ImuConfig{}, 1);
  ImuTruth truth = AtRest(0, 0);
  truth.t_s = 0.01;
  truth.dt_s = 0.01;  // longer than the 6.7 ms period
  CHECK_THROWS_AS(imu.Add(truth), std::invalid_argument);
  truth.dt_s = 0.0;
  CHECK_THROWS_AS(imu.Add(truth), std::invalid_argument);
  truth.t_s = 0.001;
  truth.dt_s = 0.001;
  CHECK_FALSE(imu.Add(truth).has_value());
  truth.t_s = 0.5;  // a gap across many sample times
  CHECK_THROWS_AS(imu.Add(truth), std::invalid_argument);
}
