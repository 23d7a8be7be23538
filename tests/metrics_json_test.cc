// metrics.json read back (metrics::RunMetricsFromJson) against the RunMetrics that wrote it
// (RunMetricsJson): every field the same after the round trip through the file's text, absent
// parts absent, and a missing or mistyped key named.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "metrics/metrics_json.h"

using namespace nodlab;
using metrics::RunMetrics;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Figures whose decimal forms are long, so that a lossy print or parse shows.
RunMetrics FullRun() {
  RunMetrics m;
  m.environment = "outdoor";
  m.drift_target_pct = 2.5;
  metrics::TrajectoryMetrics t;
  t.environment = m.environment;
  t.drift_target_pct = m.drift_target_pct;
  t.matched_poses = 481;
  t.t_start_s = 0.1 + 0.2;
  t.t_end_s = 120.0 / 7.0;
  t.path_length_m = 119.27000000000001;
  t.end_error_m = 1.0 / 3.0;
  t.yaw_drift_deg = -179.99999999;
  t.loop_closure_drift_pct = 100.0 * t.end_error_m / t.path_length_m;
  t.pass = true;
  t.ate_rmse_m = 0.18312345678901234;
  t.ate_rmse_aligned_m = kNaN;  // not computed: null in the file
  t.rpe_trans_pct = 1.1e-7;
  t.rpe_rot_deg_per_m = std::nullopt;
  t.segments = {{10.0, 2.0 / 3.0, 0.0123456789, 12}, {20.0, kNaN, 5e-300, 1}};
  t.flight = {1.1399999999999999, 1.0999999999999999};
  t.error_vs_distance = {{0.0, 0.25, 17.4}, {0.0, 1e-9, 0.12345678901234567}};
  m.trajectory = t;
  m.flight = t.flight;
  m.map = {0.066123456789, 0.2262, std::nullopt, 0.6907};
  m.cost = {45.7, 27.900000000000002, 1.638, 3.2, 140.5};
  return m;
}

// NaN (a null figure) equals NaN here.
bool Same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }
bool Same(const std::optional<double>& a, const std::optional<double>& b) {
  return a.has_value() == b.has_value() && (!a || Same(*a, *b));
}
bool Same(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (!Same(a[i], b[i])) return false;
  }
  return true;
}

void CheckSameFlight(const metrics::FlightFigures& a, const metrics::FlightFigures& b) {
  CHECK(Same(a.max_speed_mps, b.max_speed_mps));
  CHECK(Same(a.max_turn_rate_radps, b.max_turn_rate_radps));
}

void CheckSameTrajectory(const metrics::TrajectoryMetrics& a, const metrics::TrajectoryMetrics& b) {
  CHECK(a.environment == b.environment);
  CHECK(a.matched_poses == b.matched_poses);
  CHECK(Same(a.t_start_s, b.t_start_s));
  CHECK(Same(a.t_end_s, b.t_end_s));
  CHECK(Same(a.path_length_m, b.path_length_m));
  CHECK(Same(a.end_error_m, b.end_error_m));
  CHECK(Same(a.yaw_drift_deg, b.yaw_drift_deg));
  CHECK(Same(a.loop_closure_drift_pct, b.loop_closure_drift_pct));
  CHECK(Same(a.drift_target_pct, b.drift_target_pct));
  CHECK(a.pass == b.pass);
  CHECK(Same(a.ate_rmse_m, b.ate_rmse_m));
  CHECK(Same(a.ate_rmse_aligned_m, b.ate_rmse_aligned_m));
  CHECK(Same(a.rpe_trans_pct, b.rpe_trans_pct));
  CHECK(Same(a.rpe_rot_deg_per_m, b.rpe_rot_deg_per_m));
  REQUIRE(a.segments.size() == b.segments.size());
  for (size_t i = 0; i < a.segments.size(); ++i) {
    CHECK(Same(a.segments[i].length_m, b.segments[i].length_m));
    CHECK(Same(a.segments[i].trans_pct, b.segments[i].trans_pct));
    CHECK(Same(a.segments[i].rot_deg_per_m, b.segments[i].rot_deg_per_m));
    CHECK(a.segments[i].count == b.segments[i].count);
  }
  CheckSameFlight(a.flight, b.flight);
  CHECK(Same(a.error_vs_distance.distance_m, b.error_vs_distance.distance_m));
  CHECK(Same(a.error_vs_distance.error_m, b.error_vs_distance.error_m));
}

void CheckSame(const RunMetrics& a, const RunMetrics& b) {
  CHECK(a.environment == b.environment);
  CHECK(Same(a.drift_target_pct, b.drift_target_pct));
  REQUIRE(a.trajectory.has_value() == b.trajectory.has_value());
  if (a.trajectory) CheckSameTrajectory(*a.trajectory, *b.trajectory);
  REQUIRE(a.flight.has_value() == b.flight.has_value());
  if (a.flight) CheckSameFlight(*a.flight, *b.flight);
  CHECK(Same(a.map.map_error_mean_m, b.map.map_error_mean_m));
  CHECK(Same(a.map.map_error_p95_m, b.map.map_error_p95_m));
  CHECK(Same(a.map.octomap_precision, b.map.octomap_precision));
  CHECK(Same(a.map.octomap_recall, b.map.octomap_recall));
  CHECK(Same(a.cost.sim_time_s, b.cost.sim_time_s));
  CHECK(Same(a.cost.wall_time_s, b.cost.wall_time_s));
  CHECK(Same(a.cost.realtime_factor, b.cost.realtime_factor));
  CHECK(Same(a.cost.slam_cpu_s, b.cost.slam_cpu_s));
  CHECK(Same(a.cost.peak_rss_mb, b.cost.peak_rss_mb));
}

// As the file holds it: written, printed as text, parsed, read.
RunMetrics ThroughFile(const RunMetrics& m) {
  return metrics::RunMetricsFromJson(nlohmann::json::parse(metrics::RunMetricsJson(m).dump(2)));
}

std::string ErrorOf(const nlohmann::json& j) {
  try {
    metrics::RunMetricsFromJson(j);
  } catch (const metrics::MetricsJsonError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("metrics.json reads back to the RunMetrics that wrote it, field by field") {
  const RunMetrics m = FullRun();
  const nlohmann::json j = metrics::RunMetricsJson(m);
  REQUIRE(j.at("ate_rmse_aligned_m").is_number());                            // NaN in memory ...
  CHECK(nlohmann::json::parse(j.dump()).at("ate_rmse_aligned_m").is_null());  // ... null in text
  CheckSame(ThroughFile(m), m);
  // Written again, the same text.
  CHECK(metrics::RunMetricsJson(ThroughFile(m)).dump(2) == j.dump(2));
}

TEST_CASE("a run without a trajectory, or without a ground truth, reads back without them") {
  RunMetrics slam_off = FullRun();
  slam_off.trajectory.reset();
  slam_off.map = {};
  slam_off.cost.slam_cpu_s.reset();
  const RunMetrics back = ThroughFile(slam_off);
  CHECK(!back.trajectory);
  REQUIRE(back.flight);
  CheckSame(back, slam_off);

  RunMetrics unread = slam_off;
  unread.flight.reset();
  CheckSame(ThroughFile(unread), unread);
  CHECK(!ThroughFile(unread).flight);
}

TEST_CASE("a missing key or a key of the wrong type is named") {
  const nlohmann::json good = metrics::RunMetricsJson(FullRun());
  auto with = [&](const auto& change) {
    nlohmann::json j = good;
    change(j);
    return ErrorOf(j);
  };
  CHECK(ErrorOf(good) == "no error");
  CHECK(with([](nlohmann::json& j) { j.erase("octomap_recall"); }) == "octomap_recall: missing");
  CHECK(with([](nlohmann::json& j) { j.erase("t_end_s"); }) == "t_end_s: missing");
  CHECK(with([](nlohmann::json& j) { j["matched_poses"] = "many"; }) ==
        "matched_poses: expected a whole number");
  CHECK(with([](nlohmann::json& j) { j["ate_rmse_m"] = "0.18"; }) ==
        "ate_rmse_m: expected a number or null");
  CHECK(with([](nlohmann::json& j) { j["pass"] = 1; }) == "pass: expected true or false");
  CHECK(with([](nlohmann::json& j) { j["environment"] = nullptr; }) ==
        "environment: expected a string");
  CHECK(with([](nlohmann::json& j) { j["segments"][1]["count"] = 2.5; }) ==
        "segments[1].count: expected a whole number");
  CHECK(with([](nlohmann::json& j) { j["segments"][0].erase("length_m"); }) ==
        "segments[0].length_m: missing");
  CHECK(with([](nlohmann::json& j) { j["segments"] = 3; }) == "segments: expected an array");
  CHECK(with([](nlohmann::json& j) { j["error_vs_distance"]["error_m"][2] = "x"; }) ==
        "error_vs_distance.error_m[2]: expected a number or null");
  CHECK(with([](nlohmann::json& j) { j["error_vs_distance"]["error_m"].push_back(1.0); }) ==
        "error_vs_distance: distance_m and error_m differ in length");
  CHECK(ErrorOf(nlohmann::json::array()) == "metrics: expected an object");
}
