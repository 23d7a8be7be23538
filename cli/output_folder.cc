#include "cli/output_folder.h"

#include <unistd.h>

#include <array>
#include <string>
#include <system_error>

#include "cli/prepared_run.h"

namespace nodlab::cli {
namespace {

namespace fs = std::filesystem;

struct RunOutput {
  const char* name;
  bool is_folder;
};

// Every name `nodlab run` writes in its folder (run_command.cc, slam_session.cc).
constexpr std::array<RunOutput, 12> kRunOutputs = {{{"scenario.yaml", false},
                                                    {"ground_truth.tum", false},
                                                    {"flight.json", false},
                                                    {"timing.json", false},
                                                    {"metrics.json", false},
                                                    {"estimate.tum", false},
                                                    {"slam.json", false},
                                                    {"map.pcd", false},
                                                    {"map.bt", false},
                                                    {"report.html", false},
                                                    {"sensors.nlog", false},
                                                    {"export", true}}};

}  // namespace

void PrepareOutputFolder(const fs::path& out) {
  const std::string where = "--out " + out.string();
  std::error_code error;
  if (fs::exists(out, error) && !fs::is_directory(out, error)) {
    throw InputError(where + ": not a folder");
  }
  fs::create_directories(out, error);
  if (error) throw InputError(where + ": cannot create it: " + error.message());
  if (access(out.c_str(), W_OK | X_OK) != 0) throw InputError(where + ": not writable");
  for (const RunOutput& output : kRunOutputs) {
    const fs::path path = out / output.name;
    const fs::file_status status = fs::symlink_status(path, error);
    if (!fs::exists(status)) continue;
    if (fs::is_directory(status) != output.is_folder) {
      throw InputError(where + ": " + path.string() + " is " +
                       (output.is_folder ? "a file" : "a folder") + ", where the run writes " +
                       (output.is_folder ? "a folder" : "a file"));
    }
    fs::remove_all(path, error);
    if (error)
      throw InputError(where + ": cannot replace " + path.string() + ": " + error.message());
  }
}

}  // namespace nodlab::cli
