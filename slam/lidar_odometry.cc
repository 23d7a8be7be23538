#include "slam/lidar_odometry.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace nodlab::slam {
namespace {

double Fraction(double t, double t0, double t1) { return t1 > t0 ? (t - t0) / (t1 - t0) : 1.0; }

// The first search's candidates, and as many of the nearest must lie on an eq. (3) plane for it
// to be kept: no more, so that the check sees the same points whichever search found the plane.
constexpr int kFirstCandidates = 6;

}  // namespace

LidarOdometry::LidarOdometry(const OdometryConfig& config) : config_(config) {
  if (config.candidates < 3 || config.candidates > kMaxCandidates) {
    throw std::invalid_argument("OdometryConfig::candidates must be within 3.." +
                                std::to_string(kMaxCandidates));
  }
}

void LidarOdometry::SetReference(const ProjectedSweep& reference) {
  edge_tree_ = KdTree(reference.edges);
  plane_tree_ = KdTree(reference.planes);
  edge_lines_ = reference.edge_lines;
  plane_lines_ = reference.plane_lines;
  kept_edges_.Clear();
  kept_planes_.Clear();
}

// The reference points nearest q, nearest first, offered to pick: the nearest few first, and
// all `candidates` only when those do not settle it. A bounded search's k nearest are the first
// k of a larger one's, so the answer is the one a single search of all the candidates gives, at
// a fraction of its cost (most lookups are settled by their few nearest).
template <typename PickFn>
bool LidarOdometry::Search(const KdTree& tree, const Eigen::Vector3d& q, const PickFn& pick) const {
  const double max2 = config_.max_match_distance_m * config_.max_match_distance_m;
  int idx[kMaxCandidates];
  double d2[kMaxCandidates];
  for (const int k : {std::min(kFirstCandidates, config_.candidates), config_.candidates}) {
    const int n = tree.NearestWithin(q, k, max2, idx, d2);
    const Pick result = pick(idx, n);
    // Fewer than k within reach: a larger search would find no more.
    if (result != Pick::kMore || n < k) return result == Pick::kFound;
  }
  return false;
}

// Eq. (2)'s line for the edge point p, queried at q: its nearest reference edge j and the nearest
// edge l on a neighbouring scan line.
bool LidarOdometry::EdgeAt(const Eigen::Vector3d& q, const Eigen::Vector3d& p,
                           Correspondence* c) const {
  return Search(edge_tree_, q, [&](const int* idx, int n) {
    if (n < 2) return Pick::kMore;
    const int line_j = edge_lines_[idx[0]];
    for (int k = 1; k < n; ++k) {
      const int line = edge_lines_[idx[k]];
      if (line == line_j || std::abs(line - line_j) > config_.neighbour_lines) continue;
      *c = LineThrough(p, 0.0, edge_tree_.points()[idx[0]], edge_tree_.points()[idx[k]]);
      return Pick::kFound;
    }
    return Pick::kMore;
  });
}

// Eq. (3)'s plane: the nearest reference planar point j, the nearest l on j's scan line and the
// nearest m on a neighbouring one.
bool LidarOdometry::PlaneAt(const Eigen::Vector3d& q, const Eigen::Vector3d& p,
                            Correspondence* c) const {
  return Search(plane_tree_, q, [&](const int* idx, int n) {
    if (n < 3) return Pick::kMore;
    const int line_j = plane_lines_[idx[0]];
    int l = -1, m = -1;
    for (int k = 1; k < n && (l < 0 || m < 0); ++k) {
      const int line = plane_lines_[idx[k]];
      if (l < 0 && line == line_j) l = idx[k];
      if (m < 0 && line != line_j && std::abs(line - line_j) <= config_.neighbour_lines) m = idx[k];
    }
    if (l < 0 || m < 0) return Pick::kMore;
    const auto& pts = plane_tree_.points();
    const Eigen::Vector3d& j = pts[idx[0]];
    if ((j - pts[l]).cross(j - pts[m]).norm() < 1e-4) return Pick::kNone;  // collinear
    *c = PlaneThrough(p, 0.0, j, pts[l], pts[m]);
    const auto on_plane = [&](int i) {
      return std::abs((pts[i] - j).dot(c->axis)) <= config_.plane_max_offset_m;
    };
    for (int k = 0; k < std::min(n, kFirstCandidates); ++k) {
      if (!on_plane(idx[k])) return Pick::kNone;
    }
    // m alone off j's line does not hold the plane: where j's line runs along a floor by a wall,
    // the nearest points are that line's, all on any plane through it, and an m on the wall makes
    // one that stands across the corridor (the school ring's north leg: normals along its axis
    // from floor points by a door). A point of another line must lie on it too.
    for (int k = 1; k < n; ++k) {
      if (idx[k] != m && plane_lines_[idx[k]] != line_j && on_plane(idx[k])) return Pick::kFound;
    }
    return Pick::kMore;
  });
}

std::vector<Correspondence> LidarOdometry::Match(const SweepFeatures& current, double t0_s,
                                                 double t_s, const Vector6d& x,
                                                 OdometryReport* report) {
  std::vector<Correspondence> cs;
  const auto match = [&](const std::vector<FeaturePoint>& features, bool edge,
                         KeptCorrespondences* kept) {
    for (size_t i = 0; i < features.size(); ++i) {
      const FeaturePoint& f = features[i];
      const double s = Fraction(f.t_s, t0_s, t_s);
      const Eigen::Vector3d q = ApplyMotion(x, s, f.p_body);
      const Correspondence* found =
          kept->Get(i, f.t_s, q, config_.rematch_distance_m, [&](Correspondence* c) {
            return edge ? EdgeAt(q, f.p_body, c) : PlaneAt(q, f.p_body, c);
          });
      if (found == nullptr) continue;
      Correspondence c = *found;
      c.point = f.p_body;
      c.s = s;
      cs.push_back(c);
      ++(edge ? report->edge_matches : report->plane_matches);
    }
  };
  match(current.sharp, true, &kept_edges_);
  match(current.flat, false, &kept_planes_);
  return cs;
}

Vector6d LidarOdometry::Estimate(const SweepFeatures& current, double t0_s, double t_s,
                                 const Vector6d& x0, OdometryReport* report) {
  OdometryReport r;
  Vector6d x = x0;
  for (int round = 0; round < config_.rounds; ++round) {
    OdometryReport m;
    kept_edges_.StartMatching();
    kept_planes_.StartMatching();
    const std::vector<Correspondence> cs = Match(current, t0_s, t_s, x, &m);
    // The last round's correspondences again (KeptCorrespondences::changed()): its answer stands.
    if (round > 0 && !kept_edges_.changed() && !kept_planes_.changed()) break;
    r = m;
    if (cs.size() < 10) break;
    x = SolveLm(cs, x, config_.lm, &r.lm);
  }
  if (report) *report = r;
  return x;
}

SweepFeatures Deskew(const SweepFeatures& sweep, const ImuSweep& imu, DeskewFor user) {
  SweepFeatures out;
  if (user == DeskewFor::kOdometry) {
    out.sharp = sweep.sharp;
    out.flat = sweep.flat;
  } else {
    out.less_sharp = sweep.less_sharp;
    out.less_flat = sweep.less_flat;
  }
  if (!imu.active()) return out;
  for (auto* points : {&out.sharp, &out.less_sharp, &out.flat, &out.less_flat}) {
    for (FeaturePoint& f : *points) f.p_body = imu.DeviationAt(f.t_s) * f.p_body;
  }
  return out;
}

ProjectedSweep ProjectToEnd(const SweepFeatures& sweep, double t0_s, double t1_s,
                            const Vector6d& x) {
  const Pose3 end_inverse = MotionToPose(x).inverse();
  const auto project = [&](const FeaturePoint& f) {
    return end_inverse * ApplyMotion(x, Fraction(f.t_s, t0_s, t1_s), f.p_body);
  };
  ProjectedSweep out;
  for (const FeaturePoint& f : sweep.less_sharp) {
    out.edges.push_back(project(f));
    out.edge_lines.push_back(f.line);
  }
  for (const FeaturePoint& f : sweep.less_flat) {
    const double s = Fraction(f.t_s, t0_s, t1_s);
    const Eigen::Vector3d at_start = ApplyMotion(x, s, f.p_body);
    out.planes.push_back(end_inverse * at_start);
    out.plane_lines.push_back(f.line);
    out.plane_views.push_back((end_inverse.linear() * (s * x.tail<3>() - at_start)).normalized());
  }
  return out;
}

}  // namespace nodlab::slam
