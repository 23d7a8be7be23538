#include "slam/local_map.h"

#include <algorithm>

namespace nodlab::slam {

void LocalMap::Update(const VoxelMap& map, const std::vector<Eigen::Vector3d>& added,
                      const Eigen::Vector3d& centre_world) {
  recent_points_.insert(recent_points_.end(), added.begin(), added.end());
  const bool moved = (centre_world - base_centre_world_).norm() > config_.margin_m;
  const bool grown =
      static_cast<double>(recent_points_.size()) > config_.regrow_fraction * base_.size() ||
      map.size() < static_cast<size_t>(config_.small_map_points);
  if (base_builds_ == 0 || moved || grown) {
    base_centre_world_ = centre_world;
    base_ = KdTree(map.PointsNear(centre_world, config_.radius_m + config_.margin_m));
    recent_points_.clear();
    recent_ = KdTree();
    ++base_builds_;
    return;
  }
  if (!added.empty()) recent_ = KdTree(recent_points_);
}

int LocalMap::Nearest(const Eigen::Vector3d& q, int k, double max_distance_m,
                      Eigen::Vector3d* points, double* squared_distances_m2) const {
  k = std::min(k, kMaxK);
  int base_found[kMaxK], recent_found[kMaxK];
  double base_d2[kMaxK], recent_d2[kMaxK];
  const double max_m2 = max_distance_m * max_distance_m;
  const int nb = base_.NearestWithin(q, k, max_m2, base_found, base_d2);
  const int nr = recent_.NearestWithin(q, k, max_m2, recent_found, recent_d2);
  // Merge the two nearest-first lists; on equal distance the base's point comes first.
  int i = 0, j = 0, n = 0;
  for (; n < k && (i < nb || j < nr); ++n) {
    if (j == nr || (i < nb && base_d2[i] <= recent_d2[j])) {
      points[n] = base_.points()[base_found[i]];
      squared_distances_m2[n] = base_d2[i++];
    } else {
      points[n] = recent_.points()[recent_found[j]];
      squared_distances_m2[n] = recent_d2[j++];
    }
  }
  return n;
}

}  // namespace nodlab::slam
