// The rotation formulas the registration evaluates for every residual: Rodrigues' coefficients
// by their series (below 1 rad) against the closed forms, the exponential map against Eigen's
// angle-axis, and the right Jacobian against central finite differences of Exp(w) p.
#include <catch2/catch.hpp>

#include <cmath>

#include "slam/so3.h"

using namespace nodlab;
using Eigen::Matrix3d;
using Eigen::Vector3d;

TEST_CASE("Rodrigues' coefficients by series agree with the closed forms", "[slam]") {
  for (double a = 1e-4; a < 1.6; a *= 1.07) {
    const slam::RodriguesCoefficients k = slam::Coefficients(a * a);
    // The closed forms lose digits to cancellation at small angles: compare where they do not.
    CHECK(k.sin_over_a == Approx(std::sin(a) / a).epsilon(1e-15));
    if (a > 1e-2) CHECK(k.one_minus_cos_a2 == Approx((1.0 - std::cos(a)) / (a * a)).epsilon(1e-12));
    if (a > 0.1) CHECK(k.a_minus_sin_a3 == Approx((a - std::sin(a)) / (a * a * a)).epsilon(1e-12));
  }
  for (double a : {-2.0, -0.9, -1e-3, 0.0, 0.3, 0.99, 1.5}) {
    double c, s;
    slam::CosSin(a, &c, &s);
    CHECK(c == Approx(std::cos(a)).epsilon(1e-15).margin(1e-16));
    CHECK(s == Approx(std::sin(a)).epsilon(1e-15).margin(1e-16));
  }
  // The limits at zero.
  const slam::RodriguesCoefficients zero = slam::Coefficients(0.0);
  CHECK(zero.sin_over_a == 1.0);
  CHECK(zero.one_minus_cos_a2 == 0.5);
  CHECK(zero.a_minus_sin_a3 == Approx(1.0 / 6.0).epsilon(1e-16));
}

TEST_CASE("Exp matches Eigen's angle-axis, and Jr finite differences, either side of 1 rad",
          "[slam]") {
  const Vector3d axis = Vector3d(0.3, -0.8, 0.5).normalized();
  const Vector3d p(1.5, -0.7, 2.2);
  for (double angle : {0.0, 1e-7, 0.05, 0.4, 0.99, 1.01, 2.5}) {
    const Vector3d w = angle * axis;
    const Matrix3d expected = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    const Matrix3d R = slam::Exp(w);
    CHECK((R - expected).norm() < 1e-15);
    const Matrix3d Jr = slam::RightJacobian(w);
    // d(Exp(w) p)/dw = -Exp(w) [p]x Jr(w).
    const Matrix3d analytic = -R * slam::Hat(p) * Jr;
    const double h = 1e-6;
    for (int i = 0; i < 3; ++i) {
      const Vector3d dw = h * Vector3d::Unit(i);
      const Vector3d numeric = (slam::Exp(w + dw) * p - slam::Exp(w - dw) * p) / (2.0 * h);
      CHECK((numeric - analytic.col(i)).norm() < 1e-8);
    }
  }
}

TEST_CASE("the rotation operators agree with the matrices they stand for", "[slam]") {
  const Vector3d p(1.5, -0.7, 2.2);
  const Eigen::RowVector3d g(0.2, 0.9, -0.4);
  for (double angle : {0.0, 0.03, 0.7, 1.3}) {
    const Vector3d w = angle * Vector3d(-0.6, 0.1, 0.79).normalized();
    const Matrix3d R = slam::Exp(w), Jr = slam::RightJacobian(w);
    const slam::RotationOperators op(w);
    CHECK((op.Rotate(p) - R * p).norm() < 1e-14);
    CHECK((op.RowTimesRotation(g) - g * R).norm() < 1e-14);
    CHECK((op.RowTimesRightJacobian(g) - g * Jr).norm() < 1e-14);
  }
}
