// `nodlab report`: (re)writes a finished run's drift report, report.html, from the run folder's
// files. `nodlab run` calls WriteRunReport at its end.
#pragma once

#include <string>

#include "sim/world_model.h"

namespace nodlab::cli {

struct ReportOptions {
  std::string run_dir;
  std::string out_file;  // empty: RUN_DIR/report.html
};

// Writes the report and prints where, with its size. world: the run's world when the caller has it
// loaded, else null (metrics::report::BuildDriftReport). Throws InputError (exit 2) for a missing
// folder, scenario.yaml or ground_truth.tum, or a malformed file; std::runtime_error otherwise.
void WriteRunReport(const std::string& run_dir, const std::string& out_file,
                    const sim::WorldModel* world = nullptr);

// Returns the process exit code; throws as WriteRunReport.
int ReportRun(const ReportOptions& options);

}  // namespace nodlab::cli
