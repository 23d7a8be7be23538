// Relative pose error over sub-trajectories of fixed lengths, the KITTI odometry benchmark's
// measure (Geiger et al., CVPR 2012, devkit evaluate_odometry.cpp): for a segment from pose a to
// the first pose b at least L metres of ground-truth path further, the error transform is
// (T_est_a^-1 T_est_b)^-1 (T_gt_a^-1 T_gt_b); its translation norm and rotation angle are divided
// by the ground-truth distance from a to b.
//
// Departures from the devkit, for a 4 Hz estimate over a 100 m mission: every matched pose starts
// a segment (the devkit steps 10 frames, one second at KITTI's 10 Hz; here one second is 4 poses
// and there are only ~500), and errors are divided by the distance actually travelled from a to b
// rather than the nominal L (at 4 Hz, b overshoots L by up to a pose spacing, 0.25 m at 1 m/s).
#pragma once

#include <vector>

#include "metrics/pose_matching.h"

namespace nodlab::metrics {

struct SegmentError {
  double length_m = 0.0;       // the nominal segment length L
  double trans_pct = 0.0;      // mean translational error over the segments [% of distance]
  double rot_deg_per_m = 0.0;  // mean rotational error [deg per metre of distance]
  int count = 0;               // segments of this length
};

struct RelativeError {
  std::vector<SegmentError> by_length;  // lengths with at least one segment, increasing
  // Means over all segments of all lengths (the devkit's averaging); meaningful only if count > 0.
  double trans_pct = 0.0;
  double rot_deg_per_m = 0.0;
  int count = 0;
};

// The segment lengths for a path: `lengths_m` (increasing) as they are if the path is at least
// `path_per_longest` times the longest of them; otherwise all shrunk by the same factor until the
// longest is path_length_m / path_per_longest (so each length has starts along half the path
// when path_per_longest = 2).
std::vector<double> SegmentLengths(const std::vector<double>& lengths_m, double path_length_m,
                                   double path_per_longest);

RelativeError MeasureRelativeError(const MatchedTrajectories& matched,
                                   const std::vector<double>& lengths_m);

}  // namespace nodlab::metrics
