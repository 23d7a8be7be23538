// The spatial figures, all at equal scale on both axes: the estimated and true trajectories over
// the map seen from above, and the map from above and from the side coloured by height.
#pragma once

#include "metrics/report/plot_support.h"
#include "metrics/report/run_folder.h"

namespace nodlab::metrics::report {

// x-y: map points (light grey, one per 0.1 m cell) between 0.3 m above the floor (z = 0) and
// 0.5 m above the highest flight point, so floor and ceiling do not cover the walls; the true and
// estimated trajectories; the take-off point.
FigureResult TrajectoryOverMapFigure(const RunFolder& run);

// x-y: the highest map point per cell, coloured by its height, up to 1 m above the highest
// flight point (a ceiling would hide everything below it).
FigureResult MapTopViewFigure(const RunFolder& run);

// x-z: every map point seen from the side (-y), coloured by height, with both trajectories.
FigureResult MapSideViewFigure(const RunFolder& run);

}  // namespace nodlab::metrics::report
