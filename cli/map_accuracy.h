// How well a run's maps match the world's true geometry (sensors::SurfaceDistance over the same
// MuJoCo world):
// - map.pcd: each point's distance to the nearest true surface.
// - map.bt: OctoMap occupancy against the voxels a true surface passes through. Only voxels the
//   map knows (occupied or free) count; unknown space is neither right nor wrong. All counts are
//   of voxels at the map's resolution (a pruned leaf counts as the voxels it covers). A voxel is
//   "on a surface" when a true surface meets the closed voxel grown by 1 um against rounding
//   (exact for boxes, meshes and planes; tangent-plane approximation for curved shapes, see
//   SurfaceDistance::MeetsBox).
//   precision = occupied voxels on a surface / occupied voxels;
//   recall    = occupied voxels on a surface / known voxels on a surface.
//   Limits: a surface lying exactly on voxel faces (walls at multiples of the resolution, as in
//   the shipped worlds) meets the voxels on both sides, and the map can only fill one of them,
//   so recall counts the free-side layer as missed where the map knows it as free; buried faces
//   of overlapping geoms count as surfaces.
// OctoMap stays in the .cc.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sensors/surface_distance.h"
#include "sim/world_model.h"

namespace nodlab::cli {

struct PointErrorStats {
  uint64_t count = 0;
  double mean_m = 0.0;
  double p95_m = 0.0;  // nearest-rank 95th percentile
  double max_m = 0.0;
};

struct OccupancyScores {
  double resolution_m = 0.0;
  uint64_t occupied_voxels = 0;
  uint64_t occupied_on_surface = 0;
  uint64_t known_on_surface = 0;  // occupied or free
  double precision = 0.0;         // 0 when there is nothing to divide
  double recall = 0.0;
};

struct MapAccuracy {
  std::optional<PointErrorStats> map_error;  // nullopt: no map.pcd
  std::optional<OccupancyScores> octomap;    // nullopt: no map.bt
};

PointErrorStats ScorePoints(const sensors::SurfaceDistance& truth,
                            const std::vector<Eigen::Vector3d>& points_world);
// Throws std::runtime_error naming the file if it cannot be read.
OccupancyScores ScoreOctoMap(const sensors::SurfaceDistance& truth, const std::string& bt_path);

// Scores run_dir/map.pcd and run_dir/map.bt (each if present) against the world the run flew
// (scenario::LoadWorld of its scenario). Throws std::runtime_error naming the file on an
// unreadable map.
MapAccuracy ScoreRunMaps(const sim::WorldModel& world, const std::string& run_dir);

// `nodlab map-accuracy RUN_DIR` (hidden): scores the maps of a finished run against the world of
// its own scenario.yaml and prints the figures and the time scoring took. Returns the exit code.
int PrintMapAccuracy(const std::string& run_dir);

}  // namespace nodlab::cli
