// KdTree against brute force: the k nearest of every query by scanning all points, with the
// squared distance summed in the same order nanoflann sums it so that distances compare exactly.
#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>
#include <thread>
#include <vector>

#include "slam/kd_tree.h"

using nodlab::slam::KdTree;

namespace {

struct Neighbours {
  std::vector<int> indices;
  std::vector<double> squared_distances_m2;
};

double SquaredDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  double d = 0.0;
  for (int i = 0; i < 3; ++i) d += (a[i] - b[i]) * (a[i] - b[i]);
  return d;
}

// The k nearest by (distance, index), nearest first.
Neighbours BruteForce(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& q, int k) {
  std::vector<std::pair<double, int>> all(points.size());
  for (size_t i = 0; i < points.size(); ++i) all[i] = {SquaredDistance(q, points[i]), int(i)};
  const size_t n = std::min(all.size(), size_t(k));
  std::partial_sort(all.begin(), all.begin() + n, all.end());
  Neighbours out;
  for (size_t i = 0; i < n; ++i) {
    out.squared_distances_m2.push_back(all[i].first);
    out.indices.push_back(all[i].second);
  }
  return out;
}

Neighbours Query(const KdTree& tree, const Eigen::Vector3d& q, int k) {
  Neighbours out;
  const int count = tree.Nearest(q, k, &out.indices, &out.squared_distances_m2);
  REQUIRE(count == int(out.indices.size()));
  REQUIRE(count == int(out.squared_distances_m2.size()));
  return out;
}

std::vector<Eigen::Vector3d> RandomPoints(int n, double half_extent_m, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-half_extent_m, half_extent_m);
  std::vector<Eigen::Vector3d> points(n);
  for (Eigen::Vector3d& p : points) p = Eigen::Vector3d(u(*rng), u(*rng), u(*rng));
  return points;
}

// True when `got` is a k-nearest set even if exact ties were broken differently: the same
// distances as brute force, each one the true distance of its index, and no index twice.
bool ValidNearestSet(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& q,
                     const Neighbours& got, const Neighbours& expected) {
  if (got.squared_distances_m2 != expected.squared_distances_m2) return false;
  if (std::set<int>(got.indices.begin(), got.indices.end()).size() != got.indices.size()) {
    return false;
  }
  for (size_t i = 0; i < got.indices.size(); ++i) {
    const int j = got.indices[i];
    if (j < 0 || j >= int(points.size())) return false;
    if (SquaredDistance(q, points[j]) != got.squared_distances_m2[i]) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("an empty tree finds nothing", "[slam]") {
  const KdTree default_tree;
  const KdTree from_empty(std::vector<Eigen::Vector3d>{});
  for (const KdTree* tree : {&default_tree, &from_empty}) {
    CHECK(tree->size() == 0);
    CHECK(tree->points().empty());
    std::vector<int> indices{7};
    std::vector<double> d2{7.0};
    CHECK(tree->Nearest(Eigen::Vector3d::Zero(), 5, &indices, &d2) == 0);
    CHECK(indices.empty());
    CHECK(d2.empty());
  }
}

TEST_CASE("k nearest on a random cloud equal brute force for k of 1 5 and 10", "[slam]") {
  std::mt19937 rng(20240611);
  const std::vector<Eigen::Vector3d> points = RandomPoints(20000, 50.0, &rng);
  const KdTree tree(points);
  REQUIRE(tree.size() == points.size());
  REQUIRE(tree.points() == points);
  // Queries also outside the cloud, where the search has to climb far.
  const std::vector<Eigen::Vector3d> queries = RandomPoints(2000, 60.0, &rng);
  int mismatches = 0;
  for (const Eigen::Vector3d& q : queries) {
    const Neighbours ten = BruteForce(points, q, 10);
    for (int k : {1, 5, 10}) {
      Neighbours expected;
      expected.indices.assign(ten.indices.begin(), ten.indices.begin() + k);
      expected.squared_distances_m2.assign(ten.squared_distances_m2.begin(),
                                           ten.squared_distances_m2.begin() + k);
      const Neighbours got = Query(tree, q, k);
      // Random doubles have no exact ties, so the lists must match entry for entry.
      if (got.indices != expected.indices ||
          got.squared_distances_m2 != expected.squared_distances_m2) {
        ++mismatches;
      }
    }
  }
  CHECK(mismatches == 0);
}

TEST_CASE("exact ties on a grid with duplicates still give a nearest set", "[slam]") {
  std::vector<Eigen::Vector3d> points;
  for (int x = 0; x < 8; ++x) {
    for (int y = 0; y < 8; ++y) {
      for (int z = 0; z < 8; ++z) points.emplace_back(x, y, z);
    }
  }
  points.insert(points.end(), points.begin(), points.begin() + 100);  // exact duplicates
  const KdTree tree(points);
  int invalid = 0;
  for (double x = -0.5; x < 8.0; x += 0.5) {
    for (double y = -0.5; y < 8.0; y += 1.5) {
      for (double z = 0.0; z < 8.0; z += 2.5) {
        const Eigen::Vector3d q(x, y, z);
        for (int k : {1, 5, 10, 27}) {
          if (!ValidNearestSet(points, q, Query(tree, q, k), BruteForce(points, q, k))) {
            ++invalid;
          }
        }
      }
    }
  }
  CHECK(invalid == 0);
}

TEST_CASE("k beyond the size returns every point nearest first", "[slam]") {
  const std::vector<Eigen::Vector3d> points = {{3, 0, 0}, {1, 0, 0}, {0, 0, 5}, {0, 2, 0}};
  const KdTree tree(points);
  const Neighbours got = Query(tree, Eigen::Vector3d::Zero(), 100);
  CHECK(got.indices == std::vector<int>{1, 3, 0, 2});
  CHECK(got.squared_distances_m2 == std::vector<double>{1.0, 4.0, 9.0, 25.0});
  CHECK(Query(tree, Eigen::Vector3d::Zero(), 0).indices.empty());
  CHECK(Query(tree, Eigen::Vector3d::Zero(), -3).indices.empty());
}

TEST_CASE("concurrent const queries agree with serial ones", "[slam]") {
  std::mt19937 rng(7);
  const KdTree tree(RandomPoints(5000, 10.0, &rng));
  const std::vector<Eigen::Vector3d> queries = RandomPoints(4000, 12.0, &rng);
  std::vector<Neighbours> serial;
  for (const Eigen::Vector3d& q : queries) serial.push_back(Query(tree, q, 8));

  constexpr int kThreads = 4;
  std::vector<int> mismatches(kThreads, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      std::vector<int> indices;
      std::vector<double> d2;
      for (size_t i = t; i < queries.size(); i += kThreads / 2) {  // overlapping halves
        tree.Nearest(queries[i], 8, &indices, &d2);
        if (indices != serial[i].indices || d2 != serial[i].squared_distances_m2) {
          ++mismatches[t];
        }
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  CHECK(std::accumulate(mismatches.begin(), mismatches.end(), 0) == 0);
}

TEST_CASE("a moved tree keeps its points and answers and the source becomes empty", "[slam]") {
  const std::vector<Eigen::Vector3d> points = {{0, 0, 0}, {1, 1, 1}, {-2, 0, 0}};
  KdTree source(points);
  KdTree moved(std::move(source));
  CHECK(moved.points() == points);
  CHECK(Query(moved, Eigen::Vector3d(-1.5, 0, 0), 1).indices == std::vector<int>{2});
  CHECK(source.size() == 0);  // NOLINT(bugprone-use-after-move): the documented state
  KdTree assigned;
  assigned = std::move(moved);
  CHECK(Query(assigned, Eigen::Vector3d(0.9, 1, 1), 2).indices == std::vector<int>{1, 0});
}
