// The map's answer for one feature: its nearest map neighbours, their eigen-analysis, and the
// line or plane they give (LidarMapping's look-ups, kept apart from the registration).
#include "slam/lidar_mapping.h"

#include <cmath>
#include <optional>

#include <Eigen/Eigenvalues>

namespace nodlab::slam {

// The covariance of the neighbours: its eigen-analysis tells a line from a plane.
void LidarMapping::Analyse(Nearby* n) {
  n->centroid.setZero();
  for (int i = 0; i < n->count; ++i) n->centroid += n->points[i];
  n->centroid /= n->count;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int i = 0; i < n->count; ++i) {
    const Eigen::Vector3d d = n->points[i] - n->centroid;
    cov += d * d.transpose();
  }
  // The closed-form 3 x 3 solver: a fraction of the iterative one's cost. It loses accuracy only
  // for nearly equal eigenvalues, and the ones used here are told apart from the others (a
  // plane's smallest, a line's largest); the seeds and gates moved no more than other rounding
  // changes move them.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(cov / n->count);
  n->eigenvalues = eig.eigenvalues();
  n->eigenvectors = eig.eigenvectors();
}

// The point's k nearest map neighbours within the distance bound, analysed, if there are at
// least min_count of them.
std::optional<LidarMapping::Nearby> LidarMapping::NeighboursOf(const LocalMap& map,
                                                               const Eigen::Vector3d& p, int k,
                                                               int min_count) const {
  Nearby n;
  const double max = config_.max_neighbour_distance_m;
  n.count = map.Nearest(p, k, max, n.points.data(), n.squared_m2.data(), n.views.data());
  if (n.count < min_count) {
    return std::nullopt;
  }
  Analyse(&n);
  return n;
}

// A line through the point's map neighbours, if they form one; c gets anchor and axis (world).
bool LidarMapping::LineAt(const LocalMap& map, const Eigen::Vector3d& p, Correspondence* c) const {
  const int k = config_.neighbours;
  const std::optional<Nearby> h = NeighboursOf(map, p, k, k);
  if (!h || h->eigenvalues[2] < config_.edge_eigen_ratio * h->eigenvalues[1]) return false;
  c->kind = Correspondence::Kind::kLine;
  c->anchor = h->centroid;
  c->axis = h->eigenvectors.col(2);
  if (config_.line_split_spread_m > 0.0 &&
      h->eigenvalues[1] > config_.line_split_spread_m * config_.line_split_spread_m) {
    TakeSideLine(*h, p, c);
  }
  return true;
}

// The line through the neighbours on p's side of their common one, across its widest spread
// (where two parallel edges lie apart): through their centroid, and along their own axis when
// there are three or more (the common axis leans toward the other edge). Unchanged when fewer
// than two are on that side.
void LidarMapping::TakeSideLine(const Nearby& n, const Eigen::Vector3d& p, Correspondence* c) {
  const Eigen::Vector3d across = n.eigenvectors.col(1);
  const bool p_side = (p - n.centroid).dot(across) > 0.0;
  Nearby side;
  for (int i = 0; i < n.count; ++i) {
    if (((n.points[i] - n.centroid).dot(across) > 0.0) == p_side)
      side.points[side.count++] = n.points[i];
  }
  if (side.count < 2) return;
  Analyse(&side);
  c->anchor = side.centroid;
  if (side.count >= 3) c->axis = side.eigenvectors.col(2);
}

bool LidarMapping::OnOneLine(const Nearby& n) const {
  return n.eigenvalues[1] < config_.plane_line_ratio * n.eigenvalues[2];
}

// Whether most of the neighbours seen from a known side of their plane saw the other face than
// view (a unit vector, or zero) does. Views within face_min_cos of running along the plane are of
// no known side: there a slightly tilted fit turns one side into the other.
bool LidarMapping::OtherFace(const Nearby& h, const Eigen::Vector3d& view) const {
  if (!config_.plane_faces) return false;
  const Eigen::Vector3d normal = h.eigenvectors.col(0);
  const double seen = normal.dot(view);
  if (std::abs(seen) <= config_.face_min_cos) return false;
  int same = 0, other = 0;
  for (int i = 0; i < h.count; ++i) {
    const double cos = normal.dot(h.views[i]);
    if (std::abs(cos) <= config_.face_min_cos) continue;
    ++((cos > 0.0) == (seen > 0.0) ? same : other);
  }
  return other > same;
}

// Whether every neighbour seen from a known view saw the plane within plane_line_min_view_cos of
// running along it. Unknown views (zero) say nothing; with none known the plane is kept.
bool LidarMapping::SeenEdgeOn(const Nearby& h) const {
  if (config_.plane_line_min_view_cos <= 0.0) return false;
  const Eigen::Vector3d normal = h.eigenvectors.col(0);
  bool any_view = false;
  for (int i = 0; i < h.count; ++i) {
    if (h.views[i].isZero()) continue;
    if (std::abs(normal.dot(h.views[i])) >= config_.plane_line_min_view_cos) return false;
    any_view = true;
  }
  return any_view;
}

bool LidarMapping::PlaneAt(const LocalMap& map, const Eigen::Vector3d& p,
                           const Eigen::Vector3d& view, Correspondence* c) const {
  const int k = config_.neighbours;
  std::optional<Nearby> h = NeighboursOf(map, p, k, k);
  if (!h) return false;
  // Five points on one scan line fix the plane's normal only up to a turn about the line. When
  // more neighbours reach the scan lines beside it, the plane is theirs; a true single line (a
  // narrow strip of surface) keeps its five-point plane near the line, unless it was fitted
  // edge-on to every view: refused outright, such planes cost the long corridor.
  if (OnOneLine(*h)) {
    std::optional<Nearby> wide = NeighboursOf(map, p, config_.plane_wide_neighbours, k + 1);
    if (wide && !OnOneLine(*wide)) {
      h = wide;
    } else {
      const Eigen::Vector3d offset = p - h->centroid;
      const Eigen::Vector3d along = h->eigenvectors.col(2);
      if ((offset - offset.dot(along) * along).norm() > config_.plane_line_reach_m) return false;
      if (SeenEdgeOn(*h)) return false;
    }
  }
  if (OtherFace(*h, view)) return false;
  const Eigen::Vector3d normal = h->eigenvectors.col(0);
  for (int i = 0; i < h->count; ++i) {
    if (std::abs((h->points[i] - h->centroid).dot(normal)) > config_.plane_max_offset_m) {
      return false;
    }
  }
  c->kind = Correspondence::Kind::kPlane;
  c->anchor = h->centroid;
  c->axis = normal;
  return true;
}

}  // namespace nodlab::slam
