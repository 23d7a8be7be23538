// The mapping's turn where the map cannot tell it: in a round gallery, which fits any turn about
// its centre, the autopilot's heading decides the turn, and the map's own turn sigma says so (sure
// in a box room, unsure in the gallery).
#include <catch2/catch.hpp>

#include <cmath>
#include <optional>
#include <random>

#include "slam/lidar_mapping.h"

using Eigen::Vector3d;
using namespace nodlab::slam;

namespace {

// A round gallery: walls at 8.3 m and 11.3 m about a centre 9.75 m to the body's left, floor 1.5
// m below and ceiling 1.1 m above it. Its surfaces fit any turn about the centre as well as the
// truth, so only the prior can tell how far the sweep turned.
constexpr double kGalleryRadius = 9.75;
const Vector3d kGalleryCentre(0.0, kGalleryRadius, 0.0);

// The points of the gallery's surfaces within span_rad of azimuth az_rad about the centre: on a
// 10 cm grid (a map), or n random ones (a sweep's planar features).
std::vector<Vector3d> GallerySurfaces(double az_rad, double span_rad, std::mt19937_64* rng, int n) {
  std::vector<Vector3d> out;
  const auto wall = [&](double r, double a, double z) {
    out.push_back(kGalleryCentre + Vector3d(r * std::cos(a), r * std::sin(a), z));
  };
  if (rng == nullptr) {
    for (double r : {8.3, 11.3}) {
      for (double a = az_rad - span_rad; a < az_rad + span_rad; a += 0.1 / r) {
        for (double z = -1.45; z < 1.1; z += 0.1) wall(r, a, z);
      }
    }
    for (double r = 8.35; r < 11.3; r += 0.1) {
      for (double a = az_rad - span_rad; a < az_rad + span_rad; a += 0.1 / r) {
        for (double z : {-1.5, 1.1}) wall(r, a, z);
      }
    }
    return out;
  }
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < n; ++i) {
    const double a = az_rad + span_rad * (2.0 * unit(*rng) - 1.0);
    const int surface = i % 4;
    if (surface < 2) {
      wall(surface == 0 ? 8.3 : 11.3, a, -1.3 + 2.2 * unit(*rng));
    } else {
      wall(8.5 + 2.6 * unit(*rng), a, surface == 2 ? -1.5 : 1.1);
    }
  }
  return out;
}

// The motion of a turn by angle_rad about the gallery's centre, from the body at the origin.
Vector6d TurnAboutCentre(double angle_rad) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(angle_rad, Vector3d::UnitZ()).toRotationMatrix();
  Vector6d x;
  x << 0.0, 0.0, angle_rad, kGalleryCentre - R * kGalleryCentre;
  return x;
}

// The end heading [rad] of a sweep that turned by turn_rad about the gallery's centre, registered
// from an odometry guess that turned only 0.7 of it and a prior whose heading is the IMU's (the
// truth) but whose translation follows the guess (a carried velocity as short).
double GalleryEndHeading(double turn_rad, double prior_heading_sigma_rad,
                         double start_heading_sigma_rad, MappingReport* report_out = nullptr) {
  MappingConfig config;
  config.start_heading_sigma_rad = start_heading_sigma_rad;
  config.report_turn_sigma = report_out != nullptr;
  LidarMapping mapping(config);
  const double az = -M_PI / 2.0;  // the body, seen from the centre
  ProjectedSweep map;
  map.planes = GallerySurfaces(az, 0.8, nullptr, 0);
  mapping.Insert(map, Pose3::Identity());
  const Vector6d truth = TurnAboutCentre(turn_rad);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> when(0.0, 1.0);
  SweepFeatures sweep;
  for (const Vector3d& p : GallerySurfaces(az + turn_rad / 2.0, 0.5, &rng, 800)) {
    const double s = when(rng);
    const Pose3 T_start_s = MotionToPose(truth, s);
    sweep.less_flat.push_back({T_start_s.inverse() * p, s, 0});
  }
  const Vector6d guess = TurnAboutCentre(0.7 * turn_rad);
  MotionPrior prior;
  prior.mean << truth.head<3>(), guess.tail<3>();
  prior.sigma << 0.01, 0.01, 0.01, 0.15, 0.15, 0.15;
  prior.heading_sigma_rad = prior_heading_sigma_rad;
  MappingReport report;
  const Vector12d ex = mapping.Register(sweep, 0.0, 1.0, Pose3::Identity(), guess, prior, &report);
  REQUIRE(report.registered);
  if (report_out) *report_out = report;
  const Eigen::Matrix3d R_end = (MotionToPose(ex.head<6>()) * MotionToPose(ex.tail<6>())).linear();
  return std::atan2(R_end(1, 0), R_end(0, 0));
}

// A box room 8 m x 6 m x 2.6 m about the body, which turns in place by turn_rad over the sweep:
// the report of its registration from the truth, the heading held by the autopilot's.
MappingReport RoomTurnReport(double turn_rad) {
  MappingConfig config;
  config.report_turn_sigma = true;
  LidarMapping mapping(config);
  const auto surfaces = [](std::mt19937_64* rng, int n) {
    std::vector<Vector3d> out;
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const auto at = [&](int i, double u, double v) {
      switch (i % 6) {
        case 0:
          return Vector3d(-4.0, -3.0 + 6.0 * u, -1.5 + 2.6 * v);
        case 1:
          return Vector3d(4.0, -3.0 + 6.0 * u, -1.5 + 2.6 * v);
        case 2:
          return Vector3d(-4.0 + 8.0 * u, -3.0, -1.5 + 2.6 * v);
        case 3:
          return Vector3d(-4.0 + 8.0 * u, 3.0, -1.5 + 2.6 * v);
        case 4:
          return Vector3d(-4.0 + 8.0 * u, -3.0 + 6.0 * v, -1.5);
        default:
          return Vector3d(-4.0 + 8.0 * u, -3.0 + 6.0 * v, 1.1);
      }
    };
    for (int i = 0; i < n; ++i) {
      if (rng) {
        out.push_back(at(i, unit(*rng), unit(*rng)));
      } else {
        // A 10 cm grid on each surface.
        for (double u = 0.0; u <= 1.0; u += 0.0125) {
          for (double v = 0.0; v <= 1.0; v += 0.02) out.push_back(at(i, u, v));
        }
      }
    }
    return out;
  };
  ProjectedSweep map;
  map.planes = surfaces(nullptr, 6);
  mapping.Insert(map, Pose3::Identity());
  Vector6d truth;
  truth << 0.0, 0.0, turn_rad, 0.0, 0.0, 0.0;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> when(0.0, 1.0);
  SweepFeatures sweep;
  for (const Vector3d& p : surfaces(&rng, 800)) {
    const double s = when(rng);
    sweep.less_flat.push_back({MotionToPose(truth, s).inverse() * p, s, 0});
  }
  MotionPrior prior;
  prior.mean = truth;
  prior.sigma << 0.01, 0.01, 0.01, 0.15, 0.15, 0.15;
  prior.heading_sigma_rad = 0.0015 + 0.01 * turn_rad;
  MappingReport report;
  mapping.Register(sweep, 0.0, 1.0, Pose3::Identity(), truth, prior, &report);
  REQUIRE(report.registered);
  return report;
}

}  // namespace

TEST_CASE("the map's own turn is sure in a box room and unsure in a round gallery", "[slam]") {
  // What the heading scale learns from (HeadingScaleEstimator): the close matches' sigma on the
  // turn with every prior but the autopilot's heading. A room's walls fix a turn in place; a
  // gallery's fit a turn about its centre, which the translation's 0.15 m prior alone bounds
  // (0.15 m at 9.75 m: 0.015 rad).
  const MappingReport room = RoomTurnReport(0.5);
  MappingReport gallery;
  GalleryEndHeading(1.0 / kGalleryRadius, 0.0015, MappingConfig().start_heading_sigma_rad,
                    &gallery);
  INFO("room " << room.turn_sigma_rad << " rad, gallery " << gallery.turn_sigma_rad << " rad");
  // Measured: room 0.0035 rad, gallery 0.0155 rad.
  CHECK(room.turn_sigma_rad > 0.0);
  CHECK(room.turn_sigma_rad < 0.005);
  CHECK(gallery.turn_sigma_rad > 0.01);
  CHECK(gallery.turn_sigma_rad > 3.0 * room.turn_sigma_rad);
}

TEST_CASE("in a round gallery the sweep turns as far as the autopilot's heading says", "[slam]") {
  // 1 m along a 9.75 m radius: 0.103 rad, of which the guess misses 0.031.
  const double turn = 1.0 / kGalleryRadius;
  const double held = GalleryEndHeading(turn, 0.0015, MappingConfig().start_heading_sigma_rad);
  // The heading as loosely held as the tilt: the prior's translation, as short as the guess,
  // keeps part of the guess's turn.
  const double loose = GalleryEndHeading(turn, 0.0, 0.0);
  INFO("turn " << turn << ", held " << held << ", loose " << loose);
  // Held: within a tenth of what the guess missed (measured: 0.0003 rad off). Loose: more than
  // half of that miss is kept (measured: 0.027 rad).
  CHECK(std::abs(held - turn) < 0.1 * 0.3 * turn);
  CHECK(std::abs(loose - turn) > 0.5 * 0.3 * turn);
  // Without the autopilot's heading (LOAM alone, or its orientation unused) the start's heading is
  // not held either: only the map can correct the previous sweep's.
  CHECK(GalleryEndHeading(turn, 0.0, MappingConfig().start_heading_sigma_rad) == loose);
}
