#include "slam/kd_tree.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>

#include <nanoflann.hpp>

namespace nodlab::slam {
namespace {

// Small leaves favour query time over build time, the right trade for a map queried for every
// feature point of a sweep.
constexpr size_t kLeafMaxSize = 10;

// nanoflann's dataset interface over the points; the index keeps a reference to it.
struct Cloud {
  std::vector<Eigen::Vector3d> points;

  size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(size_t i, size_t dim) const { return points[i][dim]; }
  // False: let nanoflann compute the bounding box itself.
  template <class BoundingBox>
  bool kdtree_get_bbox(BoundingBox& /*bbox*/) const {
    return false;
  }
};

using Index = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>,
                                                  Cloud, 3, uint32_t>;

}  // namespace

// Never moved or copied once built: the index refers to `cloud` by address.
struct KdTree::Impl {
  explicit Impl(std::vector<Eigen::Vector3d> points)
      : cloud{std::move(points)},
        index(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(kLeafMaxSize)) {}
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  Cloud cloud;
  Index index;
};

KdTree::KdTree() = default;

KdTree::KdTree(std::vector<Eigen::Vector3d> points) {
  // Indices are returned as int and held as uint32_t by the index.
  if (points.size() > static_cast<size_t>(std::numeric_limits<int>::max())) {
    throw std::invalid_argument("KdTree: more than INT_MAX points");
  }
  if (!points.empty()) impl_ = std::make_unique<Impl>(std::move(points));
}

KdTree::KdTree(KdTree&&) noexcept = default;
KdTree& KdTree::operator=(KdTree&&) noexcept = default;
KdTree::~KdTree() = default;

int KdTree::Nearest(const Eigen::Vector3d& q, int k, std::vector<int>* indices,
                    std::vector<double>* squared_distances_m2) const {
  indices->clear();
  squared_distances_m2->clear();
  if (k <= 0 || impl_ == nullptr) return 0;
  // Capped so that a large k costs no more than the tree's size; the buffers are per call, which
  // is what makes concurrent const queries safe.
  const size_t capacity = std::min(static_cast<size_t>(k), size());
  std::vector<uint32_t> found(capacity);
  squared_distances_m2->resize(capacity);
  nanoflann::KNNResultSet<double, uint32_t> result(capacity);
  result.init(found.data(), squared_distances_m2->data());
  impl_->index.findNeighbors(result, q.data(), nanoflann::SearchParams());
  const size_t count = result.size();
  squared_distances_m2->resize(count);
  indices->assign(found.begin(), found.begin() + count);
  return static_cast<int>(count);
}

int KdTree::NearestWithin(const Eigen::Vector3d& q, int k, double max_squared_m2, int* indices,
                          double* squared_distances_m2) const {
  if (k <= 0 || impl_ == nullptr) return 0;
  const size_t capacity = std::min(static_cast<size_t>(k), size());
  uint32_t found[kMaxBoundedK];
  if (capacity > static_cast<size_t>(kMaxBoundedK)) {
    throw std::invalid_argument("KdTree: bounded search with k > kMaxBoundedK");
  }
  nanoflann::KNNResultSet<double, uint32_t> result(capacity);
  result.init(found, squared_distances_m2);
  // The set's worst distance is its last slot: starting it at the bound prunes every branch
  // beyond it, and only points nearer than the bound are ever taken in.
  squared_distances_m2[capacity - 1] = max_squared_m2;
  impl_->index.findNeighbors(result, q.data(), nanoflann::SearchParams());
  const size_t count = result.size();
  for (size_t i = 0; i < count; ++i) indices[i] = static_cast<int>(found[i]);
  return static_cast<int>(count);
}

const std::vector<Eigen::Vector3d>& KdTree::points() const {
  // An empty tree has no Impl to hold its (no) points. Leaked on purpose: objects of static
  // storage duration must be trivially destructible (Google style).
  static const auto* const kNoPoints = new std::vector<Eigen::Vector3d>();
  return impl_ == nullptr ? *kNoPoints : impl_->cloud.points;
}

size_t KdTree::size() const { return impl_ == nullptr ? 0 : impl_->cloud.points.size(); }

}  // namespace nodlab::slam
