// `nodlab run`: flies a scenario and writes the run's files to its output folder.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace nodlab::cli {

struct RunOptions {
  std::string scenario_path;  // empty: scenarios/indoor_loop.yaml
  std::string out_dir;        // empty: runs/<scenario name>
  std::optional<uint64_t> seed;
  std::optional<double> speed_mps;
  std::optional<double> turn_rate_radps;
  bool export_sensors = false;         // --export: output.export=true
  bool record_sensors = false;         // --record: output.record=true
  std::vector<std::string> overrides;  // KEY=VALUE, applied after the options above
};

// Returns the process exit code; prints errors as one line on stderr.
int RunScenario(const RunOptions& options);

// The scenario overrides that the convenience flags stand for, then the --set ones.
std::vector<std::string> CollectOverrides(const RunOptions& options);

}  // namespace nodlab::cli
