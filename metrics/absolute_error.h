// Absolute trajectory error (Sturm et al., IROS 2012, the TUM RGB-D benchmark): the RMS of the
// position differences between matched poses, as they are or after the best rigid alignment.
#pragma once

#include "metrics/pose_matching.h"

namespace nodlab::metrics {

// No alignment: both trajectories are in the world frame from the same take-off pose [m].
double AteRmse(const MatchedTrajectories& matched);

// After the rigid (SE(3), no scale) Umeyama alignment of the estimate's positions onto the
// ground truth's, which minimises exactly this RMS [m].
double AlignedAteRmse(const MatchedTrajectories& matched);

}  // namespace nodlab::metrics
