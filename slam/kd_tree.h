// A static 3D k-d tree for the nearest-neighbour queries of LOAM's matching (the edge and planar
// correspondences of sec. V-B and VI). Built once per map snapshot, queried many times; nanoflann
// does the work behind a pimpl so that its template-heavy header stays out of every includer.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace nodlab::slam {

class KdTree {
 public:
  KdTree();  // holds no points; every query finds nothing
  // Takes the points by value so that a caller done with them can move them in. Throws
  // std::invalid_argument when there are more points than an int index can name.
  explicit KdTree(std::vector<Eigen::Vector3d> points);
  KdTree(KdTree&&) noexcept;  // leaves the source empty
  KdTree& operator=(KdTree&&) noexcept;
  ~KdTree();

  // Up to k nearest points to q, nearest first: indices into points() and squared distances
  // [m^2]. Returns the count found, which is below k only when the tree holds fewer points (and
  // 0 for k <= 0). Exact search; among points at exactly equal distance the order is
  // unspecified. Safe to call from several threads at once.
  int Nearest(const Eigen::Vector3d& q, int k, std::vector<int>* indices,
              std::vector<double>* squared_distances_m2) const;
  // The same into caller buffers of at least k entries, and only points within
  // sqrt(max_squared_m2) of q: a bounded search, cheaper where the answer would be rejected for
  // its distance anyway. Returns the count found.
  int NearestWithin(const Eigen::Vector3d& q, int k, double max_squared_m2, int* indices,
                    double* squared_distances_m2) const;
  // The largest k of a bounded search (its candidates are kept on the stack).
  static constexpr int kMaxBoundedK = 64;

  const std::vector<Eigen::Vector3d>& points() const;
  size_t size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;  // null when empty (also after a move), so moves never allocate
};

}  // namespace nodlab::slam
