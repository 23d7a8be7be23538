// LOAM's LiDAR odometry (section II.C of the paper): the feature points of the current sweep,
// received so far, are matched to the previous sweep projected to its end, which is this
// sweep's start; the motion over [t0, t] is solved by Levenberg-Marquardt with each point's share
// interpolated in time. At the sweep's end its points are projected to the end time and become
// the next sweep's reference, and the mapping's input.
#pragma once

#include <vector>

#include "slam/imu_compensator.h"
#include "slam/kd_tree.h"
#include "slam/kept_correspondences.h"
#include "slam/registration.h"

namespace nodlab::slam {

struct FeaturePoint {
  Eigen::Vector3d p_body;  // at the point's own instant
  double t_s = 0.0;
  int line = 0;  // scan-line number, consecutive in time
};

struct SweepFeatures {
  std::vector<FeaturePoint> sharp, less_sharp, flat, less_flat;
  void Clear() { sharp.clear(), less_sharp.clear(), flat.clear(), less_flat.clear(); }
};

// A sweep's features de-skewed into the body frame at one instant, and for each planar one the
// unit direction toward where the body was when it was seen (same frame): the face it lies on.
// The body's origin stands for the sensor's, a few centimetres off: no surface lies between them.
struct ProjectedSweep {
  std::vector<Eigen::Vector3d> edges, planes;
  std::vector<int> edge_lines, plane_lines;
  std::vector<Eigen::Vector3d> plane_views;
};

// The odometry's solver: few iterations (each round matches again), and a direction counts as
// constrained only when the correspondences give it, on average, 2% of what one correspondence
// along it would (LmConfig::degenerate_eigenvalue). Below that, as along a corridor, a few
// door-frame matches would decide it, and one wrong match slides the estimate; so it keeps the
// guess, which the IMU carries. (At 0.2%, seed 2 of the indoor loop at 2 m/s slid 9 m along
// corridor_north.)
inline LmConfig OdometryLm() {
  LmConfig lm;
  lm.max_iterations = 6;
  lm.degenerate_eigenvalue = 0.02;
  return lm;
}

struct OdometryConfig {
  // Match-and-solve rounds per estimate (correspondences are found again in each).
  int rounds = 3;
  // Nearest candidates searched for j, l and m.
  int candidates = 20;
  // Scan lines apart that still count as neighbouring lines.
  int neighbour_lines = 3;
  // Farthest a correspondence may be [m].
  double max_match_distance_m = 1.0;
  // Eq. (3)'s plane through j, l and m is kept only if the reference's nearest points to the
  // feature (up to six) all lie within this distance of it. Three points that straddle two
  // surfaces, such as a floor and a wall near their corner, make a plane tilted between them
  // whose normal pulls along directions neither surface constrains (along a corridor's axis:
  // the first short sweep of the held-out corridor). A point of a scan line other than j's and
  // m's must lie within it too: near such a corner the nearest points may all be j's line [m].
  double plane_max_offset_m = 0.02;
  // A feature that has moved less than this since its correspondence was found keeps it, from
  // round to round and from one estimate of the sweep to the next (LOAM's odometry re-finds its
  // correspondences only every fifth iteration) [m].
  double rematch_distance_m = 0.02;
  LmConfig lm = OdometryLm();
};

struct OdometryReport {
  int edge_matches = 0;
  int plane_matches = 0;
  LmReport lm;
};

class LidarOdometry {
 public:
  // Throws std::invalid_argument unless 3 <= candidates <= kMaxCandidates.
  explicit LidarOdometry(const OdometryConfig& config);
  static constexpr int kMaxCandidates = KdTree::kMaxBoundedK;

  // The previous sweep, projected to this sweep's start.
  void SetReference(const ProjectedSweep& reference);
  bool has_reference() const { return edge_tree_.size() + plane_tree_.size() > 0; }

  // The motion x over [t0_s, t_s] (body at t -> body at t0) from the current sweep's sharp and
  // flat points (de-skewed by the IMU already, see Deskew), starting from x0. Each call of a sweep
  // passes the features of the calls before it first, in the same order (the sweep so far), so
  // their correspondences can be kept.
  Vector6d Estimate(const SweepFeatures& current, double t0_s, double t_s, const Vector6d& x0,
                    OdometryReport* report);

 private:
  std::vector<Correspondence> Match(const SweepFeatures& current, double t0_s, double t_s,
                                    const Vector6d& x, OdometryReport* report);
  // What a lookup made of the nearest candidates so far: a correspondence, none at all, or it
  // needs more candidates.
  enum class Pick { kFound, kNone, kMore };
  template <typename PickFn>
  bool Search(const KdTree& tree, const Eigen::Vector3d& q, const PickFn& pick) const;
  bool EdgeAt(const Eigen::Vector3d& q, const Eigen::Vector3d& p, Correspondence* c) const;
  bool PlaneAt(const Eigen::Vector3d& q, const Eigen::Vector3d& p, Correspondence* c) const;

  OdometryConfig config_;
  KdTree edge_tree_, plane_tree_;
  std::vector<int> edge_lines_, plane_lines_;
  KeptCorrespondences kept_edges_, kept_planes_;  // sharp and flat
};

// The sweep's points with the IMU's deviation from constant velocity taken out, D(t) p, ready
// for the linear de-skew T(s x); unchanged when the IMU is off. Done once per solve, not per
// iteration.
// Only the sets their user reads are done (the others come back empty): the odometry's sharp and
// flat, or the mapping's less-sharp and less-flat.
enum class DeskewFor { kOdometry, kMapping };
SweepFeatures Deskew(const SweepFeatures& sweep, const ImuSweep& imu, DeskewFor user);

// Each less-sharp and less-flat point (de-skewed by the IMU) moved to the body frame at t1_s, the
// end of [t0_s, t1_s] whose motion is x: T(x)^-1 T(s x) p.
ProjectedSweep ProjectToEnd(const SweepFeatures& sweep, double t0_s, double t1_s,
                            const Vector6d& x);

}  // namespace nodlab::slam
