#include "slam/lidar_mapping.h"

#include <Eigen/Eigenvalues>

namespace nodlab::slam {
namespace {

struct Neighbourhood {
  Eigen::Vector3d centroid;
  Eigen::Vector3d eigenvalues;   // ascending
  Eigen::Matrix3d eigenvectors;  // columns, matching
};

Neighbourhood Analyse(const KdTree& tree, const std::vector<int>& idx, int n) {
  Neighbourhood h;
  h.centroid.setZero();
  for (int k = 0; k < n; ++k) h.centroid += tree.points()[idx[k]];
  h.centroid /= n;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d d = tree.points()[idx[k]] - h.centroid;
    cov += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov / n);
  h.eigenvalues = eig.eigenvalues();
  h.eigenvectors = eig.eigenvectors();
  return h;
}

}  // namespace

LidarMapping::LidarMapping(const MappingConfig& config)
    : config_(config), edge_map_(config.edge_map), plane_map_(config.plane_map) {}

std::vector<Correspondence> LidarMapping::Match(const ProjectedSweep& sweep,
                                                const Pose3& T_world_body, const KdTree& edges,
                                                const KdTree& planes,
                                                MappingReport* report) const {
  std::vector<Correspondence> cs;
  std::vector<int> idx;
  std::vector<double> d2;
  const double max2 = config_.max_neighbour_distance_m * config_.max_neighbour_distance_m;
  const int k = config_.neighbours;
  for (const Eigen::Vector3d& p_body : sweep.edges) {
    const Eigen::Vector3d p = T_world_body * p_body;
    if (edges.Nearest(p, k, &idx, &d2) < k || d2[k - 1] > max2) continue;
    const Neighbourhood h = Analyse(edges, idx, k);
    if (h.eigenvalues[2] < config_.edge_eigen_ratio * h.eigenvalues[1]) continue;
    Correspondence c;
    c.kind = Correspondence::Kind::kLine;
    c.point = p;
    c.anchor = h.centroid;
    c.axis = h.eigenvectors.col(2);
    cs.push_back(c);
    ++report->edge_matches;
  }
  for (const Eigen::Vector3d& p_body : sweep.planes) {
    const Eigen::Vector3d p = T_world_body * p_body;
    if (planes.Nearest(p, k, &idx, &d2) < k || d2[k - 1] > max2) continue;
    const Neighbourhood h = Analyse(planes, idx, k);
    const Eigen::Vector3d normal = h.eigenvectors.col(0);
    bool flat = true;
    for (int i = 0; i < k && flat; ++i) {
      flat = std::abs((planes.points()[idx[i]] - h.centroid).dot(normal)) <=
             config_.plane_max_offset_m;
    }
    if (!flat) continue;
    Correspondence c;
    c.kind = Correspondence::Kind::kPlane;
    c.point = p;
    c.anchor = h.centroid;
    c.axis = normal;
    cs.push_back(c);
    ++report->plane_matches;
  }
  return cs;
}

Pose3 LidarMapping::Register(const ProjectedSweep& sweep, const Pose3& T_world_body_prior,
                             MappingReport* report) {
  MappingReport r;
  Pose3 T = T_world_body_prior;
  const Eigen::Vector3d centre = T.translation();
  const KdTree edges(edge_map_.PointsNear(centre, config_.local_radius_m));
  const KdTree planes(plane_map_.PointsNear(centre, config_.local_radius_m));
  if (edges.size() + planes.size() > 0) {
    for (int round = 0; round < config_.rounds; ++round) {
      MappingReport m;
      const std::vector<Correspondence> cs = Match(sweep, T, edges, planes, &m);
      if (static_cast<int>(cs.size()) < config_.min_correspondences) {
        if (round == 0) r = m;  // else keep the last round that solved
        break;
      }
      // The correspondences are in the world, at the current pose: solve for a correction
      // applied on the left.
      const Vector6d delta = SolveLm(cs, Vector6d::Zero(), config_.lm, &m.lm);
      T = MotionToPose(delta) * T;
      m.registered = true;
      r = m;
    }
  }
  if (!r.registered) T = T_world_body_prior;
  Insert(sweep, T);
  if (report) *report = r;
  return T;
}

void LidarMapping::Insert(const ProjectedSweep& sweep, const Pose3& T_world_body) {
  std::vector<Eigen::Vector3d> edges, planes;
  edges.reserve(sweep.edges.size());
  planes.reserve(sweep.planes.size());
  for (const Eigen::Vector3d& p : sweep.edges) edges.push_back(T_world_body * p);
  for (const Eigen::Vector3d& p : sweep.planes) planes.push_back(T_world_body * p);
  edge_map_.Add(edges);
  plane_map_.Add(planes);
}

}  // namespace nodlab::slam
