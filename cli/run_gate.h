// A scenario's regression budgets (its `gate:` keys) checked against the run's scores: what CI
// gates on. A budget whose figure could not be scored counts as missed.
#pragma once

#include <string>
#include <vector>

#include "metrics/run_metrics.h"
#include "scenarios/scenario.h"

namespace nodlab::cli {

// One line per missed budget ("loop-closure drift 1.31% > 1.00%"); empty when all are met.
std::vector<std::string> GateFailures(const scenario::GateConfig& gate,
                                      const metrics::RunMetrics& scored);

// The budgets, if any are set, against the scores: prints "gate: PASS (...)" on stdout and
// returns kExitOk, or prints "COMMAND: gate: ..." on stderr per missed budget and returns
// kExitGateFailed.
int CheckGate(const char* command, const scenario::GateConfig& gate,
              const metrics::RunMetrics& scored);

// The budgets set, for the run's summary ("drift <= 1.00%, ATE <= 0.300 m").
std::string GateSummary(const scenario::GateConfig& gate);

}  // namespace nodlab::cli
