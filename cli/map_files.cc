#include "cli/map_files.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include <octomap/OcTree.h>

#include "cli/quiet_stderr.h"

namespace nodlab::cli {

struct OccupancyMap::Impl {
  explicit Impl(double resolution_m) : tree(resolution_m) {}
  octomap::OcTree tree;
  double max_range_m = 20.0;
  int ray_every = 5;
  int sweeps = 0;
};

OccupancyMap::OccupancyMap(double resolution_m, double max_range_m, int ray_every)
    : impl_(std::make_unique<Impl>(resolution_m)) {
  impl_->max_range_m = max_range_m;
  impl_->ray_every = std::max(1, ray_every);
}

OccupancyMap::~OccupancyMap() = default;

void OccupancyMap::Insert(const slam::RegisteredSweep& sweep) {
  octomap::Pointcloud cloud;
  cloud.reserve(sweep.points_body.size());
  for (const Eigen::Vector3d& p_body : sweep.points_body) {
    const Eigen::Vector3d p = sweep.T_world_body * p_body;
    cloud.push_back(static_cast<float>(p.x()), static_cast<float>(p.y()),
                    static_cast<float>(p.z()));
  }
  const Eigen::Vector3d o = sweep.T_world_body * sweep.lidar_origin_body;
  if (impl_->sweeps++ % impl_->ray_every == 0) {
    // Discretised: one ray per end voxel.
    impl_->tree.insertPointCloud(cloud, octomap::point3d(o.x(), o.y(), o.z()), impl_->max_range_m,
                                 /*lazy_eval=*/true, /*discretize=*/true);
    return;
  }
  for (const octomap::point3d& p : cloud) {
    if ((p - octomap::point3d(o.x(), o.y(), o.z())).norm() <= impl_->max_range_m) {
      impl_->tree.updateNode(p, true, /*lazy_eval=*/true);
    }
  }
}

void OccupancyMap::Write(const std::string& path) {
  impl_->tree.updateInnerOccupancy();
  const bool ok = [&] {
    const QuietStderr quiet;  // OctoMap's progress messages
    return impl_->tree.writeBinary(path);
  }();
  if (!ok) throw std::runtime_error(path + ": cannot write the OctoMap");
}

size_t OccupancyMap::leaf_count() const { return impl_->tree.getNumLeafNodes(); }

}  // namespace nodlab::cli
