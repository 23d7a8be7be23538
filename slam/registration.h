// The geometry LOAM's odometry and mapping both solve: feature points matched to lines (edges)
// and planes, a 6-DoF motion found by Levenberg-Marquardt on their distances (eq. (2), (3), (9)
// of the paper) with Tukey bisquare weights, and a point's share of the motion interpolated
// linearly in time to de-skew it (eq. (4), (5)).
//
// A motion x = [w; t] (rotation vector, translation) moves a point as T(s x) p = R(s w) p + s t,
// where s in [0, 1] is the fraction of the motion the point underwent.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "slam/frames.h"
#include "slam/robust_lm.h"

namespace nodlab::slam {

using Vector6d = Eigen::Matrix<double, 6, 1>;

Eigen::Vector3d ApplyMotion(const Vector6d& x, double s, const Eigen::Vector3d& p);
Pose3 MotionToPose(const Vector6d& x, double s = 1.0);
Vector6d PoseToMotion(const Pose3& pose);

struct Correspondence {
  enum class Kind { kLine, kPlane };
  Kind kind = Kind::kPlane;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   // source point, before the motion
  double s = 1.0;                                    // fraction of the motion it underwent
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();  // a point of the line or plane (target)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   // unit line direction or plane normal
};

// Eq. (2): the line through j and l. Eq. (3): the plane through j, l and m.
Correspondence LineThrough(const Eigen::Vector3d& point, double s, const Eigen::Vector3d& j,
                           const Eigen::Vector3d& l);
Correspondence PlaneThrough(const Eigen::Vector3d& point, double s, const Eigen::Vector3d& j,
                            const Eigen::Vector3d& l, const Eigen::Vector3d& m);

// Distance to the line, or signed distance to the plane, after the motion; with its derivative
// with respect to x when `jacobian` is given.
double Residual(const Correspondence& c, const Vector6d& x, Eigen::Matrix<double, 1, 6>* jacobian);

// Minimises the robust sum of squared distances over x, from x0, with fixed correspondences.
Vector6d SolveLm(const std::vector<Correspondence>& correspondences, const Vector6d& x0,
                 const LmConfig& config, LmReport* report);

// A sweep whose start pose is itself uncertain: the parameters are [e; x], a correction e of the
// start pose (in the start frame, T_start' = T_start T(e)) and the motion x over the sweep, so a
// point moves as T(e) T(s x) p. Correspondences are in the uncorrected start frame. The Gaussian
// prior [e; x] ~ N(prior_mean, prior_information^-1) keeps the start near where the previous
// sweep ended and the motion near what the velocity and the IMU predict, wherever the map
// constrains them poorly.
using Vector12d = Eigen::Matrix<double, 12, 1>;
using Matrix12d = Eigen::Matrix<double, 12, 12>;
Vector12d SolveSweepLm(const std::vector<Correspondence>& correspondences, const Vector12d& x0,
                       const Matrix12d& prior_information, const Vector12d& prior_mean,
                       const LmConfig& config, LmReport* report);
double SweepResidual(const Correspondence& c, const Vector12d& ex,
                     Eigen::Matrix<double, 1, 12>* jacobian);

}  // namespace nodlab::slam
