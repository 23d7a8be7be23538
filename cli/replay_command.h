// `nodlab replay`: the SLAM core run again on a recorded sensor log (`nodlab run --record`'s
// sensors.nlog, io/sensor_log_format.h), with the recorded settings or others (`--set
// slam.KEY=VALUE`), without the simulator. It writes the SLAM's files (estimate.tum, slam.json,
// map.pcd, map.bt), and scores them against a ground truth as `nodlab run` does.
#pragma once

#include <string>
#include <vector>

namespace nodlab::cli {

struct ReplayOptions {
  std::string log_path;
  std::string out_dir;     // empty: replay/ beside the log
  std::string truth_path;  // empty: ground_truth.tum beside the log, when there is one
  // KEY=VALUE: slam.*, output.octomap_*, gate.* and environment; the rest was recorded.
  std::vector<std::string> overrides;
};

// Returns the process exit code: 0; 2 for bad input (a corrupt log names the byte), with nothing
// written; 3 when the log stops early (a recording cut short) or a signal stops the replay, with
// the files of what was replayed; 4 when the scenario's gate is missed.
int ReplayLog(const ReplayOptions& options);

}  // namespace nodlab::cli
