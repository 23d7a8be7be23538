// The velocity change carried along directions the map does not see (slam/unseen_velocity.h),
// against the weight worked by hand: a drift-sized change shrinks toward constant velocity, a
// manoeuvre stands, and seen directions are never touched, whatever the frame.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include "slam/unseen_velocity.h"

using namespace nodlab::slam;
using Eigen::Vector3d;

TEST_CASE("along an unseen direction a drift-sized velocity change shrinks, a manoeuvre stands",
          "[unseen_velocity]") {
  const UnseenVelocityConfig config;  // sigma 0.1 m/s, unseen below 20 matches' worth
  REQUIRE(config.sigma_mps == 0.1);
  // A corridor along z: thousands of matches across it, 5 along it.
  const Eigen::Matrix3d information = Vector3d(4000.0, 3000.0, 5.0).asDiagonal();

  // 0.05 m/s along z, the tilt leak's size: w = 0.05^2 / (0.05^2 + 0.1^2) = 0.2.
  Vector3d dv = UnseenVelocityChange(Vector3d(0.05, -0.05, 0.05), information, config).dv_mps;
  CHECK(dv.x() == Approx(0.05).margin(1e-15));
  CHECK(dv.y() == Approx(-0.05).margin(1e-15));
  CHECK(dv.z() == Approx(0.01).epsilon(1e-12));
  // Braking by 1 m/s over the sweep: w = 1 / 1.01.
  dv = UnseenVelocityChange(Vector3d(0.0, 0.0, -1.0), information, config).dv_mps;
  CHECK(dv.z() == Approx(-1.0 / 1.01).epsilon(1e-12));
  // At sigma the change is halved; with sigma 0 nothing is.
  CHECK(UnseenVelocityChange(Vector3d(0, 0, 0.1), information, config).dv_mps.z() ==
        Approx(0.05).epsilon(1e-12));
  UnseenVelocityConfig off = config;
  off.sigma_mps = 0.0;
  CHECK(UnseenVelocityChange(Vector3d(0.3, 0.2, 0.05), information, off).dv_mps ==
        Vector3d(0.3, 0.2, 0.05));
  // Everything seen: the IMU's change whole.
  const Eigen::Matrix3d seen = Vector3d(4000.0, 3000.0, 25.0).asDiagonal();
  CHECK(UnseenVelocityChange(Vector3d(0.3, 0.2, 0.05), seen, config).dv_mps ==
        Vector3d(0.3, 0.2, 0.05));
}

TEST_CASE("the unseen direction is the information's own, in any frame", "[unseen_velocity]") {
  // The same corridor turned 30 degrees about x and 50 about z.
  const Eigen::Matrix3d R =
      (Eigen::AngleAxisd(0.87, Vector3d::UnitZ()) * Eigen::AngleAxisd(0.52, Vector3d::UnitX()))
          .toRotationMatrix();
  const Eigen::Matrix3d information =
      R * Vector3d(4000.0, 3000.0, 5.0).asDiagonal() * R.transpose();
  const Vector3d axis = R.col(2);
  const Vector3d across = R.col(0) * 0.2 - R.col(1) * 0.3;
  const Vector3d dv =
      UnseenVelocityChange(across + axis * 0.05, information, UnseenVelocityConfig{}).dv_mps;
  CHECK((dv - across - axis * 0.01).norm() < 1e-12);
  // Two unseen directions (a shaft, seen only across one wall pair): each weighed alone.
  const Eigen::Matrix3d shaft = Vector3d(4000.0, 5.0, 5.0).asDiagonal();
  const Vector3d d2 =
      UnseenVelocityChange(Vector3d(0.1, 0.05, 1.0), shaft, UnseenVelocityConfig{}).dv_mps;
  CHECK(d2.x() == Approx(0.1).margin(1e-15));
  CHECK(d2.y() == Approx(0.01).epsilon(1e-12));
  CHECK(d2.z() == Approx(1.0 / 1.01).epsilon(1e-12));
}

TEST_CASE("the weighed change's Jacobian matches finite differences", "[unseen_velocity]") {
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.6, Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  const Eigen::Matrix3d information = R * Vector3d(900.0, 8.0, 2.0).asDiagonal() * R.transpose();
  const UnseenVelocityConfig config;
  for (const Vector3d& dv :
       {Vector3d(0.03, -0.02, 0.07), Vector3d(0.4, 0.1, -0.2), Vector3d(0, 0, 0)}) {
    const Eigen::Matrix3d J = UnseenVelocityChange(dv, information, config).jacobian;
    const double h = 1e-6;
    for (int c = 0; c < 3; ++c) {
      const Vector3d step = Vector3d::Unit(c) * h;
      const Vector3d numeric = (UnseenVelocityChange(dv + step, information, config).dv_mps -
                                UnseenVelocityChange(dv - step, information, config).dv_mps) /
                               (2 * h);
      CHECK((J.col(c) - numeric).norm() < 1e-7);
    }
  }
}
