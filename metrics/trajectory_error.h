// The error the metrics library throws for trajectories (metrics.json read back has its own,
// MetricsJsonError): a trajectory file that cannot be read, or two trajectories that cannot be
// compared. Its message is one line naming the file (and line), for
// the command line to print as it is (exit code 2).
#pragma once

#include <stdexcept>

namespace nodlab::metrics {

class TrajectoryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace nodlab::metrics
