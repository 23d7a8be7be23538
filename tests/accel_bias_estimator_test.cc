// The accelerometer-bias filter in the loop it serves: each sweep's prior is off by M (b - b^)
// plus the mapping's scatter, and the filter sees only the directions the map constrains.
#include <catch2/catch.hpp>

#include <random>

#include "slam/accel_bias_estimator.h"

using namespace nodlab;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

// Runs `sweeps` one-second sweeps (120: two minutes of flight) against a true bias, with the
// innovation a straight sweep's (M = -T^2, slam/accel_bias_estimator.h) plus 5 cm of scatter, and
// returns the filter.
slam::AccelBiasEstimator Learn(const slam::AccelBiasConfig& config, const Vector3d& truth,
                               const Matrix3d& information, int sweeps) {
  slam::AccelBiasEstimator filter(config);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> scatter(0.0, 0.05);
  const Matrix3d M = -Matrix3d::Identity();
  for (int k = 0; k < sweeps; ++k) {
    const Vector3d noise(scatter(rng), scatter(rng), scatter(rng));
    const Vector3d y = M * (truth - filter.bias_mps2()) + noise;
    filter.Update(1.0, y, M, information);
  }
  return filter;
}

}  // namespace

TEST_CASE("the bias is learnt along the constrained directions and left alone along the others",
          "[slam]") {
  const Vector3d truth(0.04, -0.03, 0.05);
  // A corridor along body x: its walls, floor and ceiling fix y and z, nothing fixes x.
  const Matrix3d corridor = Vector3d(5.0, 400.0, 300.0).asDiagonal();
  const slam::AccelBiasEstimator f = Learn({}, truth, corridor, 120);
  CHECK(f.bias_mps2().x() == 0.0);
  CHECK(f.bias_mps2().y() == Approx(truth.y()).margin(0.01));
  CHECK(f.bias_mps2().z() == Approx(truth.z()).margin(0.01));
  // The unconstrained axis keeps its doubt and gains the random walk; the others shrink.
  const slam::AccelBiasConfig defaults;
  CHECK(f.covariance()(0, 0) > defaults.initial_sigma_mps2 * defaults.initial_sigma_mps2);
  CHECK(f.covariance()(1, 1) < 0.25 * defaults.initial_sigma_mps2 * defaults.initial_sigma_mps2);

  // A room fixes every direction.
  const slam::AccelBiasEstimator room = Learn({}, truth, 500.0 * Matrix3d::Identity(), 120);
  CHECK((room.bias_mps2() - truth).norm() < 0.015);
}

TEST_CASE("a direction constrained at a slant is learnt only along it", "[slam]") {
  const Vector3d n = Vector3d(1.0, 1.0, 0.0).normalized();
  const Vector3d truth(0.05, -0.05, 0.0);  // orthogonal to n: nothing to learn
  const slam::AccelBiasEstimator f = Learn({}, truth, 800.0 * n * n.transpose(), 120);
  CHECK(f.bias_mps2().norm() < 0.01);
  const Vector3d along(0.03, 0.03, 0.0);
  const slam::AccelBiasEstimator g = Learn({}, along, 800.0 * n * n.transpose(), 120);
  CHECK((g.bias_mps2() - along).norm() < 0.01);
  CHECK(g.bias_mps2().z() == 0.0);
}

TEST_CASE("a disabled bias filter stays at zero", "[slam]") {
  slam::AccelBiasConfig off;
  off.enabled = false;
  const slam::AccelBiasEstimator f =
      Learn(off, Vector3d(0.05, 0.05, 0.05), 500.0 * Matrix3d::Identity(), 20);
  CHECK(f.bias_mps2().isZero());
}

TEST_CASE("a sweep far off what the filter expects does not move it", "[slam]") {
  const Matrix3d room = 500.0 * Matrix3d::Identity();
  const Vector3d truth(0.02, 0.0, 0.0);
  const Matrix3d M = -Matrix3d::Identity();
  for (double gate : {3.0, 0.0}) {
    slam::AccelBiasConfig config;
    config.innovation_gate_sigma = gate;
    slam::AccelBiasEstimator f = Learn(config, truth, room, 20);
    const Vector3d before = f.bias_mps2();
    // 0.8 m along x: a mapping gone astray for one sweep, five of its sigmas.
    const int used = f.Update(1.0, Vector3d(0.8, 0.0, 0.0), M, room);
    if (gate > 0.0) {
      CHECK(used == 2);
      CHECK(f.bias_mps2().x() == before.x());
    } else {
      CHECK(used == 3);
      CHECK(std::abs(f.bias_mps2().x() - before.x()) > 0.01);
    }
  }
}

TEST_CASE("a bias filter configured with a sigma of zero is refused, naming the field", "[slam]") {
  slam::AccelBiasConfig bad;
  bad.innovation_sigma_m = 0.0;
  CHECK_THROWS_WITH(slam::AccelBiasEstimator(bad), Catch::Contains("innovation_sigma_m"));
  bad = {};
  bad.random_walk_mps2_per_rts = -1.0;
  CHECK_THROWS_WITH(slam::AccelBiasEstimator(bad), Catch::Contains("random_walk_mps2_per_rts"));
}
