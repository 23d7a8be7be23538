// The trajectory metrics against answers known by construction: a straight line with a linear
// sideways drift and one with a scale error, a square loop flown with a constant yaw-rate error,
// an estimate that is the ground truth under a rigid transform, and estimates between the ground
// truth's samples.
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <functional>

#include "metrics/pose_matching.h"
#include "metrics/trajectory_error.h"
#include "metrics/trajectory_metrics.h"

using namespace nodlab;
using Catch::Matchers::Contains;
using metrics::StampedPose;
using metrics::Trajectory;

namespace {

Eigen::Quaterniond Yaw(double yaw_rad) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
}

// Samples pose(t) at t0, t0 + 1/rate, ... up to t1. Times are k / rate, so a 4 Hz trajectory's
// times are exactly some of a 200 Hz one's.
Trajectory Sampled(const std::string& name, double t0_s, double t1_s, double rate_hz,
                   const std::function<StampedPose(double)>& pose) {
  Trajectory t;
  t.source = name;
  const long first = std::lround(t0_s * rate_hz), last = std::lround(t1_s * rate_hz);
  for (long k = first; k <= last; ++k) {
    StampedPose p = pose(static_cast<double>(k) / rate_hz);
    p.t_s = static_cast<double>(k) / rate_hz;
    t.poses.push_back(p);
  }
  return t;
}

StampedPose At(const Eigen::Vector3d& p, double yaw_rad = 0.0) {
  StampedPose pose;
  pose.p_world_m = p;
  pose.q_world_body = Yaw(yaw_rad);
  return pose;
}

// 100 m along x at 1 m/s: ground truth at 200 Hz.
Trajectory StraightLine() {
  return Sampled("gt", 0, 100, 200, [](double t) { return At({t, 0, 0}); });
}

metrics::MetricsConfig Environment(const std::string& environment) {
  metrics::MetricsConfig config;
  config.environment = environment;
  return config;
}

}  // namespace

TEST_CASE("a 1 m sideways drift over a 100 m line is 1% drift, 1% RPE, known ATE") {
  const Trajectory gt = StraightLine();
  const Trajectory est = Sampled("est", 0, 100, 4, [](double t) { return At({t, 0.01 * t, 0}); });
  const metrics::TrajectoryMetrics m = metrics::ComputeTrajectoryMetrics(gt, est, {});
  CHECK(m.matched_poses == 401);
  CHECK(m.path_length_m == Approx(100.0).epsilon(1e-12));
  CHECK(m.end_error_m == Approx(1.0).epsilon(1e-12));
  REQUIRE(m.loop_closure_drift_pct);
  CHECK(*m.loop_closure_drift_pct == Approx(1.0).epsilon(1e-12));
  CHECK(m.drift_target_pct == 1.0);
  CHECK(m.yaw_drift_deg == Approx(0.0).margin(1e-12));
  // e_k = k / N metres at pose k of N + 1: RMS = sqrt(sum k^2 / N^2 / (N + 1)) = sqrt((2N+1)/6N).
  const double n = 400;
  CHECK(m.ate_rmse_m == Approx(std::sqrt((2 * n + 1) / (6 * n))).epsilon(1e-9));
  // Aligned, the estimate's slanted line lies on the truth's, stretched by s = sqrt(1 + 0.01^2):
  // what is left is (s - 1)(x - 50), whose RMS over x = 0, 0.25, ... 100 is (s - 1) sqrt(837.5).
  CHECK(m.ate_rmse_aligned_m ==
        Approx((std::sqrt(1 + 1e-4) - 1) * std::sqrt((401.0 * 401.0 - 1) / 12 * 0.0625))
            .epsilon(1e-6));
  // Every segment is off sideways by 1% of its length and not at all in rotation.
  REQUIRE(m.rpe_trans_pct);
  CHECK(*m.rpe_trans_pct == Approx(1.0).epsilon(1e-9));
  CHECK(*m.rpe_rot_deg_per_m == Approx(0.0).margin(1e-9));
  REQUIRE(m.segments.size() == 5);
  for (size_t k = 0; k < 5; ++k) {
    const double length = 10.0 * static_cast<double>(k + 1);
    CHECK(m.segments[k].length_m == length);
    CHECK(m.segments[k].trans_pct == Approx(1.0).epsilon(1e-9));
    CHECK(m.segments[k].count == static_cast<int>((100 - length) / 0.25) + 1);
  }
  CHECK(m.flight.max_speed_mps == Approx(1.0).epsilon(1e-9));
  CHECK(m.flight.max_turn_rate_radps == Approx(0.0).margin(1e-9));
  // The report's series: error grows with distance, 1 cm per metre.
  REQUIRE(m.error_vs_distance.distance_m.size() == 401);
  CHECK(m.error_vs_distance.distance_m[200] == Approx(50.0).epsilon(1e-12));
  CHECK(m.error_vs_distance.error_m[200] == Approx(0.5).epsilon(1e-9));
}

TEST_CASE("the drift target is 1% indoors and 2.5% outdoors") {
  const Trajectory gt = StraightLine();
  const Trajectory est = Sampled("est", 0, 100, 4, [](double t) { return At({t, 0.015 * t, 0}); });
  const metrics::TrajectoryMetrics indoor =
      metrics::ComputeTrajectoryMetrics(gt, est, Environment("indoor"));
  const metrics::TrajectoryMetrics outdoor =
      metrics::ComputeTrajectoryMetrics(gt, est, Environment("outdoor"));
  CHECK(*indoor.loop_closure_drift_pct == Approx(1.5));
  CHECK_FALSE(indoor.pass);
  CHECK(outdoor.drift_target_pct == 2.5);
  CHECK(outdoor.pass);
  CHECK_THROWS_AS(metrics::ComputeTrajectoryMetrics(gt, est, Environment("moon")),
                  std::invalid_argument);
}

TEST_CASE("RPE on a line with a 2% scale error is 2% on every segment length") {
  const Trajectory gt = StraightLine();
  const Trajectory est = Sampled("est", 0, 100, 4, [](double t) { return At({1.02 * t, 0, 0}); });
  const metrics::TrajectoryMetrics m = metrics::ComputeTrajectoryMetrics(gt, est, {});
  CHECK(*m.rpe_trans_pct == Approx(2.0).epsilon(1e-9));
  for (const metrics::SegmentError& s : m.segments) CHECK(s.trans_pct == Approx(2.0).epsilon(1e-9));
  CHECK(m.end_error_m == Approx(2.0).epsilon(1e-9));
  CHECK(*m.loop_closure_drift_pct == Approx(2.0).epsilon(1e-9));
  CHECK_FALSE(m.pass);
}

TEST_CASE("a square loop flown with a constant yaw-rate error: yaw drift, end error, RPE") {
  // 10 m sides at 1 m/s, heading along each side, turning on the spot at the corners; the first
  // side points so that the last points at 179.4 deg and the estimate's heading crosses 180.
  const double v = 1.0, side_s = 10.0, eps_radps = 0.002;
  const double heading0 = -M_PI / 2 - 0.01;
  auto heading = [&](double t) {
    return heading0 + M_PI / 2 * std::min(3.0, std::floor(t / side_s));
  };
  auto velocity = [&](double t) {
    return Eigen::Vector3d(v * std::cos(heading(t)), v * std::sin(heading(t)), 0);
  };
  // Ground truth: the exact square. Estimate: dead reckoning of the true velocity turned by the
  // growing yaw error eps t, integrated numerically at 10 kHz (midpoint rule).
  Eigen::Vector3d corner(0, 0, 0), p_est(0, 0, 0);
  std::vector<Eigen::Vector3d> corners = {corner};
  for (int k = 0; k < 4; ++k) corners.push_back(corners.back() + side_s * velocity(k * side_s + 1));
  const Trajectory gt = Sampled("gt", 0, 40, 200, [&](double t) {
    const int k = std::min(3, static_cast<int>(std::floor(t / side_s)));
    return At(corners[k] + (t - k * side_s) * velocity(t), heading(t));
  });
  std::vector<Eigen::Vector3d> est_positions = {p_est};
  const double dt = 1e-4;
  for (int i = 0; i < 400000; ++i) {
    const double t_mid = (i + 0.5) * dt;
    p_est += dt * (Yaw(eps_radps * t_mid) * velocity(t_mid));
    if ((i + 1) % 2500 == 0) est_positions.push_back(p_est);  // every 0.25 s
  }
  const Trajectory est = Sampled("est", 0, 40, 4, [&](double t) {
    return At(est_positions[std::lround(t * 4)], heading(t) + eps_radps * t);
  });
  const metrics::TrajectoryMetrics m = metrics::ComputeTrajectoryMetrics(gt, est, {});

  // By hand, in the complex plane: side k contributes
  // v e^{i theta_k} integral over [k tau, (k+1) tau] of e^{i eps t} dt.
  std::complex<double> end(0, 0);
  const std::complex<double> i(0, 1);
  for (int k = 0; k < 4; ++k) {
    end += v * std::exp(i * (heading0 + k * M_PI / 2)) *
           (std::exp(i * eps_radps * ((k + 1) * side_s)) - std::exp(i * eps_radps * (k * side_s))) /
           (i * eps_radps);
  }
  CHECK(m.path_length_m == Approx(40.0).epsilon(1e-9));
  CHECK(m.end_error_m == Approx(std::abs(end)).epsilon(1e-6));
  CHECK(*m.loop_closure_drift_pct == Approx(100 * std::abs(end) / 40).epsilon(1e-6));
  CHECK(m.yaw_drift_deg == Approx(eps_radps * 40 * 180 / M_PI).epsilon(1e-9));
  // Each segment's rotation error is eps dt over v dt metres: eps / v rad/m, whatever its length.
  CHECK(*m.rpe_rot_deg_per_m == Approx(eps_radps / v * 180 / M_PI).epsilon(1e-6));
  // 40 m of path is short of 2 x 50 m: the lengths shrink to 4, 8, ... 20 m.
  REQUIRE(m.segments.size() == 5);
  for (size_t k = 0; k < 5; ++k) CHECK(m.segments[k].length_m == Approx(4.0 * (k + 1)));
}

TEST_CASE("an estimate that is the truth under a rigid transform: aligned ATE 0, unaligned known") {
  // A climbing, weaving circle of 5 m radius at 0.2 rad/s, facing along it.
  const double radius = 5.0, w = 0.2;
  auto circle = [&](double t) {
    return At({radius * std::cos(w * t), radius * std::sin(w * t), 1.5 + 0.5 * std::sin(0.3 * t)},
              w * t + M_PI / 2);
  };
  const Trajectory gt = Sampled("gt", 0, 60, 200, circle);
  Eigen::Isometry3d T_off = Eigen::Isometry3d::Identity();
  T_off.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  T_off.translation() = Eigen::Vector3d(1, -2, 0.5);
  const Trajectory est = Sampled("est", 0, 60, 4, [&](double t) {
    const Eigen::Isometry3d T = T_off * circle(t).T_world_body();
    StampedPose p;
    p.p_world_m = T.translation();
    p.q_world_body = Eigen::Quaterniond(T.linear());
    return p;
  });
  const metrics::TrajectoryMetrics m = metrics::ComputeTrajectoryMetrics(gt, est, {});
  double sum_sq = 0.0;
  for (const StampedPose& p : est.poses) {
    const Eigen::Vector3d truth = circle(p.t_s).p_world_m;
    sum_sq += (T_off * truth - truth).squaredNorm();
  }
  CHECK(m.ate_rmse_m == Approx(std::sqrt(sum_sq / est.poses.size())).epsilon(1e-9));
  CHECK(m.ate_rmse_aligned_m < 1e-9);
  // The start offset is the whole error: removed, nothing is left.
  CHECK(m.end_error_m < 1e-9);
  CHECK(m.yaw_drift_deg == Approx(0).margin(1e-9));
  CHECK(*m.rpe_trans_pct < 1e-9);
  CHECK(*m.rpe_rot_deg_per_m < 1e-9);
  // Ground-truth figures: horizontal speed r w (the climb is not counted), yaw rate w.
  CHECK(m.flight.max_speed_mps == Approx(radius * w).epsilon(1e-6));
  CHECK(m.flight.max_turn_rate_radps == Approx(w).epsilon(1e-6));
}

TEST_CASE("a pose between samples: position linear, orientation slerp, nothing outside") {
  Trajectory t;
  t.poses = {At({0, 0, 0}, 0), At({2, 4, 6}, M_PI / 2)};
  t.poses[1].t_s = 2.0;
  const std::optional<StampedPose> mid = metrics::InterpolatePose(t, 0.5);
  REQUIRE(mid);
  CHECK(mid->t_s == 0.5);
  CHECK((mid->p_world_m - Eigen::Vector3d(0.5, 1, 1.5)).norm() < 1e-12);
  CHECK(mid->q_world_body.angularDistance(Yaw(M_PI / 8)) < 1e-12);
  CHECK(metrics::InterpolatePose(t, 2.0)->p_world_m.x() == 2.0);
  CHECK_FALSE(metrics::InterpolatePose(t, -1e-9));
  CHECK_FALSE(metrics::InterpolatePose(t, 2.0 + 1e-9));
}

TEST_CASE("estimate times between ground-truth samples match the interpolated truth") {
  // On a circle at 0.2 rad/s, the straight line between 5 ms samples is off the arc by
  // r (1 - cos(w dt / 2)) = 0.6 um: the interpolated truth is the analytic one.
  const double radius = 5.0, w = 0.2;
  auto circle = [&](double t) {
    return At({radius * std::cos(w * t), radius * std::sin(w * t), 1.5}, w * t + M_PI / 2);
  };
  const Trajectory gt = Sampled("gt", 0, 30, 200, circle);
  Trajectory est;
  est.source = "est";
  // Starting before the truth and ending after it: those poses are not matched.
  for (double t = -1.0013; t < 31; t += 0.25) {
    StampedPose p = circle(t);
    p.t_s = t;
    est.poses.push_back(p);
  }
  const metrics::MatchedTrajectories matched = metrics::MatchByTime(gt, est);
  REQUIRE(matched.poses.size() == 120);  // t = 0.2487 ... 29.9987
  CHECK(matched.poses.front().t_s == Approx(0.2487));
  const metrics::TrajectoryMetrics m = metrics::ComputeTrajectoryMetrics(gt, est, {});
  CHECK(m.ate_rmse_m < 1e-6);
  CHECK(std::abs(m.yaw_drift_deg) < 1e-6);
  // The path between the first and last matched times, along the arc.
  CHECK(m.path_length_m == Approx(radius * w * (29.9987 - 0.2487)).epsilon(1e-6));
}

TEST_CASE("trajectories that cannot be compared throw, naming both files") {
  const Trajectory gt = Sampled("gt.tum", 0, 10, 200, [](double t) { return At({t, 0, 0}); });
  const Trajectory late = Sampled("est.tum", 20, 30, 4, [](double t) { return At({t, 0, 0}); });
  CHECK_THROWS_WITH(metrics::ComputeTrajectoryMetrics(gt, late, {}),
                    Contains("est.tum against gt.tum: the time spans do not overlap"));
  const Trajectory one = Sampled("est.tum", 10, 12, 4, [](double t) { return At({t, 0, 0}); });
  CHECK_THROWS_AS(metrics::ComputeTrajectoryMetrics(gt, one, {}), metrics::TrajectoryError);
  CHECK_THROWS_WITH(metrics::ComputeTrajectoryMetrics(gt, one, {}),
                    Contains("est.tum against gt.tum: 1 estimate pose(s) within"));
}

TEST_CASE("a hover has no drift figure and no relative error, and does not pass") {
  const Trajectory gt = Sampled("gt", 0, 10, 200, [](double) { return At({1, 2, 1.5}); });
  const Trajectory est = Sampled("est", 0, 10, 4, [](double) { return At({1, 2.1, 1.5}); });
  const metrics::TrajectoryMetrics m = metrics::ComputeTrajectoryMetrics(gt, est, {});
  CHECK_FALSE(m.loop_closure_drift_pct);
  CHECK_FALSE(m.rpe_trans_pct);
  CHECK_FALSE(m.pass);
  CHECK(m.ate_rmse_m == Approx(0.1));
  CHECK(m.end_error_m == Approx(0.0).margin(1e-12));  // the offset was there from the start
}

TEST_CASE("segment lengths shrink in proportion on paths shorter than twice the longest") {
  const std::vector<double> base = {10, 20, 30, 40, 50};
  CHECK(metrics::SegmentLengths(base, 119, 2) == base);
  CHECK(metrics::SegmentLengths(base, 100, 2) == base);
  const std::vector<double> short_path = metrics::SegmentLengths(base, 30, 2);
  REQUIRE(short_path.size() == 5);
  CHECK(short_path.front() == Approx(3));
  CHECK(short_path.back() == Approx(15));
}
