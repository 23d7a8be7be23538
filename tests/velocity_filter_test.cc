// The velocity filter in the loop it serves: the IMU's sweep integrals drive it (with the
// accelerometer's bias in them), the mapped end positions correct it, weighed by how much the map
// constrains each direction.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <stdexcept>

#include "slam/velocity_filter.h"

using namespace nodlab;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

// The IMU's view of a sweep of T seconds without rotation, at a constant measured acceleration.
slam::ImuSweep StraightSweep(double T, const Vector3d& measured_mps2) {
  slam::ImuSweep imu;
  imu.displacement_m = 0.5 * T * T * measured_mps2;
  imu.velocity_change_mps = T * measured_mps2;
  imu.displacement_per_bias = 0.5 * T * T * Matrix3d::Identity();
  imu.velocity_change_per_bias = T * Matrix3d::Identity();
  return imu;
}

struct Truth {
  Vector3d p = Vector3d::Zero(), v = Vector3d::Zero();
};

// Flies `sweeps` one-second sweeps from rest, accelerating at random (0.5 m/s^2 per axis), with a
// body-frame bias in the accelerometer and 4 cm of scatter on the mapped positions; the filter
// has no leak to find (its sigma small). Returns the filter and the truth at the end.
slam::VelocityFilter Fly(const Vector3d& bias, const Matrix3d& information, int sweeps,
                         Truth* truth) {
  slam::VelocityFilterConfig config;
  config.leak_sigma_mps2 = 1e-6;
  slam::VelocityFilter filter(config, Vector3d::Zero());
  std::mt19937_64 rng(11);
  std::normal_distribution<double> accel(0.0, 0.5), scatter(0.0, 0.04);
  for (int k = 0; k < sweeps; ++k) {
    const Vector3d a(accel(rng), accel(rng), accel(rng));
    truth->p += truth->v + 0.5 * a;
    truth->v += a;
    filter.Predict(1.0, Matrix3d::Identity(), StraightSweep(1.0, a + bias));
    const Vector3d mapped = truth->p + Vector3d(scatter(rng), scatter(rng), scatter(rng));
    filter.Update(mapped, Matrix3d::Identity(), information);
  }
  return filter;
}

}  // namespace

TEST_CASE("the velocity and the accelerometer's bias are learnt where the map fixes the position",
          "[slam]") {
  const Vector3d bias(0.04, -0.03, 0.05);
  Truth truth;
  const slam::VelocityFilter f = Fly(bias, 500.0 * Matrix3d::Identity(), 60, &truth);
  CHECK((f.bias_mps2() - bias).norm() < 0.01);
  // Within three of the filter's own sigmas, and those small.
  const Vector3d v_error = f.VelocityInBody(Matrix3d::Identity()) - truth.v;
  for (int i = 0; i < 3; ++i) {
    const double sigma = std::sqrt(f.covariance()(3 + i, 3 + i));
    CHECK(sigma < 0.04);
    CHECK(std::abs(v_error[i]) < 3.0 * sigma);
  }
  CHECK((f.position_m() - truth.p).norm() < 0.05);
}

TEST_CASE("a direction the map barely constrains is held more loosely", "[slam]") {
  // A corridor along x: its walls, floor and ceiling fix y and z; two matches fix x.
  const Vector3d bias(0.04, -0.03, 0.05);
  Truth truth;
  const slam::VelocityFilter f = Fly(bias, Vector3d(2.0, 400.0, 300.0).asDiagonal(), 20, &truth);
  const auto& P = f.covariance();
  CHECK(P(0, 0) > 4.0 * P(1, 1));  // position x against position y
  CHECK(P(3, 3) > 1.5 * P(4, 4));  // velocity x against velocity y
  CHECK(std::abs(f.bias_mps2().y() - bias.y()) < 0.015);
}

TEST_CASE("a mapped position weighs by the information along it", "[slam]") {
  const slam::VelocityFilterConfig config;
  for (double information : {1000.0, 25.0, 1.0}) {
    slam::VelocityFilter f(config, Vector3d::Zero());
    f.Predict(1.0, Matrix3d::Identity(), StraightSweep(1.0, Vector3d::Zero()));
    const double prior_variance = f.covariance()(0, 0);
    const double clamped = std::clamp(information, 10.0, 100.0);
    const double r = 0.04 * 0.04 * 100.0 / clamped;
    // Along x only; y and z are told the position the filter already has.
    const Matrix3d I = Vector3d(information, 500.0, 500.0).asDiagonal();
    CHECK(f.Update(Vector3d(0.05, 0.0, 0.0), Matrix3d::Identity(), I) == 3);
    CAPTURE(information);
    CHECK(f.position_m().x() == Approx(0.05 * prior_variance / (prior_variance + r)).epsilon(1e-9));
  }
}

TEST_CASE("a mapped position far outside the filter's doubt is refused, and followed", "[slam]") {
  Truth truth;
  slam::VelocityFilter f = Fly(Vector3d::Zero(), 500.0 * Matrix3d::Identity(), 30, &truth);
  const Vector3d v = f.VelocityInBody(Matrix3d::Identity());
  f.Predict(1.0, Matrix3d::Identity(), StraightSweep(1.0, Vector3d::Zero()));
  const Vector3d expected = f.position_m();
  const Vector3d wild = expected + Vector3d(1.0, 0.0, 0.0);
  CHECK(f.Update(wild, Matrix3d::Identity(), 500.0 * Matrix3d::Identity()) == 2);
  CHECK(f.position_m().x() == Approx(wild.x()).epsilon(1e-12));
  CHECK((f.VelocityInBody(Matrix3d::Identity()) - v).norm() < 0.01);
  // Without the gate it is taken, and drags the velocity.
  slam::VelocityFilterConfig open;
  open.innovation_gate_sigma = 0.0;
  open.leak_sigma_mps2 = 1e-6;
  slam::VelocityFilter g(open, Vector3d::Zero());
  for (int k = 0; k < 30; ++k) {
    g.Predict(1.0, Matrix3d::Identity(), StraightSweep(1.0, Vector3d::Zero()));
    g.Update(Vector3d::Zero(), Matrix3d::Identity(), 500.0 * Matrix3d::Identity());
  }
  g.Predict(1.0, Matrix3d::Identity(), StraightSweep(1.0, Vector3d::Zero()));
  CHECK(g.Update(Vector3d(1.0, 0.0, 0.0), Matrix3d::Identity(), 500.0 * Matrix3d::Identity()) == 3);
  CHECK(g.VelocityInBody(Matrix3d::Identity()).x() > 0.1);
}

TEST_CASE("the prediction integrates the IMU in the sweep's start frame", "[slam]") {
  const slam::VelocityFilterConfig config;
  slam::VelocityFilter f(config, Vector3d(1.0, 2.0, 3.0));
  f.Restart(Vector3d(1.0, 2.0, 3.0), Vector3d(0.5, 0.0, 0.0));
  const Matrix3d yaw90 = Eigen::AngleAxisd(M_PI / 2.0, Vector3d::UnitZ()).toRotationMatrix();
  slam::ImuSweep imu = StraightSweep(2.0, Vector3d(0.3, 0.0, 0.0));  // body x is world y
  f.Predict(2.0, yaw90, imu);
  CHECK((f.position_m() - Vector3d(2.0, 2.6, 3.0)).norm() < 1e-12);
  CHECK((f.VelocityInBody(Matrix3d::Identity()) - Vector3d(0.5, 0.6, 0.0)).norm() < 1e-12);
  // In the body frame at the end (still yawed 90 degrees): forward 0.6, left -0.5.
  CHECK((f.VelocityInBody(yaw90) - Vector3d(0.6, -0.5, 0.0)).norm() < 1e-12);
}

TEST_CASE("the tilt leak's doubt settles at its stationary sigma", "[slam]") {
  const slam::VelocityFilterConfig config;
  slam::VelocityFilter f(config, Vector3d::Zero());
  for (int k = 0; k < 100; ++k) {
    f.Predict(1.0, Matrix3d::Identity(), StraightSweep(1.0, Vector3d::Zero()));
  }
  const double stationary = config.leak_sigma_mps2 * config.leak_sigma_mps2;
  CHECK(f.covariance()(9, 9) == Approx(stationary).epsilon(1e-6));
  CHECK(f.covariance()(10, 10) == Approx(stationary).epsilon(1e-6));
}

TEST_CASE("with bias estimation off the bias stays zero", "[slam]") {
  slam::VelocityFilterConfig config;
  config.estimate_bias = false;
  slam::VelocityFilter f(config, Vector3d::Zero());
  for (int k = 0; k < 20; ++k) {
    f.Predict(1.0, Matrix3d::Identity(), StraightSweep(1.0, Vector3d(0.05, 0.0, 0.0)));
    f.Update(Vector3d::Zero(), Matrix3d::Identity(), 500.0 * Matrix3d::Identity());
  }
  CHECK(f.bias_mps2() == Vector3d::Zero());
}

TEST_CASE("a bad velocity-filter config is refused, naming the field", "[slam]") {
  slam::VelocityFilterConfig c;
  c.position_sigma_m = 0.0;
  CHECK_THROWS_WITH(slam::VelocityFilter(c, Vector3d::Zero()), Catch::Contains("position_sigma_m"));
  c = {};
  c.min_information = 5.0;  // below min_weak_information
  CHECK_THROWS_WITH(slam::VelocityFilter(c, Vector3d::Zero()), Catch::Contains("min_information"));
  c = {};
  c.leak_correlation_s = -1.0;
  CHECK_THROWS_AS(slam::VelocityFilter(c, Vector3d::Zero()), std::invalid_argument);
}
