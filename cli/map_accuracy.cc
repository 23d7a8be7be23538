#include "cli/map_accuracy.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <octomap/OcTree.h>

#include "cli/prepared_run.h"
#include "cli/quiet_stderr.h"
#include "io/point_cloud_file.h"
#include "scenarios/scenario.h"
#include "sim/sim_error.h"

namespace nodlab::cli {
namespace {

namespace fs = std::filesystem;

double Ratio(uint64_t a, uint64_t b) { return b > 0 ? static_cast<double>(a) / b : 0.0; }

// Voxels are closed boxes grown by this, so that a surface lying on a voxel face (a wall at a
// multiple of the resolution) meets the voxels on both sides whatever the rounding of its
// coordinates (a wall face at -2.6 + 0.4 is not -2.15 - 0.05 in double).
constexpr double kFaceToleranceM = 1e-6;

// The voxels of `levels` subdivisions of the box (centre, half) that a surface meets: a box no
// surface meets has none, so free space is skipped whole.
uint64_t SurfaceVoxels(const sensors::SurfaceDistance& truth, const Eigen::Vector3d& centre,
                       double half_m, unsigned levels) {
  if (!truth.MeetsBox(centre, half_m + kFaceToleranceM)) return 0;
  if (levels == 0) return 1;
  uint64_t n = 0;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d offset((i & 1 ? 0.5 : -0.5) * half_m, (i & 2 ? 0.5 : -0.5) * half_m,
                                 (i & 4 ? 0.5 : -0.5) * half_m);
    n += SurfaceVoxels(truth, centre + offset, 0.5 * half_m, levels - 1);
  }
  return n;
}

// The scenario's world, its error naming the world file.
sim::WorldModel LoadScenarioWorld(const scenario::Scenario& scenario) {
  try {
    return scenario::LoadWorld(scenario);
  } catch (const sim::SimError& e) {
    throw std::runtime_error(scenario.world + ": " + e.what());
  }
}

}  // namespace

PointErrorStats ScorePoints(const sensors::SurfaceDistance& truth,
                            const std::vector<Eigen::Vector3d>& points_world) {
  PointErrorStats s;
  if (points_world.empty()) return s;
  std::vector<double> d;
  d.reserve(points_world.size());
  for (const Eigen::Vector3d& p : points_world) d.push_back(truth.Distance(p));
  s.count = d.size();
  double sum = 0.0;
  for (double v : d) sum += v;
  s.mean_m = sum / d.size();
  s.max_m = *std::max_element(d.begin(), d.end());
  const size_t rank = static_cast<size_t>(std::ceil(0.95 * d.size())) - 1;
  std::nth_element(d.begin(), d.begin() + rank, d.end());
  s.p95_m = d[rank];
  return s;
}

OccupancyScores ScoreOctoMap(const sensors::SurfaceDistance& truth, const std::string& bt_path) {
  octomap::OcTree tree(0.1);
  const bool ok = [&] {
    const QuietStderr quiet;  // OctoMap's progress messages
    return tree.readBinary(bt_path);
  }();
  if (!ok) throw std::runtime_error(bt_path + ": cannot read the OctoMap");
  OccupancyScores s;
  s.resolution_m = tree.getResolution();
  const unsigned depth = tree.getTreeDepth();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const unsigned levels = depth - it.getDepth();
    const octomap::OcTreeKey key = it.getKey();
    const Eigen::Vector3d centre(tree.keyToCoord(key[0], it.getDepth()),
                                 tree.keyToCoord(key[1], it.getDepth()),
                                 tree.keyToCoord(key[2], it.getDepth()));
    const uint64_t on_surface = SurfaceVoxels(truth, centre, 0.5 * it.getSize(), levels);
    s.known_on_surface += on_surface;
    if (tree.isNodeOccupied(*it)) {
      s.occupied_voxels += uint64_t{1} << (3 * levels);
      s.occupied_on_surface += on_surface;
    }
  }
  s.precision = Ratio(s.occupied_on_surface, s.occupied_voxels);
  s.recall = Ratio(s.occupied_on_surface, s.known_on_surface);
  return s;
}

MapAccuracy ScoreRunMaps(const sim::WorldModel& world, const std::string& run_dir) {
  const fs::path dir(run_dir);
  const bool has_pcd = fs::exists(dir / "map.pcd");
  const bool has_bt = fs::exists(dir / "map.bt");
  MapAccuracy scores;
  if (!has_pcd && !has_bt) return scores;
  const sensors::SurfaceDistance truth(world.model());
  if (has_pcd) scores.map_error = ScorePoints(truth, io::ReadPcd((dir / "map.pcd").string()));
  if (has_bt) scores.octomap = ScoreOctoMap(truth, (dir / "map.bt").string());
  return scores;
}

int PrintMapAccuracy(const std::string& run_dir) {
  const std::string path = (fs::path(run_dir) / "scenario.yaml").string();
  scenario::Scenario s;
  try {
    s = scenario::LoadScenario(path, {});
  } catch (const scenario::ConfigError& e) {
    throw InputError(e.what());
  }
  const auto start = std::chrono::steady_clock::now();
  MapAccuracy scores;
  try {
    scores = ScoreRunMaps(LoadScenarioWorld(s), run_dir);
  } catch (const std::runtime_error& e) {
    throw InputError(e.what());  // an unreadable map or world is bad input here
  }
  // ScoreRunMaps scores the maps there are; none at all is bad input here.
  if (!scores.map_error && !scores.octomap) {
    throw InputError(run_dir + ": no map.pcd or map.bt to score");
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (const auto& e = scores.map_error) {
    std::printf(
        "map.pcd: %llu points from the true surfaces: mean %.4f m, p95 %.4f m, max %.4f m\n",
        static_cast<unsigned long long>(e->count), e->mean_m, e->p95_m, e->max_m);
  }
  if (const auto& o = scores.octomap) {
    std::printf(
        "map.bt (%.3f m): precision %.4f (%llu of %llu occupied voxels on a surface), recall "
        "%.4f (of %llu known surface voxels)\n",
        o->resolution_m, o->precision, static_cast<unsigned long long>(o->occupied_on_surface),
        static_cast<unsigned long long>(o->occupied_voxels), o->recall,
        static_cast<unsigned long long>(o->known_on_surface));
  }
  std::printf("scored in %.2f s\n", wall_s);
  return kExitOk;
}

}  // namespace nodlab::cli
