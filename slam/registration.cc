#include "slam/registration.h"

#include <algorithm>
#include <cmath>

#include "slam/so3.h"

namespace nodlab::slam {
using Eigen::Matrix3d;
using Eigen::Vector3d;
using Row6 = Eigen::Matrix<double, 1, 6>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

namespace {

// Distance from the moved point to the line, or signed distance to the plane, and its gradient
// with respect to the moved point.
double Distance(const Correspondence& c, const Vector3d& moved, Eigen::RowVector3d* grad) {
  const Vector3d v = moved - c.anchor;
  if (c.kind == Correspondence::Kind::kPlane) {
    *grad = c.axis.transpose();
    return v.dot(c.axis);
  }
  const Vector3d perp = v - v.dot(c.axis) * c.axis;
  const double d = perp.norm();
  *grad = d > 1e-12 ? Eigen::RowVector3d(perp.transpose() / d) : Eigen::RowVector3d::Zero();
  return d;
}

}  // namespace

Vector3d ApplyMotion(const Vector6d& x, double s, const Vector3d& p) {
  return RotationOperators(s * x.head<3>()).Rotate(p) + s * x.tail<3>();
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
  const RotationOperators R(c.s * x.head<3>());
  const Vector3d moved = R.Rotate(c.point) + c.s * x.tail<3>();
  Eigen::RowVector3d grad;  // d(distance)/d(moved point)
  const double d = Distance(c, moved, &grad);
  if (jacobian) {
    // Row vector through the chain (not matrix products): grad (-R [p]x Jr) s.
    jacobian->head<3>() =
        -c.s * R.RowTimesRightJacobian(RowTimesHat(R.RowTimesRotation(grad), c.point));
    jacobian->tail<3>() = grad * c.s;
  }
  return d;
}

Vector6d SolveLm(const std::vector<Correspondence>& cs, const Vector6d& x0, const LmConfig& config,
                 LmReport* report) {
  const auto residual = [&](int i, const Vector6d& x, Row6* J) { return Residual(cs[i], x, J); };
  return SolveRobustLm<6>(static_cast<int>(cs.size()), residual, x0, Matrix6d::Zero(),
                          Vector6d::Zero(), config, report);
}

namespace {

// What every correspondence shares at one parameter vector: the start correction's rotation
// and its Jacobian.
struct StartTerms {
  Matrix3d Re;
  Matrix3d dRe;  // -Re [.]x Jr(e) is applied as -Re * Hat(y) * Jr, so Jr is kept
};

StartTerms Start(const Vector12d& ex) { return {Exp(ex.head<3>()), RightJacobian(ex.head<3>())}; }

double SweepResidualWith(const Correspondence& c, const Vector12d& ex, const StartTerms& st,
                         Eigen::Matrix<double, 1, 12>* jacobian) {
  const RotationOperators Rs(c.s * ex.segment<3>(6));
  const Vector3d y =
      Rs.Rotate(c.point) + c.s * ex.tail<3>();  // after the motion, before the correction
  const Matrix3d& Re = st.Re;
  const Vector3d moved = Re * y + ex.segment<3>(3);
  Eigen::RowVector3d grad;
  const double d = Distance(c, moved, &grad);
  if (jacobian) {
    jacobian->segment<3>(0) = -(RowTimesHat(grad * Re, y) * st.dRe);
    jacobian->segment<3>(3) = grad;
    const Eigen::RowVector3d grad_y = grad * Re;
    jacobian->segment<3>(6) =
        -c.s * Rs.RowTimesRightJacobian(RowTimesHat(Rs.RowTimesRotation(grad_y), c.point));
    jacobian->segment<3>(9) = grad_y * c.s;
  }
  return d;
}

}  // namespace

double SweepResidual(const Correspondence& c, const Vector12d& ex,
                     Eigen::Matrix<double, 1, 12>* jacobian) {
  return SweepResidualWith(c, ex, Start(ex), jacobian);
}

Vector12d SolveSweepLm(const std::vector<Correspondence>& cs, const Vector12d& x0,
                       const Matrix12d& prior_information, const Vector12d& prior_mean,
                       const LmConfig& config, LmReport* report) {
  using Row12 = Eigen::Matrix<double, 1, 12>;
  Vector12d cached = Vector12d::Constant(std::nan(""));
  StartTerms terms = Start(Vector12d::Zero());
  const auto residual = [&](int i, const Vector12d& ex, Row12* J) {
    if (ex.head<3>() != cached.head<3>()) {
      cached = ex;
      terms = Start(ex);
    }
    return SweepResidualWith(cs[i], ex, terms, J);
  };
  return SolveRobustLm<12>(static_cast<int>(cs.size()), residual, x0, prior_information, prior_mean,
                           config, report);
}

}  // namespace nodlab::slam
