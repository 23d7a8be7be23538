#include "metrics/metrics_json.h"

#include <nlohmann/json.hpp>

#include "metrics/metrics_keys.h"

namespace nodlab::metrics {
namespace {

nlohmann::json Optional(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json SegmentsJson(const std::vector<SegmentError>& segments) {
  nlohmann::json rows = nlohmann::json::array();
  for (const SegmentError& s : segments) {
    rows.push_back({{keys::kSegmentLengthM, s.length_m},
                    {keys::kSegmentTransPct, s.trans_pct},
                    {keys::kSegmentRotDegPerM, s.rot_deg_per_m},
                    {keys::kSegmentCount, s.count}});
  }
  return rows;
}

void AddFlight(const FlightFigures& f, nlohmann::json* j) {
  (*j)[keys::kMaxSpeedMps] = f.max_speed_mps;
  (*j)[keys::kMaxTurnRateRadps] = f.max_turn_rate_radps;
}

}  // namespace

nlohmann::json TrajectoryMetricsJson(const TrajectoryMetrics& m) {
  nlohmann::json j = {
      {keys::kEnvironment, m.environment},
      {keys::kMatchedPoses, m.matched_poses},
      {keys::kTStartS, m.t_start_s},
      {keys::kTEndS, m.t_end_s},
      {keys::kPathLengthM, m.path_length_m},
      {keys::kEndErrorM, m.end_error_m},
      {keys::kLoopClosureDriftPct, Optional(m.loop_closure_drift_pct)},
      {keys::kDriftTargetPct, m.drift_target_pct},
      {keys::kPass, m.pass},
      {keys::kAteRmseM, m.ate_rmse_m},
      {keys::kAteRmseAlignedM, m.ate_rmse_aligned_m},
      {keys::kRpeTransPct, Optional(m.rpe_trans_pct)},
      {keys::kRpeRotDegPerM, Optional(m.rpe_rot_deg_per_m)},
      {keys::kYawDriftDeg, m.yaw_drift_deg},
      {keys::kSegments, SegmentsJson(m.segments)},
      {keys::kErrorVsDistance,
       {{keys::kDistanceM, m.error_vs_distance.distance_m},
        {keys::kErrorM, m.error_vs_distance.error_m}}},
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
  j[keys::kEnvironment] = m.environment;
  j[keys::kDriftTargetPct] = m.drift_target_pct;
  j[keys::kMapErrorMeanM] = Optional(m.map.map_error_mean_m);
  j[keys::kMapErrorP95M] = Optional(m.map.map_error_p95_m);
  j[keys::kOctomapPrecision] = Optional(m.map.octomap_precision);
  j[keys::kOctomapRecall] = Optional(m.map.octomap_recall);
  j[keys::kSimTimeS] = m.cost.sim_time_s;
  j[keys::kWallTimeS] = m.cost.wall_time_s;
  j[keys::kRealtimeFactor] = m.cost.realtime_factor;
  j[keys::kSlamCpuS] = Optional(m.cost.slam_cpu_s);
  j[keys::kPeakRssMb] = m.cost.peak_rss_mb;
  return j;
}

const std::vector<std::string>& RunCostVaryingKeys() {
  static const std::vector<std::string> varying = {keys::kWallTimeS, keys::kRealtimeFactor,
                                                   keys::kSlamCpuS, keys::kPeakRssMb};
  return varying;
}

}  // namespace nodlab::metrics
