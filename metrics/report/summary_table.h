// The report's tables: each metric of metrics.json beside its target, formatted with its unit,
// "not available" where the run has no value for it (SLAM off, metrics not computed).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "metrics/report/report_html.h"
#include "metrics/report/run_folder.h"

namespace nodlab::metrics::report {

// The value with `decimals` decimals and the unit after a space, or "not available".
std::string FormatValue(std::optional<double> value, int decimals, const std::string& unit);

// metrics is the run's metrics.json, nullopt without the file.

// PASS or FAIL from metrics.json's "pass", not available without it or without a trajectory.
Verdict DriftVerdict(const std::optional<RunMetrics>& metrics);
// The line under the banner: drift against its target, with path length and end error.
std::string DriftExplanation(const std::optional<RunMetrics>& metrics,
                             const std::string& environment);

std::vector<TableRow> AccuracyRows(const std::optional<RunMetrics>& metrics);
std::vector<TableRow> FlightAndCostRows(const std::optional<RunMetrics>& metrics,
                                        const RunFolder& run);

}  // namespace nodlab::metrics::report
