#include "metrics/report/summary_table.h"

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

// A number of metrics.json as a table row: what it is, its key, its format.
struct MetricRow {
  const char* quantity;
  const char* key;
  int decimals;
  const char* unit;  // "" for a ratio
};

// The accuracy table after its first row, the drift, which has a target and a verdict.
constexpr MetricRow kAccuracyRows[] = {
    {"end position error", keys::kEndErrorM, 3, "m"},
    {"path length", keys::kPathLengthM, 1, "m"},
    {"ATE RMSE", keys::kAteRmseM, 3, "m"},
    {"ATE RMSE, after rigid alignment", keys::kAteRmseAlignedM, 3, "m"},
    {"RPE translation", keys::kRpeTransPct, 2, "%"},
    {"RPE rotation", keys::kRpeRotDegPerM, 4, "deg/m"},
    {"yaw drift", keys::kYawDriftDeg, 2, "deg"},
    {"map error, mean", keys::kMapErrorMeanM, 3, "m"},
    {"map error, 95th percentile", keys::kMapErrorP95M, 3, "m"},
    {"OctoMap precision", keys::kOctomapPrecision, 3, ""},
    {"OctoMap recall", keys::kOctomapRecall, 3, ""},
};

// The flight and cost table between the flight's status and the SLAM counts of slam.json.
constexpr MetricRow kFlightAndCostRows[] = {
    {"max speed", keys::kMaxSpeedMps, 2, "m/s"},
    {"max turn rate", keys::kMaxTurnRateRadps, 2, "rad/s"},
    {"sim time", keys::kSimTimeS, 1, "s"},
    {"wall time", keys::kWallTimeS, 1, "s"},
    {"real-time factor", keys::kRealtimeFactor, 1, "× real time"},
    {"SLAM CPU", keys::kSlamCpuS, 1, "s"},
    {"peak RSS", keys::kPeakRssMb, 0, "MB"},
};

template <std::size_t N>
void AddRows(const RunMetrics& m, const MetricRow (&rows)[N], std::vector<TableRow>* table) {
  for (const MetricRow& row : rows) {
    table->push_back(
        {row.quantity, FormatValue(m.Get(row.key), row.decimals, row.unit), "", std::nullopt});
  }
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
  const std::optional<double> drift = m.Get(keys::kLoopClosureDriftPct);
  const std::optional<double> target = m.Get(keys::kDriftTargetPct);
  if (!drift) {
    return std::string("Drift not available: metrics.json has no ") + keys::kLoopClosureDriftPct +
           ".";
  }
  std::string line = "Loop-closure drift " + Number(*drift, 2) + " % of the path";
  if (const std::optional<double> path = m.Get(keys::kPathLengthM)) {
    line += " (" + Number(*path, 1) + " m flown";
    if (const std::optional<double> end = m.Get(keys::kEndErrorM)) {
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
  const std::optional<double> target = m.Get(keys::kDriftTargetPct);
  TableRow drift = {"loop-closure drift", FormatValue(m.Get(keys::kLoopClosureDriftPct), 2, "%"),
                    target ? "≤ " + Number(*target, 2) + " %" : kNotAvailable, std::nullopt};
  if (DriftVerdict(m) != Verdict::kNotAvailable) drift.verdict = DriftVerdict(m);
  std::vector<TableRow> rows = {drift};
  AddRows(m, kAccuracyRows, &rows);
  return rows;
}

std::vector<TableRow> FlightAndCostRows(const RunMetrics& m, const RunFolder& run) {
  std::vector<TableRow> rows = {
      {"flight", run.flight_status.value_or(kNotAvailable), "landed", std::nullopt}};
  if (run.flight_status) {
    rows[0].verdict = *run.flight_status == "landed" ? Verdict::kPass : Verdict::kFail;
  }
  AddRows(m, kFlightAndCostRows, &rows);
  rows.push_back({"SLAM sweeps", FormatValue(run.slam_sweeps, 0, ""), "", std::nullopt});
  rows.push_back({"degenerate or unmatched registrations", FormatValue(run.slam_degenerate, 0, ""),
                  "", std::nullopt});
  return rows;
}

}  // namespace nodlab::metrics::report
