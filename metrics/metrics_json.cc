#include "metrics/metrics_json.h"

#include <nlohmann/json.hpp>

namespace nodlab::metrics {
namespace {

nlohmann::json Optional(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json SegmentsJson(const std::vector<SegmentError>& segments) {
  nlohmann::json rows = nlohmann::json::array();
  for (const SegmentError& s : segments) {
    rows.push_back({{"length_m", s.length_m},
                    {"trans_pct", s.trans_pct},
                    {"rot_deg_per_m", s.rot_deg_per_m},
                    {"count", s.count}});
  }
  return rows;
}

void AddFlight(const FlightFigures& f, nlohmann::json* j) {
  (*j)["max_speed_mps"] = f.max_speed_mps;
  (*j)["max_turn_rate_radps"] = f.max_turn_rate_radps;
}

}  // namespace

nlohmann::json TrajectoryMetricsJson(const TrajectoryMetrics& m) {
  nlohmann::json j = {
      {"environment", m.environment},
      {"matched_poses", m.matched_poses},
      {"t_start_s", m.t_start_s},
      {"t_end_s", m.t_end_s},
      {"path_length_m", m.path_length_m},
      {"end_error_m", m.end_error_m},
      {"loop_closure_drift_pct", Optional(m.loop_closure_drift_pct)},
      {"drift_target_pct", m.drift_target_pct},
      {"pass", m.pass},
      {"ate_rmse_m", m.ate_rmse_m},
      {"ate_rmse_aligned_m", m.ate_rmse_aligned_m},
      {"rpe_trans_pct", Optional(m.rpe_trans_pct)},
      {"rpe_rot_deg_per_m", Optional(m.rpe_rot_deg_per_m)},
      {"yaw_drift_deg", m.yaw_drift_deg},
      {"segments", SegmentsJson(m.segments)},
      {"error_vs_distance",
       {{"distance_m", m.error_vs_distance.distance_m}, {"error_m", m.error_vs_distance.error_m}}},
  };
  AddFlight(m.flight, &j);
  return j;
}

nlohmann::json RunMetricsJson(const RunMetrics& m) {
  nlohmann::json j;
  if (m.trajectory) {
    j = TrajectoryMetricsJson(*m.trajectory);
  } else {
    j = TrajectoryMetricsJson(TrajectoryMetrics{});
    for (auto& item : j.items()) item.value() = nullptr;
    if (m.flight) AddFlight(*m.flight, &j);
  }
  j["environment"] = m.environment;
  j["drift_target_pct"] = m.drift_target_pct;
  j["map_error_mean_m"] = Optional(m.map.map_error_mean_m);
  j["map_error_p95_m"] = Optional(m.map.map_error_p95_m);
  j["octomap_precision"] = Optional(m.map.octomap_precision);
  j["octomap_recall"] = Optional(m.map.octomap_recall);
  j["sim_time_s"] = m.cost.sim_time_s;
  j["wall_time_s"] = m.cost.wall_time_s;
  j["realtime_factor"] = m.cost.realtime_factor;
  j["slam_cpu_s"] = Optional(m.cost.slam_cpu_s);
  j["peak_rss_mb"] = m.cost.peak_rss_mb;
  return j;
}

const std::vector<std::string>& RunCostVaryingKeys() {
  static const std::vector<std::string> keys = {"wall_time_s", "realtime_factor", "slam_cpu_s",
                                                "peak_rss_mb"};
  return keys;
}

}  // namespace nodlab::metrics
