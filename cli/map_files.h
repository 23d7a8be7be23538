// The run's OctoMap occupancy tree (free space from the rays of each registered sweep), written
// beside the feature map's map.pcd (io/point_cloud_file.h). OctoMap stays in the .cc: its
// headers are heavy.
#pragma once

#include <memory>
#include <string>

#include "slam/loam.h"

namespace nodlab::cli {

class OccupancyMap {
 public:
  // resolution_m: voxel edge; max_range_m: rays are cut there (free space beyond is unknown).
  // Every sweep's points mark occupied voxels; free space is carved by the rays of every
  // ray_every-th sweep only, since consecutive sweeps of a nodding sensor cover the same space
  // and ray casting is most of the cost.
  OccupancyMap(double resolution_m, double max_range_m, int ray_every);
  ~OccupancyMap();
  void Insert(const slam::RegisteredSweep& sweep);
  // Writes the compact binary .bt; throws std::runtime_error naming the file on failure.
  void Write(const std::string& path);
  size_t leaf_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace nodlab::cli
