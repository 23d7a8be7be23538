#include "cli/metrics_command.h"

#include <cstdio>

#include <nlohmann/json.hpp>

#include "cli/prepared_run.h"
#include "metrics/metrics_json.h"
#include "metrics/trajectory_metrics.h"

namespace nodlab::cli {
namespace {

void PrintOptional(const char* label, const std::optional<double>& v, const char* format,
                   const char* unit) {
  std::printf("  %-30s ", label);
  if (v) {
    std::printf(format, *v);
  } else {
    std::printf("%10s", "-");
  }
  std::printf(" %s\n", unit);
}

void PrintTable(const MetricsOptions& options, const metrics::TrajectoryMetrics& m) {
  std::printf("%s against %s (%s): %d poses matched, %.1f to %.1f s\n",
              options.estimate_path.c_str(), options.ground_truth_path.c_str(),
              m.environment.c_str(), m.matched_poses, m.t_start_s, m.t_end_s);
  std::printf("  %-30s %10.2f m\n", "path length (ground truth)", m.path_length_m);
  std::printf("  %-30s %10.3f m\n", "end-point error", m.end_error_m);
  std::printf("  %-30s ", "loop-closure drift");
  if (m.loop_closure_drift_pct) {
    std::printf("%10.3f %%   target %.1f %%   %s\n", *m.loop_closure_drift_pct, m.drift_target_pct,
                m.pass ? "PASS" : "FAIL");
  } else {
    std::printf("%10s     path too short   FAIL\n", "-");
  }
  std::printf("  %-30s %10.2f deg\n", "yaw drift", m.yaw_drift_deg);
  std::printf("  %-30s %10.3f m\n", "ATE RMSE", m.ate_rmse_m);
  std::printf("  %-30s %10.3f m\n", "ATE RMSE, SE(3)-aligned", m.ate_rmse_aligned_m);
  PrintOptional("RPE translation", m.rpe_trans_pct, "%10.3f", "%");
  PrintOptional("RPE rotation", m.rpe_rot_deg_per_m, "%10.4f", "deg/m");
  std::printf("  %-30s %10.2f m/s\n", "max speed (horizontal)", m.flight.max_speed_mps);
  std::printf("  %-30s %10.2f rad/s\n", "max turn rate (yaw)", m.flight.max_turn_rate_radps);
  if (m.segments.empty()) return;
  std::printf("  %12s %12s %14s %8s\n", "segment [m]", "trans [%]", "rot [deg/m]", "count");
  for (const metrics::SegmentError& s : m.segments) {
    std::printf("  %12.1f %12.3f %14.4f %8d\n", s.length_m, s.trans_pct, s.rot_deg_per_m, s.count);
  }
}

}  // namespace

int ScoreTrajectories(const MetricsOptions& options) {
  if (options.environment != "indoor" && options.environment != "outdoor") {
    throw InputError("--environment: expected indoor or outdoor, got '" + options.environment +
                     "'");
  }
  metrics::MetricsConfig config;
  config.environment = options.environment;
  const metrics::TrajectoryMetrics m =
      metrics::EvaluateTumFiles(options.ground_truth_path, options.estimate_path, config);
  if (options.json) {
    std::printf("%s\n", metrics::TrajectoryMetricsJson(m).dump(2).c_str());
  } else {
    PrintTable(options, m);
  }
  return options.gate && !m.pass ? kExitGateFailed : kExitOk;
}

}  // namespace nodlab::cli
