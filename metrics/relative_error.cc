#include "metrics/relative_error.h"

#include <algorithm>
#include <cmath>

namespace nodlab::metrics {
namespace {

// A segment ends at the first pose at least its length along: distances are sums of thousands of
// small steps, so "at least" forgives their rounding.
constexpr double kDistanceRounding_m = 1e-9;

}  // namespace

std::vector<double> SegmentLengths(const std::vector<double>& lengths_m, double path_length_m,
                                   double path_per_longest) {
  if (lengths_m.empty()) return {};
  const double longest_allowed_m = path_length_m / path_per_longest;
  const double scale = std::min(1.0, longest_allowed_m / lengths_m.back());
  std::vector<double> scaled;
  for (const double length : lengths_m) scaled.push_back(length * scale);
  return scaled;
}

RelativeError MeasureRelativeError(const MatchedTrajectories& matched,
                                   const std::vector<double>& lengths_m) {
  const std::vector<MatchedPose>& poses = matched.poses;
  RelativeError result;
  for (const double length_m : lengths_m) {
    if (length_m <= 0.0) continue;
    SegmentError segment;
    segment.length_m = length_m;
    for (auto a = poses.begin(); a != poses.end(); ++a) {
      const auto b = std::lower_bound(
          a, poses.end(), a->distance_m + length_m - kDistanceRounding_m,
          [](const MatchedPose& p, double distance_m) { return p.distance_m < distance_m; });
      if (b == poses.end()) break;  // later starts reach even less far
      const double travelled_m = b->distance_m - a->distance_m;
      const Eigen::Isometry3d error =
          (a->T_est.inverse() * b->T_est).inverse() * (a->T_gt.inverse() * b->T_gt);
      const double angle_rad = Eigen::AngleAxisd(error.linear()).angle();
      segment.trans_pct += 100.0 * error.translation().norm() / travelled_m;
      segment.rot_deg_per_m += angle_rad * 180.0 / M_PI / travelled_m;
      segment.count++;
    }
    if (segment.count == 0) continue;
    result.trans_pct += segment.trans_pct;
    result.rot_deg_per_m += segment.rot_deg_per_m;
    result.count += segment.count;
    segment.trans_pct /= segment.count;
    segment.rot_deg_per_m /= segment.count;
    result.by_length.push_back(segment);
  }
  if (result.count > 0) {
    result.trans_pct /= result.count;
    result.rot_deg_per_m /= result.count;
  }
  return result;
}

}  // namespace nodlab::metrics
