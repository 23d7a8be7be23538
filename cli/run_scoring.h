// metrics.json for a finished `nodlab run`: the run's own ground_truth.tum and estimate.tum are
// read back and scored by the same code as `nodlab metrics`, so the two agree exactly.
#pragma once

#include <string>

#include "metrics/run_metrics.h"
#include "sim/world_model.h"

namespace nodlab::cli {

struct FinishedRun {
  std::string out_dir;      // holds ground_truth.tum and, with SLAM, estimate.tum
  std::string environment;  // the scenario's, "indoor" or "outdoor"
  bool slam_ran = false;
  // The world the run flew, for its true surfaces (map accuracy); null leaves maps unscored.
  const sim::WorldModel* world = nullptr;
  bool landed = false;  // trajectory figures are only scored for a completed flight
  metrics::RunCost cost;
};

// What can be scored: the trajectory only after a landed flight with SLAM, the flight figures
// whenever ground_truth.tum reads. *why_unscored (if given) says why the trajectory is absent.
metrics::RunMetrics ScoreRun(const FinishedRun& run, std::string* why_unscored = nullptr);

// The score's summary line: drift against its target, ATE and end error, or why there is none.
void PrintScore(const metrics::RunMetrics& scored, const std::string& why_unscored);

// Writes the JSON to a temporary file beside `path` and renames it: never half-written
// (io::WriteFileAtomically).
void WriteMetricsJson(const std::string& path, const metrics::RunMetrics& metrics);

}  // namespace nodlab::cli
