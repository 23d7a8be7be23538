#include "cli/run_scoring.h"

#include <cstdio>
#include <optional>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "cli/map_accuracy.h"
#include "io/atomic_file.h"
#include "metrics/metrics_json.h"
#include "metrics/trajectory_error.h"
#include "metrics/tum_trajectory.h"

namespace nodlab::cli {

metrics::RunMetrics ScoreRun(const FinishedRun& run, std::string* why_unscored) {
  metrics::MetricsConfig config;
  config.environment = run.environment;
  metrics::RunMetrics scored;
  scored.environment = run.environment;
  scored.drift_target_pct = metrics::DriftTargetPct(config);
  scored.cost = run.cost;
  std::string why;
  std::optional<metrics::Trajectory> ground_truth;
  try {
    ground_truth = metrics::ReadTum(run.out_dir + "/ground_truth.tum");
    if (!run.slam_ran) {
      why = "SLAM was off";
    } else if (!run.landed) {
      why = "the flight did not land";
    } else {
      const metrics::Trajectory estimate = metrics::ReadTum(run.out_dir + "/estimate.tum");
      scored.trajectory = metrics::ComputeTrajectoryMetrics(*ground_truth, estimate, config);
    }
  } catch (const metrics::TrajectoryError& e) {
    why = e.what();
  }
  // The trajectory figures include the flight's, measured once.
  if (scored.trajectory) {
    scored.flight = scored.trajectory->flight;
  } else if (ground_truth) {
    scored.flight = metrics::MeasureFlight(*ground_truth);
  }
  if (run.slam_ran && run.landed && run.world) {
    MapAccuracy maps;
    try {
      maps = ScoreRunMaps(*run.world, run.out_dir);
    } catch (const std::exception& e) {
      // Unscored maps leave their keys null; metrics.json is still written.
      std::fprintf(stderr, "nodlab run: maps not scored: %s\n", e.what());
    }
    if (maps.map_error) {
      scored.map.map_error_mean_m = maps.map_error->mean_m;
      scored.map.map_error_p95_m = maps.map_error->p95_m;
    }
    if (maps.octomap) {
      scored.map.octomap_precision = maps.octomap->precision;
      scored.map.octomap_recall = maps.octomap->recall;
    }
  }
  if (why_unscored) *why_unscored = why;
  return scored;
}

void PrintScore(const metrics::RunMetrics& scored, const std::string& why_unscored) {
  if (!scored.trajectory) {
    std::printf("  trajectory not scored: %s\n", why_unscored.c_str());
    return;
  }
  const metrics::TrajectoryMetrics& m = *scored.trajectory;
  if (!m.loop_closure_drift_pct) {
    std::printf("  path %.1f m too short for a drift figure\n", m.path_length_m);
    return;
  }
  std::printf("  loop-closure drift %.2f%% (target %.1f%%): %s; ATE %.3f m, end error %.3f m\n",
              *m.loop_closure_drift_pct, m.drift_target_pct, m.pass ? "PASS" : "FAIL", m.ate_rmse_m,
              m.end_error_m);
}

void WriteMetricsJson(const std::string& path, const metrics::RunMetrics& metrics) {
  io::WriteFileAtomically(path, metrics::RunMetricsJson(metrics).dump(2) + "\n");
}

}  // namespace nodlab::cli
