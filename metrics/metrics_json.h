// The JSON form of the metrics, the keys of metrics.json (units in the key names). Figures that
// could not be computed are null, never left out, so a reader finds every key.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "metrics/run_metrics.h"
#include "metrics/trajectory_metrics.h"

namespace nodlab::metrics {

// The trajectory part: what `nodlab metrics --json` prints.
nlohmann::json TrajectoryMetricsJson(const TrajectoryMetrics& m);

// metrics.json: the trajectory part (its keys null when absent, the flight figures kept when the
// ground truth was read), the map scores and the cost.
nlohmann::json RunMetricsJson(const RunMetrics& m);

// The keys of RunMetricsJson that differ between two runs of the same scenario and seed.
const std::vector<std::string>& RunCostVaryingKeys();

}  // namespace nodlab::metrics
