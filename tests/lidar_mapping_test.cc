// The mapping against hand-made maps: a planar feature whose five nearest map points lie on one
// scan line gets the surface's own plane when more neighbours reach the scan lines beside it, and
// a single line's plane only when it is near the line; the autopilot's gravity turns a tilted
// start toward level; an odometry guess far outside the motion prior is not a start; in a round
// gallery, which fits any turn about its centre, the autopilot's heading decides the turn.
#include <catch2/catch.hpp>

#include <cmath>
#include <optional>
#include <random>

#include "slam/lidar_mapping.h"

using Eigen::Vector3d;
using namespace nodlab::slam;

namespace {

// A scan line across a corridor: map points along y at (x, z), 10 cm apart at the plane map's
// voxel centres so that the voxel filter keeps every one, each lifted by lift_m(i) off z.
template <typename Lift>
void AddLine(ProjectedSweep* map, double x, double z, Lift lift_m) {
  for (int i = -15; i < 15; ++i) map->planes.push_back(Vector3d(x, 0.1 * i + 0.05, z + lift_m(i)));
}

// A one-line patch's points never lie exactly on a line: a scan line has range noise, here a
// 2 mm zig-zag in z, which a plane fitted to five of them takes for the surface: it stands on
// edge through the line, its normal horizontal.
double ZigZag(int i) { return i % 2 == 0 ? 0.002 : -0.002; }
double Flat(int) { return 0.0; }

struct Found {
  bool found = false;
  Vector3d normal = Vector3d::Zero();
};

Found PlaneAt(const ProjectedSweep& map, const Vector3d& p, const MappingConfig& config) {
  LidarMapping mapping(config);
  mapping.Insert(map, Pose3::Identity());
  Correspondence c;
  Found f;
  f.found = mapping.PlaneNear(p, &c);
  if (f.found) f.normal = c.axis;
  return f;
}

double DegreesFromVertical(const Vector3d& n) {
  return std::acos(std::min(1.0, std::abs(n.z()))) * 180.0 / M_PI;
}

}  // namespace

TEST_CASE("a one-line map patch gets its plane from the scan lines beside it", "[slam]") {
  // A ceiling at z = 2 seen as three scan lines 0.6 m apart: the five nearest map points of a
  // feature on the middle line all lie on that line, 0.25 m of it at most.
  ProjectedSweep ceiling;
  AddLine(&ceiling, -0.6, 2.0, Flat);
  AddLine(&ceiling, 0.0, 2.0, ZigZag);
  AddLine(&ceiling, 0.6, 2.0, Flat);
  const Vector3d on_line(0.0, 0.0, 1.99);
  MappingConfig off;
  off.plane_line_ratio = 0.0;
  const Found five = PlaneAt(ceiling, on_line, off);
  REQUIRE(five.found);
  CHECK(DegreesFromVertical(five.normal) > 20.0);  // turned about the line (y) by its noise
  CHECK(std::abs(five.normal.y()) < 1e-3);
  // Fifteen neighbours reach the lines beside it: the plane is the ceiling.
  const Found wide = PlaneAt(ceiling, on_line, MappingConfig());
  REQUIRE(wide.found);
  CHECK(DegreesFromVertical(wide.normal) < 0.5);
  // Too few neighbours to reach them: the five-point plane stands.
  MappingConfig narrow;
  narrow.plane_wide_neighbours = 12;
  CHECK(DegreesFromVertical(PlaneAt(ceiling, on_line, narrow).normal) > 20.0);
}

TEST_CASE("a true single line keeps its five-point plane", "[slam]") {
  // Nothing else within a metre: the wider look-up finds the same line and the plane fitted to
  // the five stands, as with the check off (refusing such planes cost gates/indoor_short).
  ProjectedSweep strip;
  AddLine(&strip, 0.0, 2.0, ZigZag);
  const Vector3d on_line(0.0, 0.0, 1.99);
  MappingConfig off;
  off.plane_line_ratio = 0.0;
  const Found with = PlaneAt(strip, on_line, MappingConfig());
  const Found without = PlaneAt(strip, on_line, off);
  REQUIRE(with.found);
  REQUIRE(without.found);
  CHECK(with.normal.isApprox(without.normal));
  CHECK(std::abs(with.normal.y()) < 1e-3);
}

TEST_CASE("the wider plane look-up takes no fewer neighbours than the first", "[slam]") {
  MappingConfig config;
  config.plane_wide_neighbours = config.neighbours - 1;
  CHECK_THROWS_AS(LidarMapping(config), std::invalid_argument);
  config.plane_wide_neighbours = LocalMap::kMaxK + 1;
  CHECK_THROWS_AS(LidarMapping(config), std::invalid_argument);
  config.plane_wide_neighbours = LocalMap::kMaxK;
  CHECK_NOTHROW(LidarMapping(config));
}

namespace {

// The faces of a box about the body (without its two faces across x when open_ends), either as
// map points on a 10 cm grid or as random points on them (a sweep's planar features, off the
// map's grid).
std::vector<Vector3d> BoxSurfaces(const Vector3d& half, bool open_ends, std::mt19937_64* rng,
                                  int random_points) {
  std::vector<Vector3d> out;
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int axis = open_ends ? 1 : 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (double side : {-1.0, 1.0}) {
      const auto add = [&](double a, double b) {
        Vector3d p;
        p[axis] = side * half[axis];
        p[u] = a;
        p[v] = b;
        out.push_back(p);
      };
      if (rng == nullptr) {
        for (double a = -half[u] + 0.05; a < half[u]; a += 0.1)
          for (double b = -half[v] + 0.05; b < half[v]; b += 0.1) add(a, b);
      } else {
        // Away from the faces' edges, where a plane fitted to neighbours from two faces would
        // pull the registration by itself.
        for (int i = 0; i < random_points; ++i) {
          add(unit(*rng) * (half[u] - 0.3), unit(*rng) * (half[v] - 0.3));
        }
      }
    }
  }
  return out;
}

// A 6 m x 5 m x 2.6 m room.
std::vector<Vector3d> RoomSurfaces(std::mt19937_64* rng, int random_points) {
  return BoxSurfaces(Vector3d(3.0, 2.5, 1.3), false, rng, random_points);
}

// The start correction's rotation when a level body, in a map that has tilted by tilt_rad about
// x, is registered with the autopilot's up up_body (in the body) and gravity_sigma_rad.
Vector3d StartTurn(double tilt_rad, std::optional<Vector3d> up_body, double gravity_sigma_rad) {
  MappingConfig config;
  config.gravity_sigma_rad = gravity_sigma_rad;
  LidarMapping mapping(config);
  ProjectedSweep map;
  map.planes = RoomSurfaces(nullptr, 0);
  Pose3 T_world_start = Pose3::Identity();
  T_world_start.linear() = Eigen::AngleAxisd(tilt_rad, Vector3d::UnitX()).toRotationMatrix();
  mapping.Insert(map, T_world_start);
  std::mt19937_64 rng(7);
  SweepFeatures sweep;
  std::uniform_real_distribution<double> when(0.0, 1.0);
  for (const Vector3d& p : RoomSurfaces(&rng, 60)) sweep.less_flat.push_back({p, when(rng), 0});
  MotionPrior prior;
  prior.sigma.setConstant(0.01);
  prior.up_start_body = up_body;
  MappingReport report;
  const Vector12d ex =
      mapping.Register(sweep, 0.0, 1.0, T_world_start, Vector6d::Zero(), prior, &report);
  REQUIRE(report.registered);
  return ex.head<3>();
}

}  // namespace

TEST_CASE("the autopilot's gravity turns a tilted start toward level, and only its tilt",
          "[slam]") {
  // The map and the start agree, 2 degrees tilted about x; the autopilot says the body is level.
  const double tilt = 2.0 * M_PI / 180.0;
  const Vector3d level = Vector3d::UnitZ();
  const Vector3d loose = StartTurn(tilt, level, 0.01);
  const Vector3d firm = StartTurn(tilt, level, 0.003);
  INFO("loose " << loose.transpose() << ", firm " << firm.transpose());
  // Toward level (a turn of -tilt about x), the map still holding most of the tilt.
  CHECK(loose.x() < -0.02 * tilt);
  CHECK(loose.x() > -0.5 * tilt);
  CHECK(firm.x() < 2.0 * loose.x());
  // The heading and the other tilt axis move only as the map's fit of the turned start asks.
  CHECK(std::abs(loose.y()) < 0.05 * std::abs(loose.x()));
  CHECK(std::abs(loose.z()) < 0.05 * std::abs(loose.x()));
  // Nothing pulls where the autopilot agrees with the estimate, or where gravity is not used.
  const Vector3d agreed = Eigen::AngleAxisd(-tilt, Vector3d::UnitX()) * Vector3d::UnitZ();
  CHECK(StartTurn(tilt, agreed, 0.01).norm() < 1e-3 * tilt);
  CHECK(StartTurn(tilt, level, 0.0).norm() < 1e-3 * tilt);
  CHECK(StartTurn(tilt, std::nullopt, 0.01).norm() < 1e-3 * tilt);
}

namespace {

// The registered end of a sweep at rest in a 2 m wide corridor along x, open at both ends (no
// constraint along it), from the odometry's guess x0 and the prior (at rest, 0.15 m, 0.01 rad).
Pose3 CorridorEnd(const Vector6d& x0, double guess_gate_sigma) {
  MappingConfig config;
  config.guess_gate_sigma = guess_gate_sigma;
  LidarMapping mapping(config);
  const Vector3d half(10.0, 1.0, 1.3);
  ProjectedSweep map;
  map.planes = BoxSurfaces(half, true, nullptr, 0);
  mapping.Insert(map, Pose3::Identity());
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> when(0.0, 1.0);
  SweepFeatures sweep;
  for (const Vector3d& p : BoxSurfaces(half, true, &rng, 100)) {
    sweep.less_flat.push_back({p, when(rng), 0});
  }
  MotionPrior prior;
  prior.sigma << 0.01, 0.01, 0.01, 0.15, 0.15, 0.15;
  MappingReport report;
  const Vector12d ex = mapping.Register(sweep, 0.0, 1.0, Pose3::Identity(), x0, prior, &report);
  REQUIRE(report.registered);
  return MotionToPose(ex.head<6>()) * MotionToPose(ex.tail<6>());
}

}  // namespace

TEST_CASE("an odometry guess far outside the motion prior is not a mapping start", "[slam]") {
  // 1 m along the corridor is 6.7 of the prior's sigmas: the corridor fits that start as well as
  // the prior's, so only the gate keeps the registration from staying there.
  Vector6d far = Vector6d::Zero();
  far(3) = 1.0;
  const Pose3 gated = CorridorEnd(far, 5.0);
  const Pose3 ungated = CorridorEnd(far, 1e9);
  INFO("gated " << gated.translation().transpose() << ", ungated "
                << ungated.translation().transpose());
  CHECK(std::abs(gated.translation().x()) < 0.05);
  CHECK(ungated.translation().x() > 0.5);
  // Within the gate the guess still starts: 0.5 m (3.3 sigmas) is kept along the open axis.
  Vector6d near = Vector6d::Zero();
  near(3) = 0.5;
  CHECK(CorridorEnd(near, 5.0).translation().x() > 0.25);
}

TEST_CASE("a one-line map plane serves only features near its line", "[slam]") {
  // One scan line across a ceiling and nothing else within a metre: its plane's normal is free
  // to turn about the line (y), so only a feature close to the line may use it.
  ProjectedSweep strip;
  AddLine(&strip, 0.0, 2.0, ZigZag);
  MappingConfig config;
  CHECK(PlaneAt(strip, Vector3d(0.1, 0.0, 1.99), config).found);
  CHECK_FALSE(PlaneAt(strip, Vector3d(0.5, 0.0, 1.99), config).found);
  config.plane_line_reach_m = 1.0;
  CHECK(PlaneAt(strip, Vector3d(0.5, 0.0, 1.99), config).found);
  // A plane fitted to the lines beside it serves features anywhere within the neighbour bound.
  ProjectedSweep ceiling;
  AddLine(&ceiling, -0.6, 2.0, Flat);
  AddLine(&ceiling, 0.0, 2.0, ZigZag);
  AddLine(&ceiling, 0.6, 2.0, Flat);
  CHECK(PlaneAt(ceiling, Vector3d(0.35, 0.0, 1.99), MappingConfig()).found);
}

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
