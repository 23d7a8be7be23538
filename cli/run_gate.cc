#include "cli/run_gate.h"

#include <cstdio>
#include <optional>

namespace nodlab::cli {
namespace {

std::string Format(const char* fmt, double a, double b = 0.0) {
  char text[160];
  std::snprintf(text, sizeof(text), fmt, a, b);
  return text;
}

// A budget of 0 is none; a figure that is absent misses a budget that is set.
void Check(double budget, const std::optional<double>& figure, const char* name, const char* unit,
           std::vector<std::string>* failures) {
  if (budget <= 0.0) return;
  if (!figure) {
    failures->push_back(std::string(name) + " not scored");
  } else if (!(*figure <= budget)) {
    failures->push_back(std::string(name) + Format(" %.3f", *figure) + unit +
                        Format(" > %.3f", budget) + unit);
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
  add(gate.max_drift_pct, Format("drift <= %.3f%%", gate.max_drift_pct));
  add(gate.max_ate_m, Format("ATE <= %.3f m", gate.max_ate_m));
  add(gate.max_map_error_p95_m, Format("map error p95 <= %.3f m", gate.max_map_error_p95_m));
  return out;
}

}  // namespace nodlab::cli
