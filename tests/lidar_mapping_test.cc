// The mapping's plane look-up against hand-made maps: a planar feature whose five nearest map
// points lie on one scan line gets the surface's own plane when more neighbours reach the scan
// lines beside it.
#include <catch2/catch.hpp>

#include <cmath>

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
