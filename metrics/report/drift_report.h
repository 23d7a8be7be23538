// The drift report of a finished run: reads the run folder's files, draws the figures, renders
// the vehicle at take-off and writes one self-contained report.html. The same files give the
// same bytes (gnuplot's SVG and OSMesa's pixels are both deterministic).
#pragma once

#include <string>

namespace nodlab::sim {
class WorldModel;
}

namespace nodlab::metrics::report {

// The whole page. world: the run's world as its scenario.yaml gives it (scenario::LoadWorld),
// when the caller has it loaded (`nodlab run`); null loads it. Throws ReportInputError
// (run_folder.h) for a missing folder, a missing scenario.yaml or ground_truth.tum, or a
// malformed file; GnuplotError when gnuplot is missing or fails; std::runtime_error when the
// off-screen render fails.
std::string BuildDriftReport(const std::string& run_dir, const sim::WorldModel* world = nullptr);

// Builds the page and writes it to out_path, all or nothing (via a temporary file renamed into
// place). Returns the number of bytes written. Throws as BuildDriftReport, and std::runtime_error
// when the file cannot be written.
size_t WriteDriftReport(const std::string& run_dir, const std::string& out_path,
                        const sim::WorldModel* world = nullptr);

}  // namespace nodlab::metrics::report
