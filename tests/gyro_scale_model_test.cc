// The gyro's scale-factor error: it scales each axis's rate, and the attitude's heading carries
// the world-z share of it through each turn and back; drawn per seed with the configured sigma,
// and moving no other error's path.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

#include "sensors/imu_model.h"
#include "tests/imu_test_support.h"

using namespace nodlab::test::imu;

TEST_CASE("a gyro's scale-factor error scales its rates and stays in the heading of each turn",
          "[imu]") {
  ImuConfig config = Quiet();
  config.attitude_error = true;
  config.tilt_error_rad = 0.0;
  config.yaw_random_walk_rad_per_rts = 0.0;
  config.gyro_scale_error = 0.01;
  // Pitched 0.5 rad, turning back and forth about world z, heading phi(t) = 2 sin(t / 2): the
  // heading error is (s_x sin^2 0.5 + s_z cos^2 0.5) phi(t), the world-z share of each axis's
  // error, undone as the turn is; or nodding in roll at a fixed heading, which a
  // real estimator corrects by gravity: no heading error at all. Each against the same seed
  // without the scale error (whose attitude is the truth as the samples resolve it).
  const auto phi = [](double t_s) { return 2.0 * std::sin(0.5 * t_s); };
  const auto roll = [](double t_s) { return 0.3 * std::sin(2.0 * t_s); };
  const auto fly = [&](const ImuConfig& c, bool turning) {
    ImuModel imu(c, 3);
    const Eigen::Vector3d axis = turning ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
    const auto& angle = turning ? phi : roll;
    const Eigen::Quaterniond pitch(
        Eigen::AngleAxisd(turning ? 0.5 : 0.0, Eigen::Vector3d::UnitY()));
    return Run(imu, 20'000, kDt_s, [&](double a_s, double b_s) {
      ImuTruth truth;
      truth.q_world_body = Eigen::AngleAxisd(angle(b_s), axis) * pitch;
      truth.angular_velocity_body_radps =
          pitch.conjugate() * axis * (angle(b_s) - angle(a_s)) / kDt_s;
      return truth;
    });
  };
  ImuConfig unscaled = config;
  unscaled.gyro_scale_error = 0.0;
  const Eigen::Vector3d s = ImuModel(config, 3).gyro_scale_error();
  CHECK(std::abs(s.x() - s.z()) > 1e-4);
  const double s_heading = s.x() * std::pow(std::sin(0.5), 2) + s.z() * std::pow(std::cos(0.5), 2);
  for (const bool turning : {true, false}) {
    const auto scaled = fly(config, turning), truth = fly(unscaled, turning);
    REQUIRE(scaled.size() == 3000);
    REQUIRE(truth.size() == 3000);
    for (size_t k = 0; k < scaled.size(); ++k) {
      const Eigen::AngleAxisd error(scaled[k].q_world_body * truth[k].q_world_body.conjugate());
      const double expected_rad =
          turning ? s_heading * RollPitchYaw(truth[k].q_world_body).z() : 0.0;
      CHECK(error.angle() * error.axis().z() == Approx(expected_rad).epsilon(0).margin(1e-12));
      CHECK(error.angle() * error.axis().head<2>().norm() < 1e-12);
    }
  }
  // The rates themselves are the truth's means times (1 + s), axis by axis.
  ImuModel quiet(Quiet(), 3);
  ImuModel scaled(
      [&] {
        ImuConfig c = Quiet();
        c.gyro_scale_error = 0.01;
        return c;
      }(),
      3);
  const auto spin = [](double, double) {
    ImuTruth truth;
    truth.angular_velocity_body_radps = Eigen::Vector3d(0.5, -1.0, 2.0);
    return truth;
  };
  const auto a = Run(quiet, 1'000, kDt_s, spin), b = Run(scaled, 1'000, kDt_s, spin);
  REQUIRE(a.size() == b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    const Eigen::Vector3d expected =
        (Eigen::Vector3d::Ones() + scaled.gyro_scale_error()).cwiseProduct(a[i].gyro_radps);
    CHECK((b[i].gyro_radps - expected).norm() < 1e-12);
  }
}

TEST_CASE("the scale factors have the configured sigma and move no other error's path", "[imu]") {
  ImuConfig config;
  config.gyro_scale_error = 0.02;
  std::vector<double> drawn;
  for (uint64_t seed = 1; seed <= 400; ++seed) {
    const Eigen::Vector3d s = ImuModel(config, seed).gyro_scale_error();
    drawn.insert(drawn.end(), {s.x(), s.y(), s.z()});
  }
  CHECK(StdDev(drawn) == Approx(0.02).epsilon(0.1));  // 1200 draws: 2 % standard error
  // All other errors on, the same seed with and without the scale error: the accelerometer and
  // the tilt are the same to the bit, the gyro differs by the scale times the rate alone.
  const auto spin = [](double, double) {
    ImuTruth truth;
    truth.specific_force_body_mps2 = Eigen::Vector3d(0.0, 0.0, kGravity_mps2);
    truth.angular_velocity_body_radps = Eigen::Vector3d(0.2, 0.1, -0.4);
    return truth;
  };
  ImuConfig unscaled;
  unscaled.gyro_scale_error = 0.0;
  ImuModel plain(unscaled, 9), scaled(config, 9);
  const auto a = Run(plain, 10'000, kDt_s, spin), b = Run(scaled, 10'000, kDt_s, spin);
  REQUIRE(a.size() == b.size());
  const Eigen::Vector3d s = scaled.gyro_scale_error();
  for (size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].accel_mps2 == b[i].accel_mps2);
    const Eigen::Vector3d rate_error = s.cwiseProduct(Eigen::Vector3d(0.2, 0.1, -0.4));
    CHECK((b[i].gyro_radps - a[i].gyro_radps - rate_error).norm() < 1e-12);
    CHECK(RollPitchYaw(a[i].q_world_body)
              .head<2>()
              .isApprox(RollPitchYaw(b[i].q_world_body).head<2>(), 1e-9));
  }
  ImuConfig bad;
  bad.gyro_scale_error = -0.01;
  CHECK_THROWS_WITH(ImuModel(bad, 1), Catch::Contains("gyro_scale_error"));
}
