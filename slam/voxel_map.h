// The LOAM map (sec. VI): registered feature points kept voxel-filtered, stored in cubes so that
// only the cubes around a new sweep are extracted into the k-d tree for matching (the paper's
// 10 m cubic areas), and bounded to a cube around the origin so that memory stays bounded.
#pragma once

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include <Eigen/Core>

namespace nodlab::slam {

struct VoxelMapConfig {
  // Voxel filter edge: one point is kept per voxel [m]. LOAM's edge map uses 0.05, planar 0.1.
  double voxel_m = 0.1;
  // Edge of the cubes the map is organised in, the unit PointsNear selects [m].
  double cube_m = 10.0;
  // Edge of the map: points outside [-bound/2, bound/2]^3 around the origin are dropped [m].
  double bound_m = 500.0;
};

// Map points, each with the unit direction from it toward where the sensor saw it from (world
// frame): which face of a surface the point lies on, so that the floor above a slab is not
// taken for the ceiling below it. A zero view is unknown and takes either face. Views are kept in
// single precision: which side of a surface is all they tell.
struct SeenPoints {
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3f> views;  // one per point, or empty for all unknown
};

// After points_before points were followed by others up to points_after, with added_views for the
// first of those (empty: unknown): views again one per point, unknown ones zero, or still empty
// while no point has a view.
void AppendViews(std::vector<Eigen::Vector3f>* views, size_t points_before,
                 const std::vector<Eigen::Vector3f>& added_views, size_t points_after);

// The key of the cell of edge cell_m holding p: equal keys, same cell, for cells within 2^20 of
// the origin on each axis (in-bound points of a valid VoxelMapConfig, or a sweep's own points).
uint64_t VoxelKey(const Eigen::Vector3d& p, double cell_m);

// Order of every returned list: cubes by (x, y, z) key, lexicographically; within a cube, the
// order the points were added. Nothing depends on hash-table order, so equal inputs give equal
// maps. Points are stored in single precision (memory, for maps of ~1e6 points): a returned point
// is the added one rounded to float, within 2e-5 m of it inside a 500 m bound.
class VoxelMap {
 public:
  // Throws std::invalid_argument naming the field when a size is not positive and finite, or
  // when bound_m / voxel_m or bound_m / cube_m exceeds the key range (2^20).
  explicit VoxelMap(const VoxelMapConfig& config);

  // Adds world-frame points; the first point to fall in a voxel (in argument order, then call
  // order) is kept and later ones in that voxel are dropped, as are points outside the bound and
  // non-finite ones. Returns how many points were kept; `kept`, if given, gets them as stored,
  // with their views if seen_world has views.
  int Add(const SeenPoints& seen_world, SeenPoints* kept = nullptr);
  // The same for points of unknown view.
  int Add(const std::vector<Eigen::Vector3d>& points_world,
          std::vector<Eigen::Vector3d>* kept = nullptr);

  // The points of every cube whose centre is within radius_m of centre_world (by cube-centre
  // distance, so points up to radius_m + cube_m * sqrt(3) / 2 away may come back, and some
  // points nearer than radius_m may not). Views are empty when none of those points has one.
  SeenPoints PointsNear(const Eigen::Vector3d& centre_world, double radius_m) const;
  std::vector<Eigen::Vector3d> AllPoints() const;

  size_t size() const { return voxels_.size(); }
  size_t cube_count() const { return cubes_.size(); }
  const VoxelMapConfig& config() const { return config_; }

 private:
  // An integer (x, y, z) cell index packed into 64 bits, biased so that packed order is
  // lexicographic order.
  using Key = uint64_t;
  struct KeyHash {
    size_t operator()(Key key) const;
  };

  std::vector<Key> CubesNear(const Eigen::Vector3d& centre_world, double radius_m) const;
  // A cube's points in insertion order, rounded to float, and their views alongside (empty while
  // none of its points has a view).
  struct Cube {
    std::vector<Eigen::Vector3f> points, views;
  };

  SeenPoints Gather(const std::vector<Key>& sorted_cubes) const;

  VoxelMapConfig config_;
  std::unordered_set<Key, KeyHash> voxels_;  // occupied voxels
  std::unordered_map<Key, Cube, KeyHash> cubes_;
};

}  // namespace nodlab::slam
