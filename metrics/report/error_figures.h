// The figures of the estimate's error, from metrics.json: position error against distance
// travelled, and the relative error per segment length (translation % and rotation deg/m).
#pragma once

#include <optional>

#include "metrics/report/plot_support.h"
#include "metrics/report/run_folder.h"

namespace nodlab::metrics::report {

// metrics is the run's metrics.json, nullopt without the file: the figure is then unavailable.

// With the drift target as a line through the origin (target % of the distance) when known.
FigureResult ErrorVsDistanceFigure(const std::optional<RunMetrics>& metrics);

// Two panels over segment length: translational error [%] (with the drift target) and rotational
// error [deg/m], each point labelled with the number of segments it averages.
FigureResult SegmentErrorFigure(const std::optional<RunMetrics>& metrics);

}  // namespace nodlab::metrics::report
