#include "slam/lidar_mapping.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/Cholesky>

#include "slam/so3.h"

namespace nodlab::slam {
namespace {

// One point per voxel of the body frame, the first in time: LOAM's voxel filter on the current
// sweep, deterministic. By sorting (voxel, index) pairs rather than a hash set, which allocated
// a node per point.
std::vector<FeaturePoint> Thin(const std::vector<FeaturePoint>& points, double voxel_m) {
  std::vector<std::pair<uint64_t, uint32_t>> keyed(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    keyed[i] = {VoxelKey(points[i].p_body, voxel_m), static_cast<uint32_t>(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<char> first(points.size(), 0);
  for (size_t j = 0; j < keyed.size(); ++j) {
    if (j == 0 || keyed[j].first != keyed[j - 1].first) first[keyed[j].second] = 1;
  }
  std::vector<FeaturePoint> kept;
  for (size_t i = 0; i < points.size(); ++i) {
    if (first[i]) kept.push_back(points[i]);
  }
  return kept;
}

}  // namespace

LidarMapping::LidarMapping(const MappingConfig& config)
    : config_(config),
      edge_map_(config.edge_map),
      plane_map_(config.plane_map),
      edge_local_(config.local_map),
      plane_local_(config.local_map) {
  if (config.neighbours < 3 || config.neighbours > LocalMap::kMaxK) {
    throw std::invalid_argument("MappingConfig::neighbours must be within 3.." +
                                std::to_string(LocalMap::kMaxK));
  }
  if (config.plane_wide_neighbours < config.neighbours ||
      config.plane_wide_neighbours > LocalMap::kMaxK) {
    throw std::invalid_argument("MappingConfig::plane_wide_neighbours must be within neighbours.." +
                                std::to_string(LocalMap::kMaxK));
  }
  if (config.start_stride < 1) {
    throw std::invalid_argument("MappingConfig::start_stride must be at least 1");
  }
  if (!(config.line_split_spread_m >= 0.0)) {
    throw std::invalid_argument("MappingConfig::line_split_spread_m must be >= 0");
  }
}

// Correspondences found in the world at the current motion, expressed in the body frame at the
// sweep's start, where the motion is solved.
std::vector<Correspondence> LidarMapping::Match(const SweepFeatures& sweep, double t0_s,
                                                double t1_s, const Pose3& T_world_start,
                                                const Vector12d& ex, const Local& map,
                                                KeptCorrespondences* kept, MappingReport* report,
                                                int stride) const {
  const Pose3 T_start_world = T_world_start.inverse();
  const Pose3 T_world_corrected = T_world_start * MotionToPose(ex.head<6>());
  const Vector6d x = ex.tail<6>();
  std::vector<Correspondence> cs;
  const auto add = [&](const FeaturePoint& f, bool edge, size_t i) {
    if (i % stride != 0) return;
    const double s = t1_s > t0_s ? (f.t_s - t0_s) / (t1_s - t0_s) : 1.0;
    const Eigen::Vector3d at_start = ApplyMotion(x, s, f.p_body);
    const Eigen::Vector3d world = T_world_corrected * at_start;
    const Correspondence* found =
        kept->Get(i, f.t_s, world, config_.rematch_distance_m, [&](Correspondence* c) {
          if (edge) return LineAt(map.edges, world, c);
          const Eigen::Vector3d view = T_world_corrected.linear() * (s * x.tail<3>() - at_start);
          return PlaneAt(map.planes, world, view.normalized(), c);
        });
    if (found == nullptr) return;
    Correspondence c = *found;
    c.point = f.p_body;
    c.s = s;
    c.anchor = T_start_world * c.anchor;
    c.axis = T_start_world.linear() * c.axis;
    cs.push_back(c);
    ++(edge ? report->edge_matches : report->plane_matches);
  };
  size_t i = 0;
  for (const FeaturePoint& f : sweep.less_sharp) add(f, true, i++);
  for (const FeaturePoint& f : sweep.less_flat) add(f, false, i++);
  return cs;
}

namespace {

// The information of a rotation with per-axis sigmas, its turn about the unit u (body frame)
// replaced by heading_sigma_rad when that is > 0.
Eigen::Matrix3d TurnInformation(const Eigen::Vector3d& sigma_rad, double heading_sigma_rad,
                                const Eigen::Vector3d& u) {
  const Eigen::Matrix3d axes = sigma_rad.cwiseAbs2().cwiseInverse().asDiagonal();
  if (heading_sigma_rad <= 0.0) return axes;
  const Eigen::Matrix3d across = Eigen::Matrix3d::Identity() - u * u.transpose();
  return across * axes * across + u * u.transpose() / (heading_sigma_rad * heading_sigma_rad);
}

}  // namespace

// What one unit of a prior's information weighs against that many correspondences' squared
// residuals: they count as effective_correspondences independent ones of feature_sigma_m each.
double LidarMapping::PriorScale(size_t correspondences) const {
  return static_cast<double>(correspondences) / config_.effective_correspondences *
         config_.feature_sigma_m * config_.feature_sigma_m;
}

// The sigma of the motion's turn about the world's up that the close matches give, with every
// prior but the autopilot's heading: the marginal, as a round gallery's walls fix a turn about
// the vehicle well only if its translation is held, and they hold a turn about the gallery's
// centre not at all (with the turn's own information alone, the scale learnt there was 40-70 %
// of the truth, and sure of it).
double LidarMapping::MapTurnSigma(Matrix12d information, size_t correspondences,
                                  const Pose3& T_world_start, const MotionPrior& prior) const {
  if (!(prior.heading_sigma_rad > 0.0)) return 0.0;
  const Eigen::Vector3d up = T_world_start.linear().transpose() * Eigen::Vector3d::UnitZ();
  // The motion's turn about up as the priors hold it apart from the tilt: taken out, so that the
  // turn is the map's (the start's stays held, as in the solve).
  const double scale = PriorScale(correspondences);
  const double heading_rad = prior.heading_sigma_rad;
  information.block<3, 3>(6, 6) -= scale / (heading_rad * heading_rad) * up * up.transpose();
  Vector12d turn = Vector12d::Zero();
  turn.segment<3>(6) = up;
  const Eigen::LDLT<Matrix12d> ldlt(information);
  if (ldlt.info() != Eigen::Success) return 0.0;
  const double variance = scale * turn.dot(ldlt.solve(turn));
  return variance > 0.0 && std::isfinite(variance) ? std::sqrt(variance) : 0.0;
}

// The priors on [e; x], weighed against the correspondences. The start correction's rotation is
// held at the previous sweep's end and, with the autopilot's up g, its tilt toward g: with u the
// estimate's up in the body at the start, a correction e turns it to u - e x u, so the tilt
// residual is (u - g) + [u]x e, which leaves e's turn about u (the heading) free. Both rotations'
// turns about u are held apart from their tilt: the heading is the autopilot's better half.
LidarMapping::Prior LidarMapping::PriorFor(size_t correspondences, const Pose3& T_world_start,
                                           const MotionPrior& prior) const {
  const double scale = PriorScale(correspondences);
  Vector12d sigma;
  sigma.head<3>().setConstant(config_.start_sigma_rad);
  sigma.segment<3>(3).setConstant(config_.start_sigma_m);
  sigma.tail<6>() = prior.sigma;
  const Eigen::Vector3d u = T_world_start.linear().transpose() * Eigen::Vector3d::UnitZ();
  Prior p;
  p.information = Matrix12d::Zero();
  p.information.diagonal() = scale * sigma.cwiseAbs2().cwiseInverse();
  // The start's heading is held only where the autopilot's is known: without it the previous
  // sweep's heading is the map's alone, and only the map can correct it.
  const double start_heading_sigma_rad =
      prior.heading_sigma_rad > 0.0 ? config_.start_heading_sigma_rad : 0.0;
  p.information.topLeftCorner<3, 3>() =
      scale * TurnInformation(sigma.head<3>(), start_heading_sigma_rad, u);
  p.information.block<3, 3>(6, 6) =
      scale * TurnInformation(prior.sigma.head<3>(), prior.heading_sigma_rad, u);
  p.mean = Vector12d::Zero();
  p.mean.tail<6>() = prior.mean;
  if (prior.up_start_body && config_.gravity_sigma_rad > 0.0) {
    const Eigen::Matrix3d A = Hat(u);
    const double w = scale / (config_.gravity_sigma_rad * config_.gravity_sigma_rad);
    p.information.topLeftCorner<3, 3>() += w * A.transpose() * A;
    p.mean.head<3>() = p.information.topLeftCorner<3, 3>().ldlt().solve(-w * A.transpose() *
                                                                        (u - *prior.up_start_body));
  }
  return p;
}

Vector12d LidarMapping::Register(const SweepFeatures& sweep_in, double t0_s, double t1_s,
                                 const Pose3& T_world_start, const Vector6d& x0,
                                 const MotionPrior& prior, MappingReport* report) const {
  SweepFeatures thin;
  thin.less_sharp = Thin(sweep_in.less_sharp, config_.sweep_edge_voxel_m);
  thin.less_flat = Thin(sweep_in.less_flat, config_.sweep_plane_voxel_m);
  const SweepFeatures& sweep = thin;
  const Local map{edge_local_, plane_local_};
  KeptCorrespondences kept;
  // One short round from each start, then the better one goes on.
  LmConfig start_lm = config_.lm;
  start_lm.max_iterations = config_.start_iterations;
  // A guess within one sigma of the prediction leads where the prediction would: one start is
  // enough. One beyond guess_gate_sigma is not a start at all.
  const bool plausible = prior.Admits(x0, config_.guess_gate_sigma);
  MappingReport best_report;
  Vector12d best =
      RegisterFrom(sweep, t0_s, t1_s, T_world_start, plausible ? x0 : prior.mean, prior, map, 1,
                   start_lm, &kept, &best_report, nullptr, config_.start_stride);
  if (plausible && !prior.Admits(x0, 1.0)) {
    MappingReport other_report;
    const Vector12d other =
        RegisterFrom(sweep, t0_s, t1_s, T_world_start, prior.mean, prior, map, 1, start_lm, &kept,
                     &other_report, nullptr, config_.start_stride);
    if (other_report.close_matches > best_report.close_matches) {
      best = other;
      best_report = other_report;
    }
  }
  if (best_report.registered && config_.rounds > 1) {
    const Vector12d from = best;
    MappingReport more;
    const Vector12d refined =
        RegisterFrom(sweep, t0_s, t1_s, T_world_start, Vector6d::Zero(), prior, map,
                     config_.rounds - 1, config_.lm, &kept, &more, &from);
    if (more.registered) {
      best = refined;
      best_report = more;
    }
  }
  if (report) *report = best_report;
  return best;
}

Vector12d LidarMapping::RegisterFrom(const SweepFeatures& sweep, double t0_s, double t1_s,
                                     const Pose3& T_world_start, const Vector6d& x0,
                                     const MotionPrior& prior, const Local& map, int rounds,
                                     const LmConfig& lm, KeptCorrespondences* kept,
                                     MappingReport* report, const Vector12d* start,
                                     int stride) const {
  MappingReport r;
  Vector12d ex = Vector12d::Zero();
  ex.tail<6>() = x0;
  if (start) ex = *start;
  const Vector12d guess = ex;
  std::vector<Correspondence> last;
  Matrix12d last_prior_information = Matrix12d::Zero();
  for (int round = 0; round < rounds && map.edges.size() + map.planes.size() > 0; ++round) {
    MappingReport m;
    kept->StartMatching();
    std::vector<Correspondence> cs =
        Match(sweep, t0_s, t1_s, T_world_start, ex, map, kept, &m, stride);
    // The last round's correspondences again (KeptCorrespondences::changed()): its answer stands.
    if (round > 0 && !kept->changed()) break;
    if (static_cast<int>(cs.size()) < config_.min_correspondences) {
      if (round == 0) r = m;  // else keep the last round that solved
      break;
    }
    const Prior p = PriorFor(cs.size(), T_world_start, prior);
    ex = SolveSweepLm(cs, ex, p.information, p.mean, lm, &m.lm);
    m.registered = true;
    r = m;
    last = std::move(cs);
    last_prior_information = p.information;
  }
  if (!r.registered) ex = guess;
  // The last round's matches at the solution: cheaper than matching again, and as comparable
  // between starts.
  const bool turn_sigma = config_.report_turn_sigma;
  Matrix12d close_information = Matrix12d::Zero();
  for (const Correspondence& c : last) {
    Eigen::Matrix<double, 1, 12> J;
    if (std::abs(SweepResidual(c, ex, turn_sigma ? &J : nullptr)) >= 0.05) continue;
    if (turn_sigma) close_information += J.transpose() * J;
    ++r.close_matches;
    const Eigen::Matrix3d along = c.axis * c.axis.transpose();
    r.translation_information += c.kind == Correspondence::Kind::kPlane
                                     ? along
                                     : Eigen::Matrix3d(Eigen::Matrix3d::Identity() - along);
  }
  if (turn_sigma && r.close_matches > 0) {
    r.turn_sigma_rad =
        MapTurnSigma(close_information + last_prior_information, last.size(), T_world_start, prior);
  }
  if (report) *report = r;
  return ex;
}

void LidarMapping::Insert(const ProjectedSweep& sweep, const Pose3& T_world_body) {
  SeenPoints edges, planes;
  edges.points.reserve(sweep.edges.size());
  planes.points.reserve(sweep.planes.size());
  planes.views.reserve(sweep.plane_views.size());
  for (const Eigen::Vector3d& p : sweep.edges) edges.points.push_back(T_world_body * p);
  for (const Eigen::Vector3d& p : sweep.planes) planes.points.push_back(T_world_body * p);
  for (const Eigen::Vector3d& v : sweep.plane_views) {
    planes.views.push_back((T_world_body.linear() * v).cast<float>());
  }
  SeenPoints kept;
  edge_map_.Add(edges, &kept);
  edge_local_.Update(edge_map_, kept, T_world_body.translation());
  kept = SeenPoints();
  plane_map_.Add(planes, &kept);
  plane_local_.Update(plane_map_, kept, T_world_body.translation());
}

}  // namespace nodlab::slam
