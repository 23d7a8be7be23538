#include "metrics/pose_matching.h"

#include <cstdio>

#include "metrics/trajectory_error.h"

namespace nodlab::metrics {
namespace {

std::string Span(const Trajectory& t) {
  char text[96];
  std::snprintf(text, sizeof(text), "%.3f to %.3f s", t.poses.front().t_s, t.poses.back().t_s);
  return text;
}

}  // namespace

std::vector<double> DistanceAlong(const Trajectory& ground_truth, const std::vector<double>& t_s) {
  const std::vector<StampedPose>& gt = ground_truth.poses;
  std::vector<double> distance_m;
  distance_m.reserve(t_s.size());
  size_t next = 1;        // the first ground-truth sample not yet added to `walked`
  double walked_m = 0.0;  // from gt[0] to gt[next - 1]
  for (const double t : t_s) {
    while (next < gt.size() && gt[next].t_s <= t) {
      walked_m += (gt[next].p_world_m - gt[next - 1].p_world_m).norm();
      ++next;
    }
    const std::optional<StampedPose> here = InterpolatePose(ground_truth, t);
    distance_m.push_back(walked_m + (here->p_world_m - gt[next - 1].p_world_m).norm());
  }
  return distance_m;
}

MatchedTrajectories MatchByTime(const Trajectory& ground_truth, const Trajectory& estimate) {
  const std::string files = estimate.source + " against " + ground_truth.source;
  if (estimate.poses.back().t_s < ground_truth.poses.front().t_s ||
      estimate.poses.front().t_s > ground_truth.poses.back().t_s) {
    throw TrajectoryError(files + ": the time spans do not overlap (estimate " + Span(estimate) +
                          ", ground truth " + Span(ground_truth) + ")");
  }
  MatchedTrajectories matched;
  std::vector<double> times_s;
  for (const StampedPose& est : estimate.poses) {
    const std::optional<StampedPose> gt = InterpolatePose(ground_truth, est.t_s);
    if (!gt) continue;
    matched.poses.push_back({est.t_s, gt->T_world_body(), est.T_world_body(), 0.0});
    times_s.push_back(est.t_s);
  }
  if (matched.poses.size() < static_cast<size_t>(kMinMatchedPoses)) {
    throw TrajectoryError(files + ": " + std::to_string(matched.poses.size()) +
                          " estimate pose(s) within the ground truth's span (" +
                          Span(ground_truth) + "), at least " + std::to_string(kMinMatchedPoses) +
                          " needed");
  }
  const std::vector<double> distance_m = DistanceAlong(ground_truth, times_s);
  for (size_t k = 0; k < matched.poses.size(); ++k) {
    matched.poses[k].distance_m = distance_m[k] - distance_m.front();
  }
  matched.path_length_m = matched.poses.back().distance_m;
  return matched;
}

}  // namespace nodlab::metrics
