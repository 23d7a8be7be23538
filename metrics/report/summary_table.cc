#include "metrics/report/summary_table.h"

#include <cstdio>

namespace nodlab::metrics::report {
namespace {

constexpr const char* kNotAvailable = "not available";

std::string Number(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", decimals, value);
  return text;
}

TableRow Row(const std::string& quantity, const RunMetrics& m, const std::string& key, int decimals,
             const std::string& unit, const std::string& target = "") {
  return {quantity, FormatValue(m.Get(key), decimals, unit), target, std::nullopt};
}

}  // namespace

std::string FormatValue(std::optional<double> value, int decimals, const std::string& unit) {
  if (!value) return kNotAvailable;
  return unit.empty() ? Number(*value, decimals) : Number(*value, decimals) + " " + unit;
}

Verdict DriftVerdict(const RunMetrics& metrics) {
  if (!metrics.pass) return Verdict::kNotAvailable;
  return *metrics.pass ? Verdict::kPass : Verdict::kFail;
}

std::string DriftExplanation(const RunMetrics& m, const std::string& environment) {
  if (!m.file_present) return "Drift not available: the run folder has no metrics.json.";
  const std::optional<double> drift = m.Get("loop_closure_drift_pct");
  const std::optional<double> target = m.Get("drift_target_pct");
  if (!drift) return "Drift not available: metrics.json has no loop_closure_drift_pct.";
  std::string line = "Loop-closure drift " + Number(*drift, 2) + " % of the path";
  if (const std::optional<double> path = m.Get("path_length_m")) {
    line += " (" + Number(*path, 1) + " m flown";
    if (const std::optional<double> end = m.Get("end_error_m")) {
      line += ", end error " + Number(*end, 3) + " m";
    }
    line += ")";
  }
  if (target) {
    line += "; " + environment + " target " + Number(*target, 2) + " %";
  }
  return line + ".";
}

std::vector<TableRow> AccuracyRows(const RunMetrics& m) {
  const std::optional<double> target = m.Get("drift_target_pct");
  TableRow drift = Row("loop-closure drift", m, "loop_closure_drift_pct", 2, "%",
                       target ? "≤ " + Number(*target, 2) + " %" : kNotAvailable);
  if (DriftVerdict(m) != Verdict::kNotAvailable) drift.verdict = DriftVerdict(m);
  return {
      drift,
      Row("end position error", m, "end_error_m", 3, "m"),
      Row("path length", m, "path_length_m", 1, "m"),
      Row("ATE RMSE", m, "ate_rmse_m", 3, "m"),
      Row("ATE RMSE, after rigid alignment", m, "ate_rmse_aligned_m", 3, "m"),
      Row("RPE translation", m, "rpe_trans_pct", 2, "%"),
      Row("RPE rotation", m, "rpe_rot_deg_per_m", 4, "deg/m"),
      Row("yaw drift", m, "yaw_drift_deg", 2, "deg"),
      Row("map error, mean", m, "map_error_mean_m", 3, "m"),
      Row("map error, 95th percentile", m, "map_error_p95_m", 3, "m"),
      Row("OctoMap precision", m, "octomap_precision", 3, ""),
      Row("OctoMap recall", m, "octomap_recall", 3, ""),
  };
}

std::vector<TableRow> FlightAndCostRows(const RunMetrics& m, const RunFolder& run) {
  std::vector<TableRow> rows = {
      {"flight", run.flight_status.value_or(kNotAvailable), "landed", std::nullopt},
      Row("max speed", m, "max_speed_mps", 2, "m/s"),
      Row("max turn rate", m, "max_turn_rate_radps", 2, "rad/s"),
      Row("sim time", m, "sim_time_s", 1, "s"),
      Row("wall time", m, "wall_time_s", 1, "s"),
      Row("real-time factor", m, "realtime_factor", 1, "× real time"),
      Row("SLAM CPU", m, "slam_cpu_s", 1, "s"),
      Row("peak RSS", m, "peak_rss_mb", 0, "MB"),
      {"SLAM sweeps", FormatValue(run.slam_sweeps, 0, ""), "", std::nullopt},
      {"degenerate or unmatched registrations", FormatValue(run.slam_degenerate, 0, ""), "",
       std::nullopt},
  };
  if (run.flight_status) {
    rows[0].verdict = *run.flight_status == "landed" ? Verdict::kPass : Verdict::kFail;
  }
  return rows;
}

}  // namespace nodlab::metrics::report
