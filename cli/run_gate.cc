#include "cli/run_gate.h"

#include <cstdio>
#include <optional>

#include "cli/prepared_run.h"

namespace nodlab::cli {
namespace {

// A budget of 0 is none; a figure that is absent misses a budget that is set.
void Check(double budget, const std::optional<double>& figure, const char* name, const char* unit,
           std::vector<std::string>* failures) {
  if (budget <= 0.0) return;
  if (!figure) {
    failures->push_back(std::string(name) + " not scored");
  } else if (!(*figure <= budget)) {
    char line[160];
    std::snprintf(line, sizeof(line), "%s %.3f%s > %.3f%s", name, *figure, unit, budget, unit);
    failures->push_back(line);
  }
}

}  // namespace

std::vector<std::string> GateFailures(const scenario::GateConfig& gate,
                                      const metrics::RunMetrics& scored) {
  std::vector<std::string> failures;
  const auto& t = scored.trajectory;
  Check(gate.max_drift_pct, t ? t->loop_closure_drift_pct : std::nullopt, "loop-closure drift", "%",
        &failures);
  Check(gate.max_ate_m, t ? std::optional<double>(t->ate_rmse_m) : std::nullopt, "ATE RMSE", " m",
        &failures);
  Check(gate.max_map_error_p95_m, scored.map.map_error_p95_m, "map error p95", " m", &failures);
  return failures;
}

std::string GateSummary(const scenario::GateConfig& gate) {
  std::string out;
  const auto add = [&](double budget, const std::string& text) {
    if (budget <= 0.0) return;
    if (!out.empty()) out += ", ";
    out += text;
  };
  char text[64];
  std::snprintf(text, sizeof(text), "drift <= %.3f%%", gate.max_drift_pct);
  add(gate.max_drift_pct, text);
  std::snprintf(text, sizeof(text), "ATE <= %.3f m", gate.max_ate_m);
  add(gate.max_ate_m, text);
  std::snprintf(text, sizeof(text), "map error p95 <= %.3f m", gate.max_map_error_p95_m);
  add(gate.max_map_error_p95_m, text);
  return out;
}

int CheckGate(const char* command, const scenario::GateConfig& gate,
              const metrics::RunMetrics& scored) {
  if (!gate.any()) return kExitOk;
  const std::vector<std::string> failures = GateFailures(gate, scored);
  if (failures.empty()) {
    std::printf("  gate: PASS (%s)\n", GateSummary(gate).c_str());
    return kExitOk;
  }
  for (const std::string& f : failures) std::fprintf(stderr, "%s: gate: %s\n", command, f.c_str());
  return kExitGateFailed;
}

}  // namespace nodlab::cli
