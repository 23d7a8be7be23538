// LOAM's mapping (section II.D): at each sweep's end the de-skewed sweep is registered to the
// map around the vehicle. Each feature's neighbours in the map are analysed by their covariance:
// one dominant eigenvalue makes an edge line, one small eigenvalue a planar patch; the pose is
// then refined by robust Levenberg-Marquardt on the distances, and the sweep joins the map,
// voxel-filtered (edges 5 cm, planes 10 cm) and bounded to a 500 m cube.
#pragma once

#include "slam/kd_tree.h"
#include "slam/lidar_odometry.h"
#include "slam/registration.h"
#include "slam/voxel_map.h"

namespace nodlab::slam {

struct MappingConfig {
  VoxelMapConfig edge_map{0.05, 10.0, 500.0};
  VoxelMapConfig plane_map{0.10, 10.0, 500.0};
  // Map cubes whose centre lies within this distance of the vehicle are matched against [m].
  double local_radius_m = 30.0;
  // Match-and-solve rounds.
  int rounds = 4;
  // Map neighbours per feature, and how far the farthest may be [m].
  int neighbours = 5;
  double max_neighbour_distance_m = 1.0;
  // An edge needs its largest eigenvalue this many times the second.
  double edge_eigen_ratio = 3.0;
  // A plane needs every neighbour within this distance of the fitted plane [m].
  double plane_max_offset_m = 0.2;
  // Fewer correspondences than this and the sweep is degenerate: the prior is kept.
  int min_correspondences = 50;
  LmConfig lm;
};

struct MappingReport {
  int edge_matches = 0;
  int plane_matches = 0;
  bool registered = false;  // false: empty map, or too few correspondences (prior kept)
  LmReport lm;
};

class LidarMapping {
 public:
  explicit LidarMapping(const MappingConfig& config);

  // The refined pose of the sweep (body at its end, in the world), from the prior; then the
  // sweep is added to the map at that pose.
  Pose3 Register(const ProjectedSweep& sweep, const Pose3& T_world_body_prior,
                 MappingReport* report);
  void Insert(const ProjectedSweep& sweep, const Pose3& T_world_body);
  const VoxelMap& edge_map() const { return edge_map_; }
  const VoxelMap& plane_map() const { return plane_map_; }

 private:
  std::vector<Correspondence> Match(const ProjectedSweep& sweep, const Pose3& T_world_body,
                                    const KdTree& edges, const KdTree& planes,
                                    MappingReport* report) const;

  MappingConfig config_;
  VoxelMap edge_map_, plane_map_;
};

}  // namespace nodlab::slam
