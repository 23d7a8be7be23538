// VoxelMap against brute force: a std::map from voxel key to the first point that fell in it,
// and cube selection by scanning every kept point rather than enumerating cubes.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <random>
#include <stdexcept>
#include <vector>

#include "slam/voxel_map.h"

using nodlab::slam::SeenPoints;
using nodlab::slam::VoxelMap;
using nodlab::slam::VoxelMapConfig;

namespace {

using Cell = std::array<long, 3>;

Cell CellOf(const Eigen::Vector3d& p, double cell_m) {
  return {long(std::floor(p.x() / cell_m)), long(std::floor(p.y() / cell_m)),
          long(std::floor(p.z() / cell_m))};
}

// What the map stores of a point. Through volatile floats because GCC 12.2's -O2 SLP vectorizer
// folds a double -> float -> double round trip of two lanes into nothing (a miscompile, gone with
// -fno-tree-slp-vectorize), which would make the expectation skip the rounding.
Eigen::Vector3d Stored(const Eigen::Vector3d& p) {
  volatile float stored[3] = {float(p.x()), float(p.y()), float(p.z())};
  return {stored[0], stored[1], stored[2]};
}

struct Kept {
  Eigen::Vector3d p;
  int order;  // insertion order among kept points
};

// The first in-bound point of every voxel, by voxel key.
std::map<Cell, Kept> FirstPerVoxel(const std::vector<Eigen::Vector3d>& points,
                                   const VoxelMapConfig& c) {
  std::map<Cell, Kept> first;
  for (const Eigen::Vector3d& p : points) {
    if ((p.array().abs() > 0.5 * c.bound_m).any()) continue;
    first.emplace(CellOf(p, c.voxel_m), Kept{p, int(first.size())});
  }
  return first;
}

// The kept points of the cubes whose centre is within radius_m of centre, ordered by cube key and
// then insertion order.
std::vector<Eigen::Vector3d> ExpectedNear(const std::map<Cell, Kept>& kept, const VoxelMapConfig& c,
                                          const Eigen::Vector3d& centre, double radius_m) {
  std::map<std::pair<Cell, int>, Eigen::Vector3d> selected;
  for (const auto& [voxel, k] : kept) {
    const Cell cube = CellOf(k.p, c.cube_m);
    const Eigen::Vector3d cube_centre(cube[0] + 0.5, cube[1] + 0.5, cube[2] + 0.5);
    if ((cube_centre * c.cube_m - centre).squaredNorm() > radius_m * radius_m) continue;
    selected.emplace(std::make_pair(cube, k.order), Stored(k.p));
  }
  std::vector<Eigen::Vector3d> out;
  for (const auto& [key, p] : selected) out.push_back(p);
  return out;
}

// Where two point lists first differ, or -1: keeps a failure's report short.
long FirstDifference(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    if (a[i] != b[i]) return long(i);
  }
  return a.size() == b.size() ? -1 : long(std::min(a.size(), b.size()));
}

std::vector<Eigen::Vector3d> RandomPoints(int n, double half_extent_m, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-half_extent_m, half_extent_m);
  std::vector<Eigen::Vector3d> points(n);
  for (Eigen::Vector3d& p : points) p = Eigen::Vector3d(u(rng), u(rng), u(rng));
  return points;
}

}  // namespace

TEST_CASE("the voxel filter keeps the first point of every voxel and no other", "[slam]") {
  VoxelMapConfig config;
  config.voxel_m = 0.1;
  config.cube_m = 0.5;
  // 8000 voxels for 30000 points: most voxels are hit several times.
  const std::vector<Eigen::Vector3d> points = RandomPoints(30000, 1.0, 11);
  const std::map<Cell, Kept> first = FirstPerVoxel(points, config);

  VoxelMap map(config);
  // In three calls, so that "first" also has to hold across calls.
  const auto third = points.begin() + points.size() / 3;
  const auto two_thirds = points.begin() + 2 * points.size() / 3;
  int added = map.Add({points.begin(), third});
  added += map.Add({third, two_thirds});
  added += map.Add({two_thirds, points.end()});
  CHECK(added == int(first.size()));
  CHECK(map.size() == first.size());

  std::map<Cell, Eigen::Vector3d> got;
  for (const Eigen::Vector3d& p : map.AllPoints()) got.emplace(CellOf(p, config.voxel_m), p);
  REQUIRE(got.size() == first.size());  // one point per voxel
  int wrong = 0;
  for (const auto& [voxel, k] : first)
    wrong += got.count(voxel) && got.at(voxel) == Stored(k.p) ? 0 : 1;
  CHECK(wrong == 0);
  CHECK(map.Add(points) == 0);  // every voxel is taken now
}

TEST_CASE("negative coordinates fall in floor voxels and floor cubes", "[slam]") {
  VoxelMapConfig config;
  config.voxel_m = 0.1;
  config.cube_m = 10.0;
  VoxelMap map(config);
  // Truncation would put the first two in voxel 0 together.
  CHECK(map.Add({{-0.05, 0.01, 0.01}, {0.05, 0.01, 0.01}}) == 2);
  CHECK(map.Add({{-0.09, 0.02, 0.02}}) == 0);  // voxel (-1, 0, 0), taken
  CHECK(map.Add({{-0.11, 0.02, 0.02}}) == 1);  // voxel (-2, 0, 0)
  CHECK(map.cube_count() == 2);                // cubes (-1, 0, 0) and (0, 0, 0)
  const std::vector<Eigen::Vector3d> negative_cube = map.PointsNear({-5, 5, 5}, 0.0).points;
  REQUIRE(negative_cube.size() == 2);
  CHECK(negative_cube[0] == Stored({-0.05, 0.01, 0.01}));
  CHECK(negative_cube[1] == Stored({-0.11, 0.02, 0.02}));
  CHECK(map.PointsNear({5, 5, 5}, 0.0).points ==
        std::vector<Eigen::Vector3d>{Stored({0.05, 0.01, 0.01})});
}

TEST_CASE("points outside the bound and non-finite points are dropped", "[slam]") {
  VoxelMapConfig config;
  config.bound_m = 100.0;
  VoxelMap map(config);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(map.Add({{49.9, 0, 0},
                 {-50, -50, 50},
                 {50.1, 0, 0},
                 {0, 0, -60},
                 {0, -1e9, 0},
                 {nan, 0, 0},
                 {0, inf, 0}}) == 2);
  CHECK(map.AllPoints() ==
        std::vector<Eigen::Vector3d>{Stored({-50, -50, 50}), Stored({49.9, 0, 0})});
}

TEST_CASE("PointsNear returns exactly the points of the selected cubes in order", "[slam]") {
  VoxelMapConfig config;
  config.voxel_m = 0.5;
  config.cube_m = 10.0;
  config.bound_m = 100.0;
  // Beyond the bound too, so that dropped points must not come back.
  const std::vector<Eigen::Vector3d> points = RandomPoints(40000, 60.0, 5);
  const std::map<Cell, Kept> kept = FirstPerVoxel(points, config);
  VoxelMap map(config);
  map.Add(points);
  REQUIRE(map.size() == kept.size());
  std::map<Cell, int> cubes;
  for (const auto& [voxel, k] : kept) ++cubes[CellOf(k.p, config.cube_m)];
  CHECK(map.cube_count() == cubes.size());

  const std::vector<std::pair<Eigen::Vector3d, double>> probes = {
      {{0, 0, 0}, 10.0},      {{-5, -5, -5}, 0.0},    {{-5, -5, -5}, 10.0},
      {{3.3, -17, 42}, 14.2}, {{-49, 49, 0}, 25.0},   {{80, 0, 0}, 31.0},
      {{0, 0, 0}, 1e4},       {{200, 200, 200}, 5.0}, {{0, 0, 0}, -1.0}};
  for (const auto& [centre, radius_m] : probes) {
    INFO("centre " << centre.transpose() << " radius " << radius_m);
    const std::vector<Eigen::Vector3d> expected = ExpectedNear(kept, config, centre, radius_m);
    const std::vector<Eigen::Vector3d> got = map.PointsNear(centre, radius_m).points;
    CHECK(got.size() == expected.size());
    const long at = FirstDifference(got, expected);
    if (at >= 0 && at < long(std::min(got.size(), expected.size()))) {
      UNSCOPED_INFO(std::setprecision(17)
                    << "got " << got[at].transpose() << " expected " << expected[at].transpose());
    }
    CHECK(at == -1);
  }
  CHECK(map.PointsNear({0, 0, 0}, 1e4).points.size() == map.size());
  CHECK(map.PointsNear({-5, -5, -5}, 0.0).points.size() == size_t(cubes.at({-1, -1, -1})));
}

TEST_CASE("two maps fed the same points give identical AllPoints", "[slam]") {
  VoxelMapConfig config;
  config.voxel_m = 0.2;
  config.cube_m = 3.0;
  const std::vector<Eigen::Vector3d> points = RandomPoints(50000, 20.0, 3);
  VoxelMap one_batch(config);
  VoxelMap many_batches(config);
  one_batch.Add(points);
  // Different batches make the hash tables grow differently; the output must not notice.
  for (size_t i = 0; i < points.size(); i += 997) {
    many_batches.Add({points.begin() + i, points.begin() + std::min(points.size(), i + 997)});
  }
  const std::vector<Eigen::Vector3d> all = one_batch.AllPoints();
  CHECK(all.size() == one_batch.size());
  CHECK(all == many_batches.AllPoints());
  CHECK(all == VoxelMap(one_batch).AllPoints());
}

TEST_CASE("bad configs are rejected naming the field", "[slam]") {
  const auto with = [](double voxel_m, double cube_m, double bound_m) {
    VoxelMapConfig c;
    c.voxel_m = voxel_m;
    c.cube_m = cube_m;
    c.bound_m = bound_m;
    return c;
  };
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(VoxelMap(with(0.0, 10, 500)), Contains("voxel_m"));
  CHECK_THROWS_WITH(VoxelMap(with(0.1, std::nan(""), 500)), Contains("cube_m"));
  CHECK_THROWS_WITH(VoxelMap(with(0.1, 10, -1)), Contains("bound_m"));
  CHECK_THROWS_WITH(VoxelMap(with(1e-4, 10, 500)), Contains("bound_m"));
  CHECK_NOTHROW(VoxelMap(with(0.05, 10, 500)));
}

TEST_CASE("each kept point keeps its own view, and points of unknown view have none", "[slam]") {
  VoxelMap map(VoxelMapConfig{});
  const Eigen::Vector3f up(0, 0, 1), east(1, 0, 0);
  SeenPoints kept;
  // The second point falls in the first one's voxel: dropped, and its view with it.
  CHECK(map.Add(SeenPoints{{{0.01, 0.01, 0.01}, {0.02, 0.02, 0.02}, {0.51, 0.01, 0.01}},
                           {up, east, east}},
                &kept) == 2);
  REQUIRE(kept.views.size() == 2);
  CHECK(kept.views[0] == up);
  CHECK(kept.views[1] == east);
  CHECK(map.Add({{0.91, 0.01, 0.01}}) == 1);
  const SeenPoints near = map.PointsNear({0, 0, 0}, 10.0);
  REQUIRE(near.points.size() == 3);
  CHECK(near.views == std::vector<Eigen::Vector3f>{up, east, Eigen::Vector3f::Zero()});
  CHECK_THROWS_AS(map.Add(SeenPoints{{{2.0, 0.0, 0.0}}, {up, up}}), std::invalid_argument);
}

TEST_CASE("a map whose points have no views returns none, and views line up once some do",
          "[slam]") {
  VoxelMap map(VoxelMapConfig{});
  const Eigen::Vector3f up(0, 0, 1);
  // Two cubes (10 m) of unknown views, as the edge map's.
  SeenPoints kept;
  CHECK(map.Add(SeenPoints{{{1.0, 1.0, 1.0}, {21.0, 1.0, 1.0}}, {}}, &kept) == 2);
  CHECK(kept.points.size() == 2);
  CHECK(kept.views.empty());
  CHECK(map.PointsNear({0, 0, 0}, 50.0).views.empty());
  // A viewed point joins the first cube after its unknown one, then an unknown one after it.
  CHECK(map.Add(SeenPoints{{{2.0, 1.0, 1.0}}, {up}}) == 1);
  CHECK(map.Add({{3.0, 1.0, 1.0}}) == 1);
  const SeenPoints near = map.PointsNear({0, 0, 0}, 50.0);
  REQUIRE(near.points.size() == 4);
  CHECK(near.points[1] == Eigen::Vector3d(2.0, 1.0, 1.0));
  const Eigen::Vector3f zero = Eigen::Vector3f::Zero();
  CHECK(near.views == std::vector<Eigen::Vector3f>{zero, up, zero, zero});
  CHECK(map.PointsNear({25, 5, 5}, 1.0).views.empty());
}
