#include "metrics/metrics_json.h"

#include <limits>
#include <utility>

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

// One JSON object of metrics.json and its place in the file, so that an error names the key in
// full ("segments[2].count").
class JsonObject {
 public:
  JsonObject(const nlohmann::json& j, std::string path) : j_(j), path_(std::move(path)) {
    if (!j_.is_object()) throw MetricsJsonError(Where() + ": expected an object");
  }

  const nlohmann::json& At(const std::string& key) const {
    const auto it = j_.find(key);
    if (it == j_.end()) throw MetricsJsonError(Name(key) + ": missing");
    return *it;
  }
  std::string Name(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  // A figure: a number, or null for one that could not be computed (a NaN is written as null).
  double Figure(const std::string& key) const { return FigureValue(At(key), Name(key)); }
  std::optional<double> OptionalFigure(const std::string& key) const {
    if (At(key).is_null()) return std::nullopt;
    return Figure(key);
  }
  std::vector<double> Figures(const std::string& key) const {
    const nlohmann::json& array = At(key);
    if (!array.is_array()) throw MetricsJsonError(Name(key) + ": expected an array of numbers");
    std::vector<double> figures;
    for (size_t i = 0; i < array.size(); ++i) {
      figures.push_back(FigureValue(array[i], Name(key) + "[" + std::to_string(i) + "]"));
    }
    return figures;
  }
  int Count(const std::string& key) const {
    const nlohmann::json& v = At(key);
    if (!v.is_number_integer()) throw MetricsJsonError(Name(key) + ": expected a whole number");
    return v.get<int>();
  }
  bool Flag(const std::string& key) const {
    const nlohmann::json& v = At(key);
    if (!v.is_boolean()) throw MetricsJsonError(Name(key) + ": expected true or false");
    return v.get<bool>();
  }
  std::string Text(const std::string& key) const {
    const nlohmann::json& v = At(key);
    if (!v.is_string()) throw MetricsJsonError(Name(key) + ": expected a string");
    return v.get<std::string>();
  }

 private:
  static double FigureValue(const nlohmann::json& v, const std::string& name) {
    if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
    if (!v.is_number()) throw MetricsJsonError(name + ": expected a number or null");
    return v.get<double>();
  }
  std::string Where() const { return path_.empty() ? "metrics" : path_; }

  const nlohmann::json& j_;
  std::string path_;
};

std::vector<SegmentError> SegmentsFromJson(const JsonObject& o) {
  const nlohmann::json& rows = o.At(keys::kSegments);
  if (!rows.is_array()) throw MetricsJsonError(o.Name(keys::kSegments) + ": expected an array");
  std::vector<SegmentError> segments;
  for (size_t i = 0; i < rows.size(); ++i) {
    const JsonObject s(rows[i], o.Name(keys::kSegments) + "[" + std::to_string(i) + "]");
    segments.push_back({s.Figure(keys::kSegmentLengthM), s.Figure(keys::kSegmentTransPct),
                        s.Figure(keys::kSegmentRotDegPerM), s.Count(keys::kSegmentCount)});
  }
  return segments;
}

ErrorSeries ErrorSeriesFromJson(const JsonObject& o) {
  const JsonObject curve(o.At(keys::kErrorVsDistance), o.Name(keys::kErrorVsDistance));
  ErrorSeries series{curve.Figures(keys::kDistanceM), curve.Figures(keys::kErrorM)};
  if (series.distance_m.size() != series.error_m.size()) {
    throw MetricsJsonError(o.Name(keys::kErrorVsDistance) + ": " + keys::kDistanceM + " and " +
                           keys::kErrorM + " differ in length");
  }
  return series;
}

TrajectoryMetrics TrajectoryFromJson(const JsonObject& o, const RunMetrics& run,
                                     const FlightFigures& flight) {
  TrajectoryMetrics t;
  t.environment = run.environment;
  t.drift_target_pct = run.drift_target_pct;
  t.matched_poses = o.Count(keys::kMatchedPoses);
  t.t_start_s = o.Figure(keys::kTStartS);
  t.t_end_s = o.Figure(keys::kTEndS);
  t.path_length_m = o.Figure(keys::kPathLengthM);
  t.end_error_m = o.Figure(keys::kEndErrorM);
  t.yaw_drift_deg = o.Figure(keys::kYawDriftDeg);
  t.loop_closure_drift_pct = o.OptionalFigure(keys::kLoopClosureDriftPct);
  t.pass = o.Flag(keys::kPass);
  t.ate_rmse_m = o.Figure(keys::kAteRmseM);
  t.ate_rmse_aligned_m = o.Figure(keys::kAteRmseAlignedM);
  t.rpe_trans_pct = o.OptionalFigure(keys::kRpeTransPct);
  t.rpe_rot_deg_per_m = o.OptionalFigure(keys::kRpeRotDegPerM);
  t.segments = SegmentsFromJson(o);
  t.flight = flight;
  t.error_vs_distance = ErrorSeriesFromJson(o);
  return t;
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

RunMetrics RunMetricsFromJson(const nlohmann::json& j) {
  const JsonObject o(j, "");
  // Every key RunMetricsJson writes must be there, null or not.
  const nlohmann::json written = RunMetricsJson(RunMetrics{});
  for (const auto& item : written.items()) o.At(item.key());
  RunMetrics m;
  m.environment = o.Text(keys::kEnvironment);
  m.drift_target_pct = o.Figure(keys::kDriftTargetPct);
  const FlightFigures flight = {o.Figure(keys::kMaxSpeedMps), o.Figure(keys::kMaxTurnRateRadps)};
  if (!o.At(keys::kMaxSpeedMps).is_null() || !o.At(keys::kMaxTurnRateRadps).is_null()) {
    m.flight = flight;
  }
  // Without a trajectory every trajectory key is null; with one, matched_poses (a count) never is.
  if (!o.At(keys::kMatchedPoses).is_null()) m.trajectory = TrajectoryFromJson(o, m, flight);
  m.map.map_error_mean_m = o.OptionalFigure(keys::kMapErrorMeanM);
  m.map.map_error_p95_m = o.OptionalFigure(keys::kMapErrorP95M);
  m.map.octomap_precision = o.OptionalFigure(keys::kOctomapPrecision);
  m.map.octomap_recall = o.OptionalFigure(keys::kOctomapRecall);
  m.cost.sim_time_s = o.Figure(keys::kSimTimeS);
  m.cost.wall_time_s = o.Figure(keys::kWallTimeS);
  m.cost.realtime_factor = o.Figure(keys::kRealtimeFactor);
  m.cost.slam_cpu_s = o.OptionalFigure(keys::kSlamCpuS);
  m.cost.peak_rss_mb = o.Figure(keys::kPeakRssMb);
  return m;
}

const std::vector<std::string>& RunCostVaryingKeys() {
  static const std::vector<std::string> varying = {keys::kWallTimeS, keys::kRealtimeFactor,
                                                   keys::kSlamCpuS, keys::kPeakRssMb};
  return varying;
}

}  // namespace nodlab::metrics
