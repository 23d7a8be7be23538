// The SLAM front end on synthetic data with known answers: sweep boundaries found in a quantised,
// jittery encoder stream; the servo angle interpolated at the latch instants; scan lines built
// on the airframe without its own parts; eq. (1)'s smoothness picking the corners of a room; and
// an edge before an occlusion boundary placed where its surface's edge is expected.
#include <catch2/catch.hpp>

#include <cmath>
#include <optional>
#include <random>

#include "slam/feature_extractor.h"
#include "slam/scan_line.h"
#include "slam/servo_track.h"
#include "slam/sweep_assembler.h"
#include "slam/sweep_detector.h"
#include "tests/test_support.h"

using namespace nodlab;
using sensors::Ax18a;
using sensors::Utm30lx;

namespace {

// The nod as the servo moves it: a triangle wave between +-90 deg, one sweep per second,
// starting level and rising.
double NodAngle(double t) {
  const double phase = std::fmod(t + 0.5, 2.0);  // 0 at -90 deg, rising
  const double tri = phase < 1.0 ? phase : 2.0 - phase;
  return (tri - 0.5) * M_PI;
}

uint16_t Tick(double angle, double jitter_ticks, std::mt19937_64* rng) {
  std::normal_distribution<double> n(0.0, jitter_ticks);
  const long t = Ax18a::kCentreTick + std::lround(angle / Ax18a::kRadPerTick + n(*rng));
  return static_cast<uint16_t>(std::clamp(t, 0l, 1023l));
}

}  // namespace

TEST_CASE("sweeps are found at the servo's reversals in a quantised jittery stream", "[slam]") {
  std::mt19937_64 rng(4);
  slam::SweepDetector detector(3 * Ax18a::kRadPerTick);
  slam::ServoTrack track(0.002);
  std::vector<double> reversals;
  for (int k = 0; k <= 1000; ++k) {  // 10 s at 100 Hz
    const double latch = 0.01 * k;
    sensors::ServoSample s{latch + 0.002, Tick(NodAngle(latch), 0.5, &rng)};
    REQUIRE(track.Add(s));
    if (auto t = detector.Add(latch, Ax18a::TickToRad(s.position_tick))) reversals.push_back(*t);
  }
  // Reversals at 0.5, 1.5, ..., 9.5 s.
  REQUIRE(reversals.size() == 10);
  for (size_t i = 0; i < reversals.size(); ++i) {
    INFO("reversal " << i << " at " << reversals[i]);
    CHECK(reversals[i] == Approx(0.5 + i).margin(0.015));
  }
  // The track places samples at their latch instant: mid-sweep it follows the true angle to
  // about a tick.
  CHECK(track.AngleAt(9.253) == Approx(NodAngle(9.253)).margin(2 * Ax18a::kRadPerTick));
  CHECK(!track.Add({5.0, 512}));  // out of order
}

TEST_CASE("the sweep assembler ends sweeps at reversals and gives each scan to one sweep",
          "[slam]") {
  std::mt19937_64 rng(5);
  slam::SweepAssembler assembler({}, sensors::LidarMount{});
  std::vector<slam::SweepItem> items;
  const auto always = [](double) { return true; };
  // HasNext() must announce exactly the items Next() then gives.
  int announced_wrongly = 0;
  const auto drain = [&] {
    while (true) {
      const bool announced = assembler.HasNext(always);
      std::optional<slam::SweepItem> item = assembler.Next(always);
      announced_wrongly += announced != item.has_value();
      if (!item) return;
      items.push_back(std::move(*item));
    }
  };
  // 4 s of a 1 Hz nod: encoder at 100 Hz, scans every 25 ms, interleaved as they arrive.
  int next_scan = 0;
  for (int k = 0; k <= 400; ++k) {
    const double latch = 0.01 * k;
    assembler.AddServo({latch + 0.002, Tick(NodAngle(latch), 0.3, &rng)});
    while (0.025 * next_scan + Utm30lx::kScanPeriodS <= latch + 0.002) {
      sensors::LidarScan scan;
      scan.t_s = 0.025 * next_scan++;
      scan.range_m.assign(Utm30lx::kSteps, 5.0f);
      scan.intensity.assign(Utm30lx::kSteps, 1000);
      assembler.AddScan(scan);
    }
    drain();
  }
  if (auto end = assembler.Finish()) items.push_back(std::move(*end));
  CHECK(announced_wrongly == 0);
  std::vector<double> ends;
  int scans = 0;
  double open_t0 = -1.0;
  for (const slam::SweepItem& item : items) {
    if (item.kind == slam::SweepItem::Kind::kSweepEnd) {
      CHECK(item.t0_s == open_t0);
      ends.push_back(item.t1_s);
      continue;
    }
    ++scans;
    open_t0 = item.t0_s;
    REQUIRE(item.line);
    // A scan belongs to the sweep its middle step lies in.
    const double mid_s = item.scan.StepTime(item.scan.step_count() / 2);
    CHECK(mid_s >= item.t0_s);
    if (!ends.empty()) CHECK(item.t0_s == ends.back());
  }
  // Reversals at 0.5, 1.5, 2.5, 3.5 s; the last sweep ends at its last point.
  REQUIRE(ends.size() == 5);
  for (int i = 0; i < 4; ++i) CHECK(ends[i] == Approx(0.5 + i).margin(0.015));
  CHECK(ends[4] > 3.9);
  // Every scan whose end the encoder had passed by 50 ms was taken, once.
  CHECK(scans >= next_scan - 4);
}

TEST_CASE("scan lines place returns on the airframe frame and drop the airframe itself", "[slam]") {
  sensors::LidarMount mount;
  mount.T_body_hinge.translation() = Eigen::Vector3d(0.28, 0, -0.02);
  mount.T_hinge_lidar.translation() = Eigen::Vector3d(0, 0, 0.02);
  slam::ServoTrack track(0.0);
  for (int k = 0; k < 10; ++k) track.Add({0.01 * k, Ax18a::kCentreTick});  // level
  sensors::LidarScan scan;
  scan.t_s = 0.01;
  scan.range_m.assign(Utm30lx::kSteps, 2.0f);
  scan.intensity.assign(Utm30lx::kSteps, 100u);
  scan.range_m[540] = 0.0f;    // no return
  scan.range_m[1000] = 0.25f;  // behind-left, on a prop
  const auto line =
      slam::AssembleScanLine(scan, track, mount, slam::BeamDirections(), slam::AssemblyConfig{});
  REQUIRE(line.has_value());
  CHECK(line->points.size() == Utm30lx::kSteps - 2);
  const slam::ScanPoint& ahead = line->points[539];  // step 539, just right of ahead
  CHECK(ahead.step == 539);
  CHECK(ahead.p_body.x() == Approx(0.28 + 2.0 * std::cos(Utm30lx::StepAngleRad(539))));
  CHECK(ahead.p_body.z() == Approx(0.0).margin(1e-12));
  CHECK(ahead.t_s == Approx(0.01 + 539 * Utm30lx::kStepPeriodS));
  sensors::LidarScan late = scan;
  late.t_s = 0.085;  // its last step is beyond the encoder samples so far
  CHECK(!slam::AssembleScanLine(late, track, mount, slam::BeamDirections(), slam::AssemblyConfig{})
             .has_value());
}

TEST_CASE("scan lines on a nodding servo agree with the mount's own transform", "[slam]") {
  // A tilted mount and a servo sweeping 60 degrees during the scan: each point must be where
  // LidarMount::BodyFromLidar puts it at that step's interpolated angle.
  sensors::LidarMount mount;
  mount.T_body_hinge = Eigen::Translation3d(0.21, 0.06, -0.03) *
                       Eigen::AngleAxisd(0.1, Eigen::Vector3d(0.3, 0.2, 1.0).normalized());
  mount.T_hinge_lidar = Eigen::Translation3d(0.01, -0.02, 0.0235) *
                        Eigen::AngleAxisd(-0.05, Eigen::Vector3d::UnitX());
  mount.axis_hinge = Eigen::Vector3d(0.1, 1.0, 0.05).normalized();
  slam::ServoTrack track(0.0);
  for (int k = 0; k <= 10; ++k) track.Add({0.005 * k, static_cast<uint16_t>(400 + 20 * k)});
  sensors::LidarScan scan;
  scan.t_s = 0.01;
  scan.range_m.assign(Utm30lx::kSteps, 3.0f);
  scan.intensity.assign(Utm30lx::kSteps, 100u);
  slam::AssemblyConfig config;
  config.self_box_min_m.setConstant(1e3);  // nothing is airframe here
  const auto line = slam::AssembleScanLine(scan, track, mount, slam::BeamDirections(), config);
  REQUIRE(line.has_value());
  REQUIRE(line->points.size() == static_cast<size_t>(Utm30lx::kSteps));
  for (const slam::ScanPoint& p : line->points) {
    const double a = Utm30lx::StepAngleRad(p.step);
    const Eigen::Vector3d expected = mount.BodyFromLidar(track.AngleAt(p.t_s)) *
                                     Eigen::Vector3d(3.0 * std::cos(a), 3.0 * std::sin(a), 0.0);
    CHECK((p.p_body - expected).norm() < 1e-12);
    CHECK((p.p_scan - Eigen::Vector2d(3.0 * std::cos(a), 3.0 * std::sin(a))).norm() < 1e-12);
  }
}

TEST_CASE("eq. (1) smoothness picks the corners of a box room as edges", "[slam]") {
  // A level scan from inside a 6 m x 4 m room, sensor at (0.5, 0.3): corners at known angles.
  slam::ScanLine line;
  const double x0 = 0.5, y0 = 0.3, hx = 3.0, hy = 2.0;
  for (int i = 0; i < Utm30lx::kSteps; ++i) {
    const double a = Utm30lx::StepAngleRad(i);
    const double dx = std::cos(a), dy = std::sin(a);
    const double t = test::BoxRoomDistance(hx, hy, x0, y0, a);
    slam::ScanPoint p;
    p.step = i;
    p.range_m = static_cast<float>(t);
    p.p_scan = Eigen::Vector2d(t * dx, t * dy);
    p.p_body = Eigen::Vector3d(x0 + t * dx, y0 + t * dy, 0);
    line.points.push_back(p);
  }
  slam::FeatureConfig config;
  config.range_sigma_m = 0.0;  // exact ranges
  const slam::Features f = slam::ExtractFeatures(line, config);
  // The two front corners, within the 270 degree field.
  const double corner_angles[] = {std::atan2(hy - y0, hx - x0), std::atan2(-hy - y0, hx - x0)};
  for (double corner : corner_angles) {
    const int step =
        Utm30lx::kFrontStep + static_cast<int>(std::lround(corner / Utm30lx::kStepAngleRad));
    bool found = false;
    for (int i : f.sharp) found |= std::abs(line.points[i].step - step) <= 1;
    INFO("corner at step " << step << ", smoothness " << f.smoothness[step]);
    CHECK(found);
  }
  // Every sharp point is at a corner; every flat point is far from one.
  for (int i : f.sharp) {
    const Eigen::Vector3d& p = line.points[i].p_body;
    const bool corner =
        std::abs(std::abs(p.x()) - hx) < 0.05 && std::abs(std::abs(p.y()) - hy) < 0.05;
    CHECK(corner);
  }
  for (int i : f.flat) {
    const Eigen::Vector3d& p = line.points[i].p_body;
    CHECK(std::min(std::abs(std::abs(p.x()) - hx), std::abs(std::abs(p.y()) - hy)) < 1e-6);
    CHECK(std::hypot(std::abs(p.x()) - hx, std::abs(p.y()) - hy) > 0.05);
  }
  CHECK(f.flat.size() == 4u * 4u);
  CHECK(f.less_flat.size() > 100u);
}

TEST_CASE("eq. (1) smoothness equals its definition term by term, and skips windows over gaps",
          "[slam]") {
  // A noisy, bumpy scan of a far wall (ranges up to 30 m, where the window sums' rounding would
  // show) with runs of missing returns.
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 0.01);
  slam::ScanLine line;
  for (int i = 0; i < Utm30lx::kSteps; ++i) {
    if ((i / 37) % 5 == 4 && i % 37 < 4) continue;  // a gap of 4 steps every 185
    const double a = Utm30lx::StepAngleRad(i);
    const double r = 20.0 + 10.0 * std::sin(0.01 * i) + noise(rng);
    slam::ScanPoint p;
    p.step = i;
    p.range_m = static_cast<float>(r);
    p.p_scan = Eigen::Vector2d(r * std::cos(a), r * std::sin(a));
    p.p_body = Eigen::Vector3d(p.p_scan.x(), p.p_scan.y(), 0.0);
    line.points.push_back(p);
  }
  const slam::FeatureConfig config;
  const slam::Features f = slam::ExtractFeatures(line, config);
  const int h = config.half_window;
  const int n = static_cast<int>(line.points.size());
  int computed = 0;
  for (int i = 0; i < n; ++i) {
    bool continuous = i >= h && i + h < n;
    for (int j = i - h + 1; continuous && j <= i + h; ++j) {
      continuous = line.points[j].step - line.points[j - 1].step <= config.max_step_gap;
    }
    INFO("point " << i << " at step " << line.points[i].step);
    if (!continuous) {
      CHECK(f.smoothness[i] < 0.0f);
      continue;
    }
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (int j = i - h; j <= i + h; ++j) sum += line.points[i].p_scan - line.points[j].p_scan;
    const double c = sum.norm() / (2 * h * line.points[i].p_scan.norm());
    CHECK(std::abs(f.smoothness[i] - c) <= 1e-6 * c + 1e-9);
    ++computed;
  }
  CHECK(computed > n * 3 / 4);
}

namespace {

// A level scan from the origin of a wall y = 1 m that ends at x = edge_x, where a doorway's
// recess sets it back to y = 1.4 m: the wall's last return is an occlusion boundary's near side.
// Returns the line and, through last, the index of the wall's last return before the edge.
slam::ScanLine WallToRecess(double edge_x, int* last) {
  slam::ScanLine line;
  for (int i = 0; i < Utm30lx::kSteps; ++i) {
    const double a = Utm30lx::StepAngleRad(i);
    if (a < 0.2 || a > 1.2) continue;  // the wall ahead on the left only
    const double on_wall = 1.0 / std::tan(a);
    const double x = on_wall <= edge_x ? on_wall : 1.4 / std::tan(a);
    const double y = on_wall <= edge_x ? 1.0 : 1.4;
    slam::ScanPoint p;
    p.step = i;
    p.range_m = static_cast<float>(std::hypot(x, y));
    p.p_scan = Eigen::Vector2d(x, y);
    p.p_body = Eigen::Vector3d(x, y, 0.0);
    if (on_wall <= edge_x && (line.points.empty() || line.points.back().p_body.y() > 1.2)) {
      *last = static_cast<int>(line.points.size());
    }
    line.points.push_back(p);
  }
  return line;
}

}  // namespace

TEST_CASE("an edge before an occlusion boundary stands where the surface's edge is expected",
          "[slam]") {
  // The wall's edge anywhere within five sample spacings (4.4 cm apart there): the last sample
  // falls short of it by half a spacing on average; moved on by half the spacing to the sample
  // before it, it is right on average.
  slam::FeatureConfig config;
  double sampled = 0.0, shifted = 0.0, spacing = 0.0;
  const int n = 500;
  for (int k = 0; k < n; ++k) {
    const double edge_x = 3.0 + 0.22 * (k + 0.5) / n;
    int last = -1;
    const slam::ScanLine line = WallToRecess(edge_x, &last);
    REQUIRE(last > 0);
    const Eigen::Vector3d& p = line.points[last].p_body;
    const Eigen::Vector3d edge = slam::EdgePosition(line, last, config);
    CHECK(edge.y() == Approx(1.0).margin(1e-12));  // along the wall
    sampled += (p.x() - edge_x) / n;
    shifted += (edge.x() - edge_x) / n;
    spacing += std::abs(p.x() - line.points[last + 1].p_body.x()) / n;
    // A wall point away from the boundary, and any point with the shift off, is its sample.
    CHECK(slam::EdgePosition(line, last + 5, config) == line.points[last + 5].p_body);
    slam::FeatureConfig off = config;
    off.occlusion_edge_shift = false;
    CHECK(slam::EdgePosition(line, last, off) == p);
  }
  INFO("spacing " << spacing << " m, sampled " << sampled << " m, shifted " << shifted << " m");
  CHECK(spacing == Approx(0.044).margin(0.003));
  CHECK(sampled == Approx(-0.5 * spacing).margin(0.1 * spacing));
  CHECK(std::abs(shifted) < 0.1 * spacing);
}
