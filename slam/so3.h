// The few rotation-group formulas the registration needs: hat, exponential map and its right
// Jacobian (d(Exp(w) p)/dw = -Exp(w) [p]x Jr(w)).
#pragma once

#include <array>
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace nodlab::slam {

inline Eigen::Matrix3d Hat(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m(0, 0) = 0.0, m(0, 1) = -v.z(), m(0, 2) = v.y();
  m(1, 0) = v.z(), m(1, 1) = 0.0, m(1, 2) = -v.x();
  m(2, 0) = -v.y(), m(2, 1) = v.x(), m(2, 2) = 0.0;
  return m;
}

// The row vector v^T [p]x, i.e. (v x p)^T: a Jacobian row through a rotated point's hat.
inline Eigen::RowVector3d RowTimesHat(const Eigen::RowVector3d& v, const Eigen::Vector3d& p) {
  return v.transpose().cross(p).transpose();
}

// The coefficients of Rodrigues' formula and of the right Jacobian, as functions of a2 = |w|^2:
// Exp(w) = I + sin_a/a [w]x + (1 - cos a)/a^2 [w]x^2 and
// Jr(w) = I - (1 - cos a)/a^2 [w]x + (a - sin a)/a^3 [w]x^2.
struct RodriguesCoefficients {
  double sin_over_a;        // sin(a) / a
  double one_minus_cos_a2;  // (1 - cos a) / a^2
  double a_minus_sin_a3;    // (a - sin a) / a^3
};

namespace so3_detail {
// The series' coefficients 1 / (2k + first)! with alternating signs, k = 0..8, made at compile
// time.
constexpr std::array<double, 9> SeriesCoefficients(int first) {
  std::array<double, 9> c{};
  double inverse_factorial = 1.0;
  for (int n = 2; n <= first; ++n) inverse_factorial /= n;
  for (int k = 0; k < 9; ++k) {
    const int n = 2 * k + first;
    if (k > 0) inverse_factorial /= (n - 1) * n;
    c[k] = (k % 2 == 0 ? 1.0 : -1.0) * inverse_factorial;
  }
  return c;
}
inline double Horner(const std::array<double, 9>& c, double x) {
  double sum = c[8];
  for (int k = 7; k >= 0; --k) sum = sum * x + c[k];
  return sum;
}
}  // namespace so3_detail

// Below 1 rad by the Taylor series, whose first omitted term is under 1e-17 there: no square
// root, sine, cosine or division, which were most of a residual's cost; above, by the closed
// forms. The rotations of a sweep's motion and its points' shares of it stay far below 1 rad.
inline RodriguesCoefficients Coefficients(double a2) {
  if (a2 < 1.0) {
    static constexpr std::array<double, 9> kSin = so3_detail::SeriesCoefficients(1);
    static constexpr std::array<double, 9> kCos = so3_detail::SeriesCoefficients(2);
    static constexpr std::array<double, 9> kSinJ = so3_detail::SeriesCoefficients(3);
    return {so3_detail::Horner(kSin, a2), so3_detail::Horner(kCos, a2),
            so3_detail::Horner(kSinJ, a2)};
  }
  const double a = std::sqrt(a2);
  const double s = std::sin(a), c = std::cos(a);
  return {s / a, (1.0 - c) / a2, (a - s) / (a2 * a)};
}

// The cosine and sine of a: by the series below 1 rad, as exact as std::cos and std::sin there
// and a fraction of their cost.
inline void CosSin(double a, double* c, double* s) {
  if (a * a >= 1.0) {
    *c = std::cos(a);
    *s = std::sin(a);
    return;
  }
  const RodriguesCoefficients k = Coefficients(a * a);
  *c = 1.0 - a * a * k.one_minus_cos_a2;
  *s = a * k.sin_over_a;
}

// [w]x^2 = w w^T - |w|^2 I, without the matrix product.
inline Eigen::Matrix3d HatSquared(const Eigen::Vector3d& w) {
  return w * w.transpose() - w.squaredNorm() * Eigen::Matrix3d::Identity();
}

inline Eigen::Matrix3d Exp(const Eigen::Vector3d& w) {
  const RodriguesCoefficients k = Coefficients(w.squaredNorm());
  return Eigen::Matrix3d::Identity() + k.sin_over_a * Hat(w) + k.one_minus_cos_a2 * HatSquared(w);
}

inline Eigen::Matrix3d RightJacobian(const Eigen::Vector3d& w) {
  const RodriguesCoefficients k = Coefficients(w.squaredNorm());
  return Eigen::Matrix3d::Identity() - k.one_minus_cos_a2 * Hat(w) +
         k.a_minus_sin_a3 * HatSquared(w);
}

// Exp(w) and Jr(w) as operators on vectors, from one set of coefficients, without forming either
// matrix: a residual needs Exp(w) p, g^T Exp(w) and v^T Jr(w) once each, and the matrices cost
// more to build than those three products.
class RotationOperators {
 public:
  explicit RotationOperators(const Eigen::Vector3d& w) : w_(w), k_(Coefficients(w.squaredNorm())) {}
  // Exp(w) p = p + sin_a/a (w x p) + (1 - cos a)/a^2 w x (w x p).
  Eigen::Vector3d Rotate(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d wp = w_.cross(p);
    return p + k_.sin_over_a * wp + k_.one_minus_cos_a2 * w_.cross(wp);
  }
  // g^T Exp(w) = (Exp(-w) g)^T.
  Eigen::RowVector3d RowTimesRotation(const Eigen::RowVector3d& g) const {
    const Eigen::Vector3d wg = w_.cross(g.transpose());
    return (g.transpose() - k_.sin_over_a * wg + k_.one_minus_cos_a2 * w_.cross(wg)).transpose();
  }
  // v^T Jr(w) = v^T - (1 - cos a)/a^2 v^T [w]x + (a - sin a)/a^3 v^T [w]x^2, with
  // v^T [w]x = (v x w)^T.
  Eigen::RowVector3d RowTimesRightJacobian(const Eigen::RowVector3d& v) const {
    const Eigen::Vector3d vw = v.transpose().cross(w_);
    return (v.transpose() - k_.one_minus_cos_a2 * vw + k_.a_minus_sin_a3 * vw.cross(w_))
        .transpose();
  }

 private:
  Eigen::Vector3d w_;
  RodriguesCoefficients k_;
};

}  // namespace nodlab::slam
