// Worlds: every shipped world loads beside the vehicle; any static MJCF loads, with meshes from
// binary STL and OBJ, in degrees or radians; worlds with moving parts or missing files are refused
// with the file named.
#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>
#include <string>

#include "sim/sim_error.h"
#include "sim/world_model.h"
#include "tests/test_support.h"

using namespace nodlab;
using Catch::Matchers::Contains;

namespace {
const std::string kVehicle = test::SourcePath("sim/uav_hframe/hframe.xml");

// A closed tetrahedron as binary STL: 80-byte header, count, then per facet normal + 3 vertices.
std::string BinaryStlTetrahedron() {
  const float v[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  std::string stl(80, ' ');
  const uint32_t count = 4;
  stl.append(reinterpret_cast<const char*>(&count), 4);
  for (const auto& f : faces) {
    const float normal[3] = {0, 0, 0};
    stl.append(reinterpret_cast<const char*>(normal), 12);
    for (int i : f) stl.append(reinterpret_cast<const char*>(v[i]), 12);
    stl.append(2, '\0');
  }
  return stl;
}
}  // namespace

TEST_CASE("every shipped world loads with the vehicle") {
  for (const char* name : {"building_floor", "closed_room", "courtyard"}) {
    const sim::WorldModel w =
        sim::WorldModel::Load(test::SourcePath("sim/worlds/") + name + ".xml", kVehicle);
    CHECK(w.model()->ngeom > 40);
    CHECK(mj_name2id(w.model(), mjOBJ_GEOM, "floor") >= 0);
    CHECK(mj_name2id(w.model(), mjOBJ_BODY, "uav") >= 0);
  }
}

TEST_CASE("every held-out validation world loads with the vehicle") {
  // Floors the SLAM was not developed on (README, "Held-out floors"); the atrium's floor is a slab
  // of boxes round its void, so no geom is called "floor" there.
  // Each mission in scenarios/heldout/ flies the world of its own name.
  int worlds = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::SourcePath("scenarios/heldout"))) {
    if (e.path().extension() != ".yaml") continue;
    ++worlds;
    const std::string name = e.path().stem().string();
    INFO(name);
    const sim::WorldModel w =
        sim::WorldModel::Load(test::SourcePath("sim/worlds/") + name + ".xml", kVehicle);
    CHECK(w.model()->ngeom > 40);
    CHECK(mj_name2id(w.model(), mjOBJ_BODY, "uav") >= 0);
  }
  CHECK(worlds >= 14);
}

TEST_CASE("meshes from binary STL and OBJ load, relative to the world file") {
  test::TempDir dir;
  dir.Write("meshes/tet.stl", BinaryStlTetrahedron());
  dir.Write("meshes/tet.obj",
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  const std::string world = dir.Write(
      "world.xml",
      "<mujoco><compiler angle=\"radian\"/><asset>"
      "<mesh name=\"a\" file=\"meshes/tet.stl\"/><mesh name=\"b\" file=\"meshes/tet.obj\"/></asset>"
      "<worldbody><geom name=\"floor\" type=\"plane\" size=\"5 5 .1\"/>"
      "<geom name=\"stl\" type=\"mesh\" mesh=\"a\" pos=\"2 0 0\"/>"
      "<geom name=\"obj\" type=\"mesh\" mesh=\"b\" pos=\"-2 0 0\"/></worldbody></mujoco>");
  const sim::WorldModel w = sim::WorldModel::Load(world, kVehicle);
  CHECK(w.model()->nmesh == 2);
  CHECK(w.model()->mesh_vertnum[0] == 4);
  // A world's own assetdir is honoured as MuJoCo honours it.
  const std::string with_assetdir =
      dir.Write("assetdir.xml",
                "<mujoco><compiler angle=\"radian\" assetdir=\"meshes\"/><asset>"
                "<mesh name=\"b\" file=\"tet.obj\"/></asset><worldbody>"
                "<geom name=\"obj\" type=\"mesh\" mesh=\"b\"/></worldbody></mujoco>");
  CHECK(sim::WorldModel::Load(with_assetdir, kVehicle).model()->nmesh == 1);
}

TEST_CASE("a world written in degrees is read as MuJoCo reads it alone") {
  test::TempDir dir;
  const auto world = [&](const char* name, const char* compiler, const char* euler) {
    return dir.Write(name, std::string("<mujoco>") + compiler +
                               "<worldbody><geom name=\"floor\" type=\"plane\" size=\"5 5 .1\"/>"
                               "<geom name=\"wall\" type=\"box\" size=\"1 .1 1\" euler=\"" +
                               euler + "\"/></worldbody></mujoco>");
  };
  const sim::WorldModel degrees = sim::WorldModel::Load(world("d.xml", "", "0 0 90"), kVehicle);
  const sim::WorldModel radians = sim::WorldModel::Load(
      world("r.xml", "<compiler angle=\"radian\"/>", "0 0 1.5707963267948966"), kVehicle);
  const int g = mj_name2id(degrees.model(), mjOBJ_GEOM, "wall");
  for (int i = 0; i < 4; ++i) {
    CHECK(degrees.model()->geom_quat[4 * g + i] ==
          Approx(radians.model()->geom_quat[4 * g + i]).margin(1e-12));
  }
  CHECK(std::abs(degrees.model()->geom_quat[4 * g + 3]) == Approx(std::sqrt(0.5)));
}

TEST_CASE("bad worlds are refused with the file and line named") {
  test::TempDir dir;
  CHECK_THROWS_WITH(sim::WorldModel::Load(dir.File("nope.xml"), kVehicle),
                    Contains("nope.xml") && Contains("no such file"));
  const std::string moving =
      dir.Write("moving.xml",
                "<mujoco>\n<worldbody>\n<body>\n<joint type=\"hinge\"/>\n"
                "<geom type=\"box\" size=\"1 1 1\"/></body></worldbody></mujoco>\n");
  CHECK_THROWS_WITH(sim::WorldModel::Load(moving, kVehicle),
                    Contains("moving.xml:4") && Contains("<joint> is not allowed"));
  const std::string broken = dir.Write("broken.xml", "<mujoco>\n<worldbody>\n<geom>\n</mujoco>\n");
  CHECK_THROWS_WITH(sim::WorldModel::Load(broken, kVehicle), Contains("broken.xml:"));
  const std::string missing_mesh =
      dir.Write("missing_mesh.xml",
                "<mujoco><asset><mesh name=\"m\" file=\"gone.stl\"/></asset>"
                "<worldbody><geom type=\"mesh\" mesh=\"m\"/></worldbody></mujoco>");
  CHECK_THROWS_WITH(sim::WorldModel::Load(missing_mesh, kVehicle),
                    Contains("missing_mesh.xml") && Contains("gone.stl"));
  CHECK_THROWS_AS(sim::WorldModel::Load(moving, kVehicle), sim::SimError);
  // MuJoCo alone takes these with a warning on stdout; a geom named "inf" is no number.
  const std::string not_finite =
      dir.Write("not_finite.xml",
                "<mujoco>\n<worldbody>\n<geom name=\"inf\" type=\"plane\" size=\"5 5 .1\"/>\n"
                "<geom type=\"box\" size=\"1 1 1\" pos=\"0 0 NaN\"/>\n</worldbody></mujoco>\n");
  CHECK_THROWS_WITH(sim::WorldModel::Load(not_finite, kVehicle),
                    Contains("not_finite.xml:4: <geom> pos: 'NaN' is not a finite number"));
  const std::string infinite =
      dir.Write("infinite.xml",
                "<mujoco><worldbody><geom type=\"box\" size=\"1 inf 1\"/></worldbody></mujoco>");
  CHECK_THROWS_WITH(sim::WorldModel::Load(infinite, kVehicle),
                    Contains("infinite.xml:1: <geom> size: 'inf' is not a finite number"));
  const std::string named_inf = dir.Write("named_inf.xml",
                                          "<mujoco><worldbody><geom name=\"inf\" type=\"plane\" "
                                          "size=\"5 5 .1\"/></worldbody></mujoco>");
  CHECK_NOTHROW(sim::WorldModel::Load(named_inf, kVehicle));
}
