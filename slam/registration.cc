#include "slam/registration.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace nodlab::slam {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Row6 = Eigen::Matrix<double, 1, 6>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

Matrix3d Hat(const Vector3d& v) {
  Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

Matrix3d Exp(const Vector3d& w) {
  const double angle = w.norm();
  if (angle < 1e-12) return Matrix3d::Identity() + Hat(w);
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

// SO(3) right Jacobian: d(Exp(w) p)/dw = -Exp(w) [p]x Jr(w).
Matrix3d RightJacobian(const Vector3d& w) {
  const double a = w.norm();
  const Matrix3d W = Hat(w);
  if (a < 1e-6) return Matrix3d::Identity() - 0.5 * W;
  return Matrix3d::Identity() - (1.0 - std::cos(a)) / (a * a) * W +
         (a - std::sin(a)) / (a * a * a) * W * W;
}

struct Weighted {
  double cost = 0.0;
  int inliers = 0;
};

// The bisquare's cut-off at an iteration: wide at first, so that a poor initial guess does not
// reject the very points that would correct it, then halving down to the residuals' own scale.
double BisquareC(const std::vector<double>& residuals, int iteration, const LmConfig& config) {
  std::vector<double> a(residuals.size());
  for (size_t i = 0; i < a.size(); ++i) a[i] = std::abs(residuals[i]);
  double robust = 0.0;
  if (!a.empty()) {
    std::nth_element(a.begin(), a.begin() + a.size() / 2, a.end());
    robust = 4.685 * 1.4826 * a[a.size() / 2];
  }
  const double schedule = config.initial_bisquare_c_m * std::pow(0.5, iteration);
  return std::max({config.min_bisquare_c_m, schedule, robust});
}

double Bisquare(double r, double c) {
  if (std::abs(r) >= c) return 0.0;
  const double u = 1.0 - (r / c) * (r / c);
  return u * u;
}

// Tukey's rho: the robust cost LM decreases.
double Rho(double r, double c) {
  if (std::abs(r) >= c) return c * c / 6.0;
  const double u = 1.0 - (r / c) * (r / c);
  return c * c / 6.0 * (1.0 - u * u * u);
}

Weighted Cost(const std::vector<Correspondence>& cs, const Vector6d& x, double c) {
  Weighted w;
  for (const Correspondence& k : cs) {
    const double r = Residual(k, x, nullptr);
    w.cost += Rho(r, c);
    w.inliers += std::abs(r) < c;
  }
  return w;
}

}  // namespace

Vector3d ApplyMotion(const Vector6d& x, double s, const Vector3d& p) {
  return Exp(s * x.head<3>()) * p + s * x.tail<3>();
}

Pose3 MotionToPose(const Vector6d& x, double s) {
  Pose3 T = Pose3::Identity();
  T.linear() = Exp(s * x.head<3>());
  T.translation() = s * x.tail<3>();
  return T;
}

Vector6d PoseToMotion(const Pose3& pose) {
  const Eigen::AngleAxisd aa(pose.linear());
  Vector6d x;
  x.head<3>() = aa.angle() * aa.axis();
  x.tail<3>() = pose.translation();
  return x;
}

Correspondence LineThrough(const Vector3d& point, double s, const Vector3d& j, const Vector3d& l) {
  Correspondence c;
  c.kind = Correspondence::Kind::kLine;
  c.point = point;
  c.s = s;
  c.anchor = j;
  c.axis = (j - l).normalized();
  return c;
}

Correspondence PlaneThrough(const Vector3d& point, double s, const Vector3d& j, const Vector3d& l,
                            const Vector3d& m) {
  Correspondence c;
  c.kind = Correspondence::Kind::kPlane;
  c.point = point;
  c.s = s;
  c.anchor = j;
  c.axis = (j - l).cross(j - m).normalized();
  return c;
}

double Residual(const Correspondence& c, const Vector6d& x, Row6* jacobian) {
  const Vector3d w = c.s * x.head<3>();
  const Matrix3d R = Exp(w);
  const Vector3d moved = R * c.point + c.s * x.tail<3>();
  const Vector3d v = moved - c.anchor;
  double d;
  Eigen::RowVector3d grad;  // d(distance)/d(moved point)
  if (c.kind == Correspondence::Kind::kPlane) {
    d = v.dot(c.axis);
    grad = c.axis.transpose();
  } else {
    const Vector3d perp = v - v.dot(c.axis) * c.axis;
    d = perp.norm();
    grad = d > 1e-12 ? Eigen::RowVector3d(perp.transpose() / d) : Eigen::RowVector3d::Zero();
  }
  if (jacobian) {
    jacobian->head<3>() = grad * (-R * Hat(c.point) * RightJacobian(w)) * c.s;
    jacobian->tail<3>() = grad * c.s;
  }
  return d;
}

Vector6d SolveLm(const std::vector<Correspondence>& cs, const Vector6d& x0, const LmConfig& config,
                 LmReport* report) {
  LmReport r;
  Vector6d x = x0;
  double lambda = config.initial_lambda;
  std::vector<double> residuals(cs.size());
  Matrix6d keep = Matrix6d::Identity();  // projection onto the constrained directions
  for (r.iterations = 0; r.iterations < config.max_iterations && !cs.empty(); ++r.iterations) {
    for (size_t i = 0; i < cs.size(); ++i) residuals[i] = Residual(cs[i], x, nullptr);
    const double c = BisquareC(residuals, r.iterations, config);
    Matrix6d H = Matrix6d::Zero();
    Vector6d g = Vector6d::Zero();
    for (size_t i = 0; i < cs.size(); ++i) {
      Row6 J;
      const double res = Residual(cs[i], x, &J);
      const double w = Bisquare(res, c);
      H += w * J.transpose() * J;
      g += w * J.transpose() * res;
    }
    if (r.iterations == 0) {
      const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(H);

      Eigen::Matrix<double, 6, 6> V = eig.eigenvectors();
      for (int k = 0; k < 6; ++k) {
        if (eig.eigenvalues()[k] < config.degenerate_eigenvalue * static_cast<double>(cs.size())) {
          V.col(k).setZero();
          ++r.degenerate_directions;
        }
      }
      keep = V * V.transpose();
    }
    const double before = Cost(cs, x, c).cost;
    Matrix6d A = H;
    A.diagonal() += lambda * H.diagonal().cwiseMax(1e-9);
    const Vector6d step = keep * A.ldlt().solve(-g);
    const Vector6d candidate = x + step;
    if (Cost(cs, candidate, c).cost <= before) {
      x = candidate;
      lambda = std::max(lambda / 10.0, 1e-9);
      if (step.norm() < config.converged_step) {
        r.converged = true;
        ++r.iterations;
        break;
      }
    } else {
      lambda *= 10.0;
      if (lambda > 1e6) {
        r.converged = true;  // no step lowers the cost: a minimum
        ++r.iterations;
        break;
      }
    }
  }
  for (size_t i = 0; i < cs.size(); ++i) residuals[i] = Residual(cs[i], x, nullptr);
  const double c = BisquareC(residuals, r.iterations, config);
  double sum_w = 0.0, sum = 0.0;
  for (double res : residuals) {
    const double w = Bisquare(res, c);
    sum_w += w;
    sum += w * res * res;
    r.inliers += w > 0.0;
  }
  r.rms_m = sum_w > 0.0 ? std::sqrt(sum / sum_w) : 0.0;
  if (report) *report = r;
  return x;
}

}  // namespace nodlab::slam
