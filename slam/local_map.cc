#include "slam/local_map.h"

#include <algorithm>
#include <utility>

namespace nodlab::slam {
namespace {

// Empty views are all unknown (the edge map's).
Eigen::Vector3d ViewOf(const std::vector<Eigen::Vector3f>& views, int index) {
  if (views.empty()) return Eigen::Vector3d::Zero();
  return views[index].cast<double>();
}

}  // namespace

void LocalMap::Update(const VoxelMap& map, const SeenPoints& added,
                      const Eigen::Vector3d& centre_world) {
  std::vector<Eigen::Vector3d>& recent_points = recent_seen_.points;
  const size_t before = recent_points.size();
  recent_points.insert(recent_points.end(), added.points.begin(), added.points.end());
  AppendViews(&recent_seen_.views, before, added.views, recent_points.size());
  const bool moved = (centre_world - base_centre_world_).norm() > config_.margin_m;
  const bool grown =
      static_cast<double>(recent_points.size()) > config_.regrow_fraction * base_.size() ||
      map.size() < static_cast<size_t>(config_.small_map_points);
  if (base_builds_ == 0 || moved || grown) {
    base_centre_world_ = centre_world;
    SeenPoints near = map.PointsNear(centre_world, config_.radius_m + config_.margin_m);
    base_ = KdTree(std::move(near.points));
    base_views_ = std::move(near.views);
    recent_seen_ = SeenPoints();
    recent_ = KdTree();
    ++base_builds_;
    return;
  }
  if (!added.points.empty()) recent_ = KdTree(recent_points);
}

int LocalMap::Nearest(const Eigen::Vector3d& q, int k, double max_distance_m,
                      Eigen::Vector3d* points, double* squared_distances_m2,
                      Eigen::Vector3d* views) const {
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
      if (views) views[n] = ViewOf(base_views_, base_found[i]);
      squared_distances_m2[n] = base_d2[i++];
    } else {
      points[n] = recent_.points()[recent_found[j]];
      if (views) views[n] = ViewOf(recent_seen_.views, recent_found[j]);
      squared_distances_m2[n] = recent_d2[j++];
    }
  }
  return n;
}

}  // namespace nodlab::slam
