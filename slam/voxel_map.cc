#include "slam/voxel_map.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "slam/config_rule.h"

namespace nodlab::slam {
namespace {

// 21 bits per axis. Configs are limited to 2^20 cells across the bound, so the cells of in-bound
// points (|index| <= 2^19 + 1) always fit after the bias.
constexpr int kKeyBits = 21;
constexpr int64_t kKeyBias = int64_t{1} << 20;
constexpr double kMaxCellsAcross = static_cast<double>(int64_t{1} << 20);

using Cell = std::array<int64_t, 3>;

void Require(bool ok, const std::string& field, const std::string& rule) {
  RequireField(ok, "VoxelMapConfig", field, rule);
}

void Validate(const VoxelMapConfig& c) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  Require(positive(c.voxel_m), "voxel_m", "positive and finite");
  Require(positive(c.cube_m), "cube_m", "positive and finite");
  Require(positive(c.bound_m), "bound_m", "positive and finite");
  Require(c.bound_m / c.voxel_m <= kMaxCellsAcross, "bound_m", "at most 2^20 voxel_m");
  Require(c.bound_m / c.cube_m <= kMaxCellsAcross, "bound_m", "at most 2^20 cube_m");
}

uint64_t Pack(const Cell& cell) {
  uint64_t key = 0;
  for (int64_t i : cell) key = (key << kKeyBits) | static_cast<uint64_t>(i + kKeyBias);
  return key;
}

Cell Unpack(uint64_t key) {
  constexpr uint64_t kMask = (uint64_t{1} << kKeyBits) - 1;
  Cell cell;
  for (int axis = 2; axis >= 0; --axis, key >>= kKeyBits) {
    cell[axis] = static_cast<int64_t>(key & kMask) - kKeyBias;
  }
  return cell;
}

bool InBound(const Eigen::Vector3d& p, double bound_m) {
  // Written so that NaN fails it.
  return (p.array().abs() <= 0.5 * bound_m).all();
}

// The single test both cube-selection paths use, so that they agree to the last bit.
bool CentreWithin(const Cell& cube, double cube_m, const Eigen::Vector3d& centre, double radius_m) {
  const Eigen::Vector3d cube_centre(cube[0] + 0.5, cube[1] + 0.5, cube[2] + 0.5);
  return (cube_centre * cube_m - centre).squaredNorm() <= radius_m * radius_m;
}

}  // namespace

void AppendViews(std::vector<Eigen::Vector3f>* views, size_t points_before,
                 const std::vector<Eigen::Vector3f>& added_views, size_t points_after) {
  if (added_views.empty() && views->empty()) return;
  views->resize(points_before, Eigen::Vector3f::Zero());
  views->insert(views->end(), added_views.begin(), added_views.end());
  views->resize(points_after, Eigen::Vector3f::Zero());
}

// Floor, not truncation: -0.05 belongs to cell -1, not cell 0.
uint64_t VoxelKey(const Eigen::Vector3d& p, double cell_m) {
  return Pack({static_cast<int64_t>(std::floor(p.x() / cell_m)),
               static_cast<int64_t>(std::floor(p.y() / cell_m)),
               static_cast<int64_t>(std::floor(p.z() / cell_m))});
}

size_t VoxelMap::KeyHash::operator()(Key key) const {
  // splitmix64's finaliser: std::hash<uint64_t> is the identity, and packed neighbouring keys
  // differ only in their low bits per axis, which clusters badly in prime-sized bucket tables.
  key = (key ^ (key >> 30)) * 0xbf58476d1ce4e5b9ULL;
  key = (key ^ (key >> 27)) * 0x94d049bb133111ebULL;
  return static_cast<size_t>(key ^ (key >> 31));
}

VoxelMap::VoxelMap(const VoxelMapConfig& config) : config_(config) { Validate(config_); }

int VoxelMap::Add(const SeenPoints& seen_world, SeenPoints* kept) {
  const std::vector<Eigen::Vector3d>& points = seen_world.points;
  const bool viewed = !seen_world.views.empty();
  if (viewed && seen_world.views.size() != points.size()) {
    throw std::invalid_argument("VoxelMap::Add: one view per point, or none");
  }
  int count = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d& p = points[i];
    if (!InBound(p, config_.bound_m)) continue;
    if (!voxels_.insert(VoxelKey(p, config_.voxel_m)).second) continue;
    Cube& cube = cubes_[VoxelKey(p, config_.cube_m)];
    // A cube holds views only once one of its points has one: the edge map's have none.
    const size_t before = cube.points.size();
    AppendViews(
        &cube.views, before,
        viewed ? std::vector<Eigen::Vector3f>{seen_world.views[i]} : std::vector<Eigen::Vector3f>{},
        before + 1);
    cube.points.push_back(p.cast<float>());
    // Read back from the map itself: with a local `Vector3f stored = p.cast<float>()`, GCC 12.2
    // at -O2 handed back p unrounded from `stored.cast<double>()` (local map test, brute force).
    if (kept) {
      kept->points.push_back(cube.points.back().cast<double>());
      if (viewed) kept->views.push_back(cube.views.back());
    }
    ++count;
  }
  return count;
}

int VoxelMap::Add(const std::vector<Eigen::Vector3d>& points_world,
                  std::vector<Eigen::Vector3d>* kept) {
  SeenPoints seen{points_world, {}};
  SeenPoints stored;
  const int count = Add(seen, kept ? &stored : nullptr);
  if (kept) kept->insert(kept->end(), stored.points.begin(), stored.points.end());
  return count;
}

std::vector<VoxelMap::Key> VoxelMap::CubesNear(const Eigen::Vector3d& centre_world,
                                               double radius_m) const {
  std::vector<Key> selected;
  if (!(radius_m >= 0.0) || !centre_world.allFinite()) return selected;
  // The cubes whose centre can be within reach, one wider per side against rounding, clipped to
  // the bound (which also keeps the casts in range); the exact test follows.
  const double cube_m = config_.cube_m;
  const double half_bound_m = 0.5 * config_.bound_m;
  Cell lo;
  Cell hi;
  double span = 1.0;
  for (int a = 0; a < 3; ++a) {
    const double from_m = std::clamp(centre_world[a] - radius_m, -half_bound_m, half_bound_m);
    const double to_m = std::clamp(centre_world[a] + radius_m, -half_bound_m, half_bound_m);
    lo[a] = static_cast<int64_t>(std::floor(from_m / cube_m)) - 1;
    hi[a] = static_cast<int64_t>(std::floor(to_m / cube_m)) + 1;
    span *= static_cast<double>(std::max<int64_t>(0, hi[a] - lo[a] + 1));
  }
  if (span > static_cast<double>(cubes_.size())) {
    // A reach wider than the map: scanning the occupied cubes is cheaper than the range.
    for (const auto& [key, cube] : cubes_) {
      if (CentreWithin(Unpack(key), cube_m, centre_world, radius_m)) selected.push_back(key);
    }
  } else {
    for (Cell c = lo; c[0] <= hi[0]; ++c[0]) {
      for (c[1] = lo[1]; c[1] <= hi[1]; ++c[1]) {
        for (c[2] = lo[2]; c[2] <= hi[2]; ++c[2]) {
          const Key key = Pack(c);
          if (cubes_.count(key) && CentreWithin(c, cube_m, centre_world, radius_m)) {
            selected.push_back(key);
          }
        }
      }
    }
  }
  std::sort(selected.begin(), selected.end());
  return selected;
}

SeenPoints VoxelMap::Gather(const std::vector<Key>& sorted_cubes) const {
  size_t count = 0;
  for (Key key : sorted_cubes) count += cubes_.at(key).points.size();
  SeenPoints seen;
  seen.points.reserve(count);
  for (Key key : sorted_cubes) {
    const Cube& cube = cubes_.at(key);
    const size_t before = seen.points.size();
    for (const Eigen::Vector3f& p : cube.points) seen.points.push_back(p.cast<double>());
    AppendViews(&seen.views, before, cube.views, seen.points.size());
  }
  return seen;
}

SeenPoints VoxelMap::PointsNear(const Eigen::Vector3d& centre_world, double radius_m) const {
  return Gather(CubesNear(centre_world, radius_m));
}

std::vector<Eigen::Vector3d> VoxelMap::AllPoints() const {
  std::vector<Key> keys;
  keys.reserve(cubes_.size());
  for (const auto& [key, cube] : cubes_) keys.push_back(key);
  std::sort(keys.begin(), keys.end());
  return Gather(keys).points;
}

}  // namespace nodlab::slam
