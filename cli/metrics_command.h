// `nodlab metrics`: scores an estimate against a ground truth, both TUM files, as a table or as
// the trajectory part of metrics.json.
#pragma once

#include <string>

namespace nodlab::cli {

struct MetricsOptions {
  std::string ground_truth_path;
  std::string estimate_path;
  std::string environment = "indoor";  // indoor | outdoor: the drift target
  bool json = false;
  bool gate = false;  // a drift over its target exits kExitGateFailed
};

// Returns the exit code. Throws InputError for an unknown environment and lets
// metrics::TrajectoryError through for unreadable or unmatchable files (both exit 2).
int ScoreTrajectories(const MetricsOptions& options);

}  // namespace nodlab::cli
