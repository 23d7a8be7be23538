#include "metrics/report/summary_table.h"

#include <cmath>
#include <cstddef>
#include <cstdio>

#include "metrics/metrics_keys.h"

namespace nodlab::metrics::report {
namespace {

constexpr const char* kNotAvailable = "not available";

std::string Number(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", decimals, value);
  return text;
}

// A figure metrics.json holds as null (not computed) is not available.
std::optional<double> Known(double value) {
  return std::isfinite(value) ? std::optional<double>(value) : std::nullopt;
}
std::optional<double> Known(const std::optional<double>& value) {
  return value ? Known(*value) : std::nullopt;
}

// The part of metrics.json a figure is in; null without the file or without that part.
template <typename Part>
const Part* PartOf(const std::optional<RunMetrics>& m);
template <>
const TrajectoryMetrics* PartOf(const std::optional<RunMetrics>& m) {
  return TrajectoryOf(m);
}
template <>
const FlightFigures* PartOf(const std::optional<RunMetrics>& m) {
  return m && m->flight ? &*m->flight : nullptr;
}
template <>
const MapScores* PartOf(const std::optional<RunMetrics>& m) {
  return m ? &m->map : nullptr;
}
template <>
const RunCost* PartOf(const std::optional<RunMetrics>& m) {
  return m ? &m->cost : nullptr;
}

template <typename Member>
struct PartOfMember;
template <typename Part, typename Value>
struct PartOfMember<Value Part::*> {
  using type = Part;
};

// One figure of metrics.json, named by its field: Figure<&TrajectoryMetrics::ate_rmse_m>.
template <auto kField>
std::optional<double> Figure(const std::optional<RunMetrics>& m) {
  const auto* part = PartOf<typename PartOfMember<decltype(kField)>::type>(m);
  return part ? Known(part->*kField) : std::nullopt;
}

// A figure of metrics.json as a table row: what it is, where it is, its format.
struct MetricRow {
  const char* quantity;
  std::optional<double> (*value)(const std::optional<RunMetrics>&);
  int decimals;
  const char* unit;  // "" for a ratio
};

// The accuracy table after its first row, the drift, which has a target and a verdict.
constexpr MetricRow kAccuracyRows[] = {
    {"end position error", Figure<&TrajectoryMetrics::end_error_m>, 3, "m"},
    {"path length", Figure<&TrajectoryMetrics::path_length_m>, 1, "m"},
    {"ATE RMSE", Figure<&TrajectoryMetrics::ate_rmse_m>, 3, "m"},
    {"ATE RMSE, after rigid alignment", Figure<&TrajectoryMetrics::ate_rmse_aligned_m>, 3, "m"},
    {"RPE translation", Figure<&TrajectoryMetrics::rpe_trans_pct>, 2, "%"},
    {"RPE rotation", Figure<&TrajectoryMetrics::rpe_rot_deg_per_m>, 4, "deg/m"},
    {"yaw drift", Figure<&TrajectoryMetrics::yaw_drift_deg>, 2, "deg"},
    {"map error, mean", Figure<&MapScores::map_error_mean_m>, 3, "m"},
    {"map error, 95th percentile", Figure<&MapScores::map_error_p95_m>, 3, "m"},
    {"OctoMap precision", Figure<&MapScores::octomap_precision>, 3, ""},
    {"OctoMap recall", Figure<&MapScores::octomap_recall>, 3, ""},
};

// The flight and cost table between the flight's status and the SLAM counts of slam.json.
constexpr MetricRow kFlightAndCostRows[] = {
    {"max speed", Figure<&FlightFigures::max_speed_mps>, 2, "m/s"},
    {"max turn rate", Figure<&FlightFigures::max_turn_rate_radps>, 2, "rad/s"},
    {"sim time", Figure<&RunCost::sim_time_s>, 1, "s"},
    {"wall time", Figure<&RunCost::wall_time_s>, 1, "s"},
    {"real-time factor", Figure<&RunCost::realtime_factor>, 1, "× real time"},
    {"SLAM CPU", Figure<&RunCost::slam_cpu_s>, 1, "s"},
    {"peak RSS", Figure<&RunCost::peak_rss_mb>, 0, "MB"},
};

template <std::size_t N>
void AddRows(const std::optional<RunMetrics>& m, const MetricRow (&rows)[N],
             std::vector<TableRow>* table) {
  for (const MetricRow& row : rows) {
    table->push_back(
        {row.quantity, FormatValue(row.value(m), row.decimals, row.unit), "", std::nullopt});
  }
}

// "+1.18 ± 0.17 %"; "not learnt" where the SLAM kept no estimate (its sigma 0).
std::string HeadingScaleText(const RunFolder& run) {
  if (!run.heading_scale_error || !run.heading_scale_sigma) return kNotAvailable;
  if (*run.heading_scale_sigma <= 0.0) return "not learnt";
  const std::string sign = *run.heading_scale_error >= 0.0 ? "+" : "";
  return sign + Number(100.0 * *run.heading_scale_error, 2) + " ± " +
         Number(100.0 * *run.heading_scale_sigma, 2) + " %";
}

std::string AccelBiasText(const RunFolder& run) {
  if (!run.accel_bias_mps2) return kNotAvailable;
  const Eigen::Vector3d& b = *run.accel_bias_mps2;
  return Number(b.x(), 3) + ", " + Number(b.y(), 3) + ", " + Number(b.z(), 3) + " m/s²";
}

}  // namespace

std::string FormatValue(std::optional<double> value, int decimals, const std::string& unit) {
  if (!value) return kNotAvailable;
  return unit.empty() ? Number(*value, decimals) : Number(*value, decimals) + " " + unit;
}

Verdict DriftVerdict(const std::optional<RunMetrics>& metrics) {
  if (!metrics || !metrics->trajectory) return Verdict::kNotAvailable;
  return metrics->trajectory->pass ? Verdict::kPass : Verdict::kFail;
}

std::string DriftExplanation(const std::optional<RunMetrics>& m, const std::string& environment) {
  if (!m) return "Drift not available: the run folder has no metrics.json.";
  const std::optional<double> drift = Figure<&TrajectoryMetrics::loop_closure_drift_pct>(m);
  if (!drift) {
    return std::string("Drift not available: metrics.json has no ") + keys::kLoopClosureDriftPct +
           ".";
  }
  std::string line = "Loop-closure drift " + Number(*drift, 2) + " % of the path";
  line += " (" + Number(m->trajectory->path_length_m, 1) + " m flown";
  line += ", end error " + Number(m->trajectory->end_error_m, 3) + " m)";
  if (const std::optional<double> target = DriftTargetOf(m)) {
    line += "; " + environment + " target " + Number(*target, 2) + " %";
  }
  return line + ".";
}

std::vector<TableRow> AccuracyRows(const std::optional<RunMetrics>& m) {
  const std::optional<double> target = DriftTargetOf(m);
  TableRow drift = {"loop-closure drift",
                    FormatValue(Figure<&TrajectoryMetrics::loop_closure_drift_pct>(m), 2, "%"),
                    target ? "≤ " + Number(*target, 2) + " %" : kNotAvailable, std::nullopt};
  if (DriftVerdict(m) != Verdict::kNotAvailable) drift.verdict = DriftVerdict(m);
  std::vector<TableRow> rows = {drift};
  AddRows(m, kAccuracyRows, &rows);
  return rows;
}

std::vector<TableRow> FlightAndCostRows(const std::optional<RunMetrics>& m, const RunFolder& run) {
  std::vector<TableRow> rows = {
      {"flight", run.flight_status.value_or(kNotAvailable), "landed", std::nullopt}};
  if (run.flight_status) {
    rows[0].verdict = *run.flight_status == "landed" ? Verdict::kPass : Verdict::kFail;
  }
  AddRows(m, kFlightAndCostRows, &rows);
  rows.push_back({"SLAM sweeps", FormatValue(run.slam_sweeps, 0, ""), "", std::nullopt});
  rows.push_back({"degenerate or unmatched registrations", FormatValue(run.slam_degenerate, 0, ""),
                  "", std::nullopt});
  rows.push_back({"gyro heading scale error, learnt", HeadingScaleText(run), "", std::nullopt});
  rows.push_back(
      {"accelerometer bias, learnt (body x, y, z)", AccelBiasText(run), "", std::nullopt});
  return rows;
}

}  // namespace nodlab::metrics::report
