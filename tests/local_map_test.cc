// LocalMap, the k-d trees mapping matches against, against brute force over the whole voxel
// map: whatever mix of base and recent trees the rebuild policy left, the bounded k nearest of a
// query must be the true ones.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <set>
#include <vector>

#include "slam/kd_tree.h"
#include "slam/lidar_mapping.h"
#include "slam/lidar_odometry.h"
#include "slam/local_map.h"
#include "slam/voxel_map.h"

using namespace nodlab::slam;

namespace {

double SquaredDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  double d = 0.0;
  for (int i = 0; i < 3; ++i) d += (a[i] - b[i]) * (a[i] - b[i]);
  return d;
}

// The squared distances of the k nearest within max_m, nearest first.
std::vector<double> BruteForce(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& q,
                               int k, double max_m) {
  std::vector<double> d2;
  for (const Eigen::Vector3d& p : points) {
    const double d = SquaredDistance(q, p);
    if (d < max_m * max_m) d2.push_back(d);
  }
  std::sort(d2.begin(), d2.end());
  if (static_cast<int>(d2.size()) > k) d2.resize(k);
  return d2;
}

struct Lexicographic {
  bool operator()(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  }
};

// A unit vector that varies with the point (toward a far-off spot).
Eigen::Vector3d ViewOf(const Eigen::Vector3d& p) {
  return (Eigen::Vector3d(0.3, -50.0, 20.0) - p).normalized();
}

std::vector<Eigen::Vector3d> RandomPoints(std::mt19937& rng, const Eigen::Vector3d& centre,
                                          double half_m, int n) {
  std::uniform_real_distribution<double> u(-half_m, half_m);
  std::vector<Eigen::Vector3d> out(n);
  for (auto& p : out) p = centre + Eigen::Vector3d(u(rng), u(rng), u(rng));
  return out;
}

}  // namespace

TEST_CASE("a bounded k-d tree search finds exactly the nearest within the bound", "[slam]") {
  std::mt19937 rng(3);
  const std::vector<Eigen::Vector3d> points = RandomPoints(rng, Eigen::Vector3d::Zero(), 5.0, 4000);
  const KdTree tree(points);
  for (const Eigen::Vector3d& q : RandomPoints(rng, Eigen::Vector3d::Zero(), 6.0, 300)) {
    for (double max_m : {0.2, 0.5, 1.0}) {
      int found[8];
      double d2[8];
      const int n = tree.NearestWithin(q, 8, max_m * max_m, found, d2);
      const std::vector<double> truth = BruteForce(points, q, 8, max_m);
      REQUIRE(n == static_cast<int>(truth.size()));
      for (int i = 0; i < n; ++i) {
        CHECK(d2[i] == truth[i]);
        CHECK(SquaredDistance(points[found[i]], q) == d2[i]);
      }
    }
  }
}

TEST_CASE("the local map answers as brute force over the map, sweep after sweep", "[slam]") {
  std::mt19937 rng(7);
  VoxelMap map({0.1, 10.0, 500.0});
  LocalMapConfig config;
  config.radius_m = 30.0;
  config.margin_m = 4.0;
  config.small_map_points = 500;
  // At 100 the recent tree holds every sweep between the moves' rebuilds, known views and
  // unknown ones together.
  config.regrow_fraction = GENERATE(0.1, 100.0);
  LocalMap local(config);
  std::set<Eigen::Vector3d, Lexicographic> unknown;  // points added without a view
  // A vehicle moving 1 m per sweep along x, each sweep adding points around it: the base tree is
  // rebuilt now and then (moved or grown), the recent tree every sweep.
  for (int sweep = 0; sweep < 25; ++sweep) {
    const Eigen::Vector3d at(sweep * 1.0, 0.0, 0.0);
    // Each point's view is a function of the point, so the view that comes back with a found
    // point tells whether it travelled with that point through both trees and their rebuilds.
    // Every fourth sweep, the first included, brings points of unknown view, which must come
    // back as zero wherever trees of known and unknown views meet.
    SeenPoints seen{RandomPoints(rng, at, 4.0, 600), {}};
    const bool viewed = sweep % 4 != 0;
    if (viewed) {
      for (const Eigen::Vector3d& p : seen.points) seen.views.push_back(ViewOf(p).cast<float>());
    }
    SeenPoints kept;
    map.Add(seen, &kept);
    if (!viewed) unknown.insert(kept.points.begin(), kept.points.end());
    local.Update(map, kept, at);
    const std::vector<Eigen::Vector3d> all = map.AllPoints();
    REQUIRE(local.size() == all.size());  // every cube is within 30 m here
    Eigen::Vector3d found[5], views[5];
    double d2[5];
    for (const Eigen::Vector3d& q : RandomPoints(rng, at, 4.0, 50)) {
      const int n = local.Nearest(q, 5, 0.5, found, d2, views);
      const std::vector<double> truth = BruteForce(all, q, 5, 0.5);
      REQUIRE(n == static_cast<int>(truth.size()));
      for (int i = 0; i < n; ++i) {
        CHECK(d2[i] == truth[i]);
        CHECK(SquaredDistance(found[i], q) == d2[i]);
        const bool known = unknown.count(found[i]) == 0;
        const Eigen::Vector3d view = known ? ViewOf(found[i]) : Eigen::Vector3d::Zero();
        CHECK((views[i] - view).norm() < 1e-5);  // float storage
      }
    }
  }
  // Moved 24 m with a 4 m margin: rebuilt every fifth sweep at least, and, when grown, far from
  // every sweep.
  CHECK(local.base_builds() >= (config.regrow_fraction < 1.0 ? 6 : 5));
  CHECK(local.base_builds() < (config.regrow_fraction < 1.0 ? 20 : 6));
}

TEST_CASE("the local map leaves out cubes far from the vehicle", "[slam]") {
  VoxelMap map({0.1, 10.0, 500.0});
  LocalMapConfig config;
  config.radius_m = 20.0;
  config.margin_m = 5.0;
  LocalMap local(config);
  SeenPoints kept;
  map.Add(SeenPoints{{{1.0, 1.0, 1.0}, {101.0, 1.0, 1.0}}, {}}, &kept);
  local.Update(map, kept, Eigen::Vector3d::Zero());
  Eigen::Vector3d found[1];
  double d2[1];
  CHECK(local.Nearest({100.0, 1.0, 1.0}, 1, 5.0, found, d2) == 0);
  CHECK(local.Nearest({1.5, 1.0, 1.0}, 1, 5.0, found, d2) == 1);
  // Once the vehicle is there, it is the other way round.
  local.Update(map, {}, {100.0, 0.0, 0.0});
  CHECK(local.Nearest({100.0, 1.0, 1.0}, 1, 5.0, found, d2) == 1);
  CHECK(local.Nearest({1.5, 1.0, 1.0}, 1, 5.0, found, d2) == 0);
}

TEST_CASE("neighbour counts beyond a bounded search's reach are refused, not clamped", "[slam]") {
  MappingConfig mapping;
  mapping.neighbours = KdTree::kMaxBoundedK + 1;
  CHECK_THROWS_AS(LidarMapping(mapping), std::invalid_argument);
  mapping.neighbours = 5;
  CHECK_NOTHROW(LidarMapping(mapping));
  mapping.start_stride = 0;  // would divide by zero when the starts pick their features
  CHECK_THROWS_AS(LidarMapping(mapping), std::invalid_argument);
  OdometryConfig odometry;
  odometry.candidates = KdTree::kMaxBoundedK + 1;
  CHECK_THROWS_AS(LidarOdometry(odometry), std::invalid_argument);
}
