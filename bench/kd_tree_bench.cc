// The neighbour search the SLAM core uses (nanoflann, slam/kd_tree.h) against PCL's KdTreeFLANN,
// on what mapping asks of it: 100k map points, 10k queries, k = 5. Prints build and query times
// (thread CPU, median of 5) and whether both found the same neighbours. The faster is kept.
#include <algorithm>
#include <cstdio>
#include <random>
#include <vector>

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include "cli/cpu_time.h"
#include "slam/kd_tree.h"

namespace {

using nodlab::cli::ThreadCpuSeconds;

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main() {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-50.0, 50.0);
  std::vector<Eigen::Vector3d> points(100000), queries(10000);
  for (auto& p : points) p = Eigen::Vector3d(u(rng), u(rng), u(rng));
  for (auto& q : queries) q = Eigen::Vector3d(u(rng), u(rng), u(rng));
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : points) cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));

  std::vector<double> nano_build, nano_query, pcl_build, pcl_query;
  long differing = 0;
  for (int run = 0; run < 5; ++run) {
    double t0 = ThreadCpuSeconds();
    const nodlab::slam::KdTree tree(points);
    nano_build.push_back(ThreadCpuSeconds() - t0);
    std::vector<std::vector<int>> found(queries.size());
    std::vector<double> d2;
    t0 = ThreadCpuSeconds();
    for (size_t i = 0; i < queries.size(); ++i) tree.Nearest(queries[i], 5, &found[i], &d2);
    nano_query.push_back(ThreadCpuSeconds() - t0);

    t0 = ThreadCpuSeconds();
    pcl::KdTreeFLANN<pcl::PointXYZ> flann;
    flann.setInputCloud(cloud);
    pcl_build.push_back(ThreadCpuSeconds() - t0);
    std::vector<int> idx(5);
    std::vector<float> dist(5);
    t0 = ThreadCpuSeconds();
    for (size_t i = 0; i < queries.size(); ++i) {
      const Eigen::Vector3d& q = queries[i];
      flann.nearestKSearch(pcl::PointXYZ(q.x(), q.y(), q.z()), 5, idx, dist);
      if (run == 0 && idx != found[i]) ++differing;
    }
    pcl_query.push_back(ThreadCpuSeconds() - t0);
  }
  std::printf("{\"points\": 100000, \"queries\": 10000, \"k\": 5,\n");
  std::printf(" \"nanoflann_build_ms\": %.2f, \"nanoflann_query_ms\": %.2f,\n",
              1e3 * Median(nano_build), 1e3 * Median(nano_query));
  std::printf(" \"pcl_flann_build_ms\": %.2f, \"pcl_flann_query_ms\": %.2f,\n",
              1e3 * Median(pcl_build), 1e3 * Median(pcl_query));
  std::printf(" \"queries_with_different_neighbours\": %ld}\n", differing);
  return 0;
}
