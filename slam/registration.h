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

struct LmConfig {
  int max_iterations = 15;
  double initial_lambda = 1e-4;
  // Bisquare weights with cut-off c: initial_bisquare_c_m at the first iteration, halving at each
  // one, but never below 4.685 x the residuals' robust sigma (1.4826 x their median absolute
  // value) nor below min_bisquare_c_m, so a good fit does not throw away half its points [m].
  double initial_bisquare_c_m = 1.0;
  double min_bisquare_c_m = 0.05;
  // Directions of the motion constrained less than this (eigenvalue of J^T W J per
  // correspondence) are degenerate: the solution is not moved along them (Zhang 2016's solution
  // remapping), so they keep the motion prior.
  double degenerate_eigenvalue = 2e-3;
  // Converged once a step moves no point by more than about this [m or rad].
  double converged_step = 1e-6;
};

struct LmReport {
  int iterations = 0;
  bool converged = false;
  int degenerate_directions = 0;
  int inliers = 0;       // correspondences with a non-zero weight at the end
  double rms_m = 0.0;    // weighted RMS distance at the end
};

// Minimises the robust sum of squared distances over x, from x0, with fixed correspondences.
Vector6d SolveLm(const std::vector<Correspondence>& correspondences, const Vector6d& x0,
                 const LmConfig& config, LmReport* report);

}  // namespace nodlab::slam
