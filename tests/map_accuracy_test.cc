// Map scores against hand-counted answers: point distances to a known floor, and an OctoMap
// built voxel by voxel around a floor that lies inside a layer of voxels (not on their faces).
#include <cmath>
#include <filesystem>

#include <catch2/catch.hpp>

#include <octomap/OcTree.h>

#include "cli/map_accuracy.h"
#include "io/point_cloud_file.h"
#include "sim/world_model.h"
#include "tests/test_support.h"

using namespace nodlab;
using Eigen::Vector3d;
namespace fs = std::filesystem;

namespace {

// A 3 m x 3 m floor plane at z = 0.03: inside the voxel layer 0 <= z <= 0.1 of a 0.1 m map.
std::string FloorWorld() {
  return "<mujoco><worldbody><geom name=\"floor\" type=\"plane\" size=\"3 3 0.1\" "
         "pos=\"0 0 0.03\"/></worldbody></mujoco>";
}

sim::WorldModel Load(const test::TempDir& dir) {
  return sim::WorldModel::Load(dir.Write("floor.xml", FloorWorld()),
                               test::SourcePath("sim/uav_hframe/hframe.xml"));
}

// The centre of voxel (i, j, k) of a 0.1 m grid whose faces lie on multiples of 0.1 m.
octomap::point3d Voxel(int i, int j, int k) {
  return octomap::point3d(0.1f * i + 0.05f, 0.1f * j + 0.05f, 0.1f * k + 0.05f);
}

}  // namespace

TEST_CASE("point scores: mean, nearest-rank 95th percentile and max of known distances", "[map]") {
  test::TempDir dir;
  const sim::WorldModel world = Load(dir);
  const sensors::SurfaceDistance truth(world.model());
  std::vector<Vector3d> points;
  for (int k = 1; k <= 20; ++k) points.emplace_back(0.1 * k - 1.0, 0.5, 0.03 + 0.01 * k);
  const cli::PointErrorStats s = cli::ScorePoints(truth, points);
  CHECK(s.count == 20);
  CHECK(s.mean_m == Approx(0.105).margin(1e-12));
  CHECK(s.p95_m == Approx(0.19).margin(1e-12));  // rank ceil(0.95 * 20) = 19
  CHECK(s.max_m == Approx(0.20).margin(1e-12));
  CHECK(cli::ScorePoints(truth, {}).count == 0);
}

TEST_CASE("OctoMap precision and recall over the voxels the map knows", "[map]") {
  test::TempDir dir;
  const sim::WorldModel world = Load(dir);
  const sensors::SurfaceDistance truth(world.model());
  octomap::OcTree tree(0.1);
  // 100 occupied voxels in the floor's layer, 5 occupied in the air: 100 of 105 right.
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) tree.updateNode(Voxel(i, j, 0), true);
  }
  for (int i = 0; i < 5; ++i) tree.updateNode(Voxel(i, -5, 12), true);
  // 20 floor voxels seen as free (missed), and 50 free voxels in the air (no surface).
  for (int i = 0; i < 20; ++i) tree.updateNode(Voxel(i - 25, 0, 0), false);
  for (int i = 0; i < 50; ++i) tree.updateNode(Voxel(i - 25, 3, 10), false);
  // A 2 x 2 x 2 occupied block pruned into one leaf: 8 voxels, the 4 of the lower layer on the
  // floor.
  for (int n = 0; n < 8; ++n)
    tree.updateNode(Voxel(20 + (n & 1), 20 + (n >> 1 & 1), n >> 2 & 1), true);
  const std::string bt = dir.File("map.bt");
  REQUIRE(tree.writeBinary(bt));  // max-likelihood and pruned, as a run writes it
  octomap::OcTree pruned(bt);
  // The block really is one 0.2 m leaf in the file, so the scorer must expand it.
  int block_leaves = 0;
  for (auto it = pruned.begin_leafs(); it != pruned.end_leafs(); ++it) {
    block_leaves += std::abs(it.getSize() - 0.2) < 1e-9 && pruned.isNodeOccupied(*it);
  }
  CHECK(block_leaves == 1);

  const cli::OccupancyScores s = cli::ScoreOctoMap(truth, bt);
  CHECK(s.resolution_m == Approx(0.1));
  CHECK(s.occupied_voxels == 113);
  CHECK(s.occupied_on_surface == 104);
  CHECK(s.known_on_surface == 124);
  CHECK(s.precision == Approx(104.0 / 113.0));
  CHECK(s.recall == Approx(104.0 / 124.0));
}

TEST_CASE("a surface on voxel faces counts in the voxels on both sides", "[map]") {
  test::TempDir dir;
  // The floor at z = 0.3, and the top of a box at y = -2.6 + 0.4: neither is the voxel face's
  // coordinate to the last bit.
  const sim::WorldModel world = sim::WorldModel::Load(
      dir.Write("faces.xml",
                "<mujoco><worldbody><geom type=\"plane\" size=\"3 3 0.1\" pos=\"0 0 0.3\"/>"
                "<geom type=\"box\" size=\"1 0.4 0.1\" pos=\"1 -2.6 1\"/></worldbody></mujoco>"),
      test::SourcePath("sim/uav_hframe/hframe.xml"));
  const sensors::SurfaceDistance truth(world.model());
  octomap::OcTree tree(0.1);
  tree.updateNode(Voxel(0, 0, 2), true);     // 0.2 .. 0.3, below the floor's face
  tree.updateNode(Voxel(0, 0, 3), true);     // 0.3 .. 0.4, above it
  tree.updateNode(Voxel(5, -23, 10), true);  // y -2.3 .. -2.2, inside the box
  tree.updateNode(Voxel(5, -22, 10), true);  // y -2.2 .. -2.1, outside it
  tree.updateNode(Voxel(5, -21, 10), true);  // one voxel further: off the surface
  const std::string bt = dir.File("map.bt");
  REQUIRE(tree.writeBinary(bt));
  const cli::OccupancyScores s = cli::ScoreOctoMap(truth, bt);
  CHECK(s.occupied_voxels == 5);
  CHECK(s.occupied_on_surface == 4);
}

TEST_CASE("a run folder without maps scores nothing, and an unreadable map is named", "[map]") {
  test::TempDir dir;
  const sim::WorldModel world = Load(dir);
  const cli::MapAccuracy none = cli::ScoreRunMaps(world, dir.path());
  CHECK(!none.map_error);
  CHECK(!none.octomap);
  dir.Write("map.bt", "not an octomap\n");
  CHECK_THROWS_WITH(cli::ScoreRunMaps(world, dir.path()),
                    Catch::Matchers::Contains("map.bt: cannot read the OctoMap"));
  fs::remove(dir.File("map.bt"));
  dir.Write("map.pcd", "# .PCD v0.7\nFIELDS x y z\nPOINTS 12\n");
  CHECK_THROWS_WITH(cli::ScoreRunMaps(world, dir.path()),
                    dir.File("map.pcd") + ": not a readable PCD point cloud");
}

TEST_CASE("map.pcd is scored as the run wrote it: each point's distance to the floor", "[map]") {
  test::TempDir dir;
  const sim::WorldModel world = Load(dir);
  // On the floor (z = 0.03), 0.1 m and 0.3 m above it: mean 0.4 / 3 m.
  io::WritePcd(dir.File("map.pcd"), {{0.5, 0.5, 0.03}, {-1.0, 0.2, 0.13}, {1.0, -1.0, 0.33}});
  const cli::MapAccuracy scores = cli::ScoreRunMaps(world, dir.path());
  REQUIRE(scores.map_error);
  CHECK(scores.map_error->count == 3);
  CHECK(scores.map_error->mean_m == Approx(0.4 / 3).margin(1e-6));  // float coordinates
  CHECK(scores.map_error->max_m == Approx(0.3).margin(1e-6));
  CHECK(!scores.octomap);
}
