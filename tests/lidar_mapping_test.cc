// The mapping against hand-made maps: a planar feature whose five nearest map points lie on one
// scan line gets the surface's own plane when more neighbours reach the scan lines beside it, and
// a single line's plane only when it is near the line; the autopilot's gravity turns a tilted
// start toward level; an odometry guess far outside the motion prior is not a start.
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

// The distance from p to the line the map gives an edge feature there; -1 if none.
double LineDistance(const ProjectedSweep& map, const Vector3d& p, double split_spread_m) {
  MappingConfig config;
  config.line_split_spread_m = split_spread_m;
  LidarMapping mapping(config);
  mapping.Insert(map, Pose3::Identity());
  Correspondence c;
  if (!mapping.LineNear(p, &c)) return -1.0;
  const Vector3d d = p - c.anchor;
  return (d - d.dot(c.axis) * c.axis).norm();
}

}  // namespace

TEST_CASE("two parallel map edges give a line on the feature's side, not between them", "[slam]") {
  // A door frame's vertical edge and the alcove's 10 cm beside it, each crossed by scan lines
  // 0.2 m apart (at the edge map's voxel centres, so the filter keeps every point). The five
  // neighbours of a feature on the frame's edge, between two crossings: three of its own edge
  // and two of the alcove's, whose common line lies 4 cm off the frame.
  ProjectedSweep two_edges, one_edge;
  for (int k = -5; k <= 5; ++k) {
    const double z = 0.025 + 0.2 * k;
    two_edges.edges.push_back(Vector3d(1.025, 0.025, z));
    two_edges.edges.push_back(Vector3d(1.125, 0.025, z));
    one_edge.edges.push_back(Vector3d(1.025, 0.025, z));
  }
  const Vector3d on_frame(1.025, 0.025, 0.125);
  CHECK(LineDistance(two_edges, on_frame, 0.0) > 0.03);
  CHECK(LineDistance(two_edges, on_frame, 0.02) < 0.003);
  // The same on the alcove's edge: its own side.
  CHECK(LineDistance(two_edges, Vector3d(1.125, 0.025, 0.125), 0.02) < 0.003);
  // One edge alone is one line either way.
  CHECK(LineDistance(one_edge, on_frame, 0.0) < 1e-6);
  CHECK(LineDistance(one_edge, on_frame, 0.02) < 1e-6);
  MappingConfig bad;
  bad.line_split_spread_m = -0.01;
  CHECK_THROWS_WITH(LidarMapping(bad), Catch::Contains("line_split_spread_m"));
}
