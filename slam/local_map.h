// The part of a voxel map that mapping matches against (LOAM's cubes around the vehicle), kept
// as k-d trees from sweep to sweep rather than rebuilt for every sweep: a base tree over the
// cubes around where it was built, with a margin, and a small tree over the points added since.
// The base is rebuilt only when the vehicle has moved beyond the margin or the points added since
// have grown to a fraction of it, so each sweep costs a build of a few thousand points rather than
// of the whole local map. Every cube within radius_m of the vehicle is always in one of the two.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "slam/kd_tree.h"
#include "slam/voxel_map.h"

namespace nodlab::slam {

struct LocalMapConfig {
  // Cubes whose centre lies within this distance of the vehicle are matched against [m].
  double radius_m = 30.0;
  // The base tree takes cubes this much farther out, and is rebuilt when the vehicle has moved
  // this far from where it was built [m].
  double margin_m = 10.0;
  // The base is rebuilt when the points added since reach this fraction of it: the balance
  // between rebuilding the base (rarely, big) and the recent tree (every sweep, small) that
  // minimises their sum for a map growing by a sweep's points at a time.
  double regrow_fraction = 0.1;
  // Below this many points in all, the base is rebuilt whenever anything is added [count].
  int small_map_points = 5000;
};

class LocalMap {
 public:
  explicit LocalMap(const LocalMapConfig& config) : config_(config) {}

  // After `added` (the points the map kept, with their views) joined `map`, with the vehicle now
  // at centre_world.
  void Update(const VoxelMap& map, const SeenPoints& added, const Eigen::Vector3d& centre_world);

  // Up to k (<= kMaxK) nearest points within max_distance_m over both trees, nearest first, with
  // their squared distances [m^2] and, if views is given, their views, into buffers of at least
  // k entries. Safe to call from several threads at once.
  int Nearest(const Eigen::Vector3d& q, int k, double max_distance_m, Eigen::Vector3d* points,
              double* squared_distances_m2, Eigen::Vector3d* views = nullptr) const;
  static constexpr int kMaxK = KdTree::kMaxBoundedK;

  size_t size() const { return base_.size() + recent_.size(); }
  int base_builds() const { return base_builds_; }

 private:
  LocalMapConfig config_;
  KdTree base_, recent_;
  // By base_'s / recent_'s point index; empty when no point has a view.
  std::vector<Eigen::Vector3f> base_views_;
  SeenPoints recent_seen_;
  Eigen::Vector3d base_centre_world_ = Eigen::Vector3d::Zero();
  int base_builds_ = 0;
};

}  // namespace nodlab::slam
