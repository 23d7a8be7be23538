#include "cli/report_command.h"

#include <cstdio>
#include <filesystem>

#include "cli/prepared_run.h"
#include "metrics/report/drift_report.h"
#include "metrics/report/run_folder.h"

namespace nodlab::cli {

void WriteRunReport(const std::string& run_dir, const std::string& out_file,
                    const sim::WorldModel* world) {
  size_t bytes = 0;
  try {
    bytes = metrics::report::WriteDriftReport(run_dir, out_file, world);
  } catch (const metrics::report::ReportInputError& e) {
    throw InputError(e.what());
  }
  std::printf("  wrote %s (%.1f MB)\n", out_file.c_str(), static_cast<double>(bytes) / 1e6);
}

int ReportRun(const ReportOptions& options) {
  const std::string out = options.out_file.empty()
                              ? (std::filesystem::path(options.run_dir) / "report.html").string()
                              : options.out_file;
  const std::filesystem::path folder = std::filesystem::path(out).parent_path();
  if (!options.out_file.empty() && !folder.empty() && !std::filesystem::is_directory(folder)) {
    throw InputError("--out " + out + ": no folder " + folder.string());
  }
  if (std::filesystem::is_directory(out)) throw InputError("--out " + out + ": is a folder");
  WriteRunReport(options.run_dir, out);
  return kExitOk;
}

}  // namespace nodlab::cli
