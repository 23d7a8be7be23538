// Turns a scenario file and command-line overrides into a simulation ready to step, or into a
// one-line error naming the file, key and line. Shared by `nodlab run` and `nodlab bench`.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenarios/scenario.h"
#include "sim/simulation.h"
#include "sim/world_model.h"

namespace nodlab::cli {

enum ExitCode {
  kExitOk = 0,
  kExitInternal = 1,
  kExitBadInput = 2,
  kExitRunFailed = 3,
  kExitGateFailed = 4,  // `nodlab metrics --gate`: the drift missed its target
};

// Bad input from the user: print the message, exit with kExitBadInput.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PreparedRun {
  scenario::Scenario scenario;
  std::unique_ptr<sim::WorldModel> world;
  std::unique_ptr<sim::Simulation> simulation;
};

// An empty path means the default scenario, scenarios/indoor_loop.yaml. Throws InputError.
PreparedRun PrepareRun(const std::string& scenario_path, const std::vector<std::string>& overrides);

}  // namespace nodlab::cli
