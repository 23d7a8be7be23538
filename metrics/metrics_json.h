// The JSON form of the metrics, the keys of metrics.json (units in the key names), and
// metrics.json read back. Figures that could not be computed are null, never left out, so a
// reader finds every key.
#pragma once

#include <stdexcept>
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

// A metrics.json that RunMetricsFromJson cannot read; the message names the key
// ("segments[2].count: expected a whole number"), for the caller to prefix with the file.
class MetricsJsonError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The inverse of RunMetricsJson: RunMetricsFromJson(RunMetricsJson(m)) equals m field by field
// (a NaN figure, which JSON writes as null, reads back as NaN; the trajectory's environment, drift
// target and flight figures are the run's). Throws MetricsJsonError for a key that is missing or
// of the wrong type (every key RunMetricsJson writes must be there); other keys are ignored.
RunMetrics RunMetricsFromJson(const nlohmann::json& j);

// The keys of RunMetricsJson that differ between two runs of the same scenario and seed.
const std::vector<std::string>& RunCostVaryingKeys();

}  // namespace nodlab::metrics
