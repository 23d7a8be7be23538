// The mapping tells the faces of a surface apart by where each map point was seen from: a floor
// seen from above does not take the ceiling seen from below the same slab for its plane, nor one
// face of a partition the other. Hand-made maps with the answers known: the slab's two faces
// 0.3 m apart, a partition's 0.1 m apart. The views also tell a plane fitted to one scan line
// edge-on, which no beam saw, from a surface.
#include <catch2/catch.hpp>

#include <cmath>

#include "slam/lidar_mapping.h"

using Eigen::Vector3d;
using namespace nodlab::slam;

namespace {

const Vector3d kUp(0.0, 0.0, 1.0);

// A square patch of plane map points at the plane voxels' centres (every one kept), all seen
// from `view`: at height z over x, y in [0, 2) when across is false, else the plane x = z over
// y in [0, 2) and heights [1, 3).
void AddPatch(ProjectedSweep* map, double z, const Vector3d& view, bool across = false) {
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 20; ++j) {
      const double a = 0.1 * i + 0.05, b = 0.1 * j + 0.05;
      map->planes.push_back(across ? Vector3d(z, a, 1.0 + b) : Vector3d(a, b, z));
      map->plane_views.push_back(view);
    }
  }
}

struct Found {
  bool found = false;
  Correspondence plane;
  // The query's distance from the plane found [m].
  double offset_m = 0.0;
};

Found PlaneFor(const ProjectedSweep& map, const Vector3d& p, const Vector3d& view,
               const MappingConfig& config = MappingConfig()) {
  LidarMapping mapping(config);
  mapping.Insert(map, Pose3::Identity());
  Found f;
  f.found = mapping.PlaneNear(p, &f.plane, view);
  if (f.found) f.offset_m = std::abs((p - f.plane.anchor).dot(f.plane.axis));
  return f;
}

MappingConfig FacesOff() {
  MappingConfig c;
  c.plane_faces = false;
  return c;
}

}  // namespace

TEST_CASE("a floor seen from above does not take the ceiling under its slab for its plane",
          "[slam]") {
  // Only the lobby's ceiling is mapped, at z = 3.0, seen from below; the upper storey's floor,
  // the slab's top 0.3 m above it, is seen for the first time from above.
  ProjectedSweep lobby;
  AddPatch(&lobby, 3.0, -kUp);
  const Vector3d floor_point(1.02, 0.97, 3.3);
  CHECK_FALSE(PlaneFor(lobby, floor_point, kUp).found);
  // As before faces were told apart: the ceiling's plane, 0.3 m off, which pulled the storey's
  // whole map 0.3 m down (the held-out two-storey floor).
  const Found off = PlaneFor(lobby, floor_point, kUp, FacesOff());
  REQUIRE(off.found);
  CHECK(off.offset_m == Approx(0.3).margin(1e-3));
  // Seen from below, the ceiling is its own plane; seen nearly along it, or from an unknown
  // view, either face will do.
  const Found below = PlaneFor(lobby, Vector3d(1.02, 0.97, 2.98), -kUp);
  REQUIRE(below.found);
  CHECK(below.offset_m == Approx(0.02).margin(1e-3));
  CHECK(PlaneFor(lobby, floor_point, Vector3d(0.0, 0.957, 0.29)).found);
  CHECK_FALSE(PlaneFor(lobby, floor_point, Vector3d(0.0, 0.95, 0.31)).found);
  CHECK(PlaneFor(lobby, floor_point, Vector3d::Zero()).found);
  // Once the floor is mapped too, from above, the floor is the plane.
  ProjectedSweep both = lobby;
  AddPatch(&both, 3.3, kUp);
  const Found floor = PlaneFor(both, floor_point + Vector3d(0.0, 0.0, 0.1), kUp);
  REQUIRE(floor.found);
  CHECK(floor.offset_m == Approx(0.1).margin(1e-3));
}

TEST_CASE("a partition's far face is not the plane of a feature on its near face", "[slam]") {
  // A 0.1 m partition: its west face x = 0.02 mapped from the west room; a feature on its east
  // face x = 0.12, seen from the east room for the first time, finds only the west face.
  ProjectedSweep partition;
  AddPatch(&partition, 0.02, Vector3d(-1.0, 0.0, 0.0), true);
  const Vector3d on_face(0.12, 1.0, 2.0);
  const Vector3d from_east = Vector3d(1.0, 0.3, -0.2).normalized();
  CHECK_FALSE(PlaneFor(partition, on_face, from_east).found);
  const Found off = PlaneFor(partition, on_face, from_east, FacesOff());
  REQUIRE(off.found);
  CHECK(off.offset_m == Approx(0.1).margin(1e-3));
  // With the east face mapped as well, four of a feature's five nearest are on its face, one on
  // the other: the plane is the one it had before faces were told apart.
  AddPatch(&partition, 0.12, Vector3d(1.0, 0.0, 0.0), true);
  const Found both = PlaneFor(partition, on_face, from_east);
  const Found both_off = PlaneFor(partition, on_face, from_east, FacesOff());
  REQUIRE(both.found);
  REQUIRE(both_off.found);
  CHECK(both.offset_m == both_off.offset_m);
  CHECK((both.plane.axis - both_off.plane.axis).norm() == 0.0);
}

namespace {

// One scan line across a wall x = 4 m, from a sensor at the origin: at the plane voxels'
// centres along y, each pushed 2 mm along its beam, in and out by turns (range noise). Each
// point's view is the direction to it from seen_from (its beam, for the origin).
ProjectedSweep WallLine(const Vector3d& seen_from) {
  ProjectedSweep line;
  for (int i = -15; i < 15; ++i) {
    const Vector3d on_wall(4.0, 0.1 * i + 0.05, 0.0);
    const Vector3d beam = on_wall.normalized();
    line.planes.push_back(on_wall + (i % 2 == 0 ? 0.002 : -0.002) * beam);
    line.plane_views.push_back((on_wall - seen_from).normalized());
  }
  return line;
}

}  // namespace

TEST_CASE("a one-line map plane fitted edge-on to every view that saw it is refused", "[slam]") {
  // The range noise lies along the beams, in the scan's own plane z = 0, so the plane fitted to
  // the line's five points is that scan plane: the wall's base taken for a floor.
  const ProjectedSweep line = WallLine(Vector3d::Zero());
  const Vector3d on_wall(4.0, 0.1, 0.05);
  const Vector3d beam = on_wall.normalized();
  MappingConfig kept;
  kept.plane_line_min_view_cos = 0.0;
  const Found floor = PlaneFor(line, on_wall, beam, kept);
  REQUIRE(floor.found);
  CHECK(std::abs(floor.plane.axis.z()) > std::cos(0.5 * M_PI / 180.0));  // within 0.5 degrees
  CHECK_FALSE(PlaneFor(line, on_wall, beam).found);
  // The same points seen from 2 m above the scan plane: the fit is no longer edge-on to the
  // views (cosine 0.44), and the plane stands; nor is a line of unknown views refused.
  CHECK(PlaneFor(WallLine(Vector3d(0.0, 0.0, 2.0)), on_wall, beam).found);
  ProjectedSweep unknown = line;
  unknown.plane_views.clear();
  CHECK(PlaneFor(unknown, on_wall, beam).found);
}
