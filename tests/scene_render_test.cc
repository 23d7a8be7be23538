// The off-screen render of the vehicle in a world: a picture with content, the vehicle at its
// centre, the same PNG bytes every time; and a chase camera that stays on the room's side of
// its walls.
#include <catch2/catch.hpp>

#include <stb_image.h>

#include <cmath>
#include <memory>
#include <set>

#include "metrics/report/scene_render.h"
#include "sim/vehicle.h"
#include "sim/world_model.h"
#include "tests/test_support.h"

using namespace nodlab;
using namespace nodlab::metrics::report;

namespace {

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// A 6 m x 6 m room (walls at |x|, |y| = 3) with the vehicle resting on the floor at (x, y).
struct RoomScene {
  test::TempDir dir;
  sim::WorldModel world;
  std::unique_ptr<mjData, DataDeleter> data;
  sim::VehicleLayout vehicle;

  RoomScene()
      : world(sim::WorldModel::Load(dir.Write("room.xml", test::BoxRoomWorld(3, 3)),
                                    test::SourcePath("sim/uav_hframe/hframe.xml"))),
        data(mj_makeData(world.model())),
        vehicle(sim::FindVehicle(world.model())) {}

  Eigen::Vector3d Place(double x, double y, double z_above_rest = 0.0) {
    double* q = data->qpos + vehicle.root_qpos_adr;
    q[0] = x;
    q[1] = y;
    q[2] = vehicle.rest_height_m + z_above_rest;
    mj_forward(world.model(), data.get());
    return Eigen::Vector3d(q[0], q[1], q[2]);
  }
};

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  const unsigned char* At(int x, int y) const {
    return &rgb[3 * (static_cast<size_t>(y) * width + x)];
  }
};

Image Decode(const std::string& png) {
  Image image;
  int channels = 0;
  unsigned char* pixels = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(png.data()),
                                                static_cast<int>(png.size()), &image.width,
                                                &image.height, &channels, 3);
  REQUIRE(pixels != nullptr);
  image.rgb.assign(pixels, pixels + static_cast<size_t>(image.width) * image.height * 3);
  stbi_image_free(pixels);
  return image;
}

}  // namespace

TEST_CASE("the render has content, shows the vehicle at its centre and repeats byte for byte") {
  RoomScene scene;
  const Eigen::Vector3d p = scene.Place(0.0, 0.0);
  const FreeCameraView view = ChaseView(scene.world.model(), scene.data.get(), p, 0.3);
  const std::string png = RenderScenePng(scene.world.model(), scene.data.get(), view, 320, 240);
  CHECK(png.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
  CHECK(RenderScenePng(scene.world.model(), scene.data.get(), view, 320, 240) == png);

  const Image image = Decode(png);
  REQUIRE(image.width == 320);
  REQUIRE(image.height == 240);
  std::set<uint32_t> colours;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const unsigned char* c = image.At(x, y);
      colours.insert(c[0] << 16 | c[1] << 8 | c[2]);
    }
  }
  CHECK(colours.size() > 50);  // shaded walls, floor and airframe, not a flat fill

  // The same camera with the vehicle gone (sunk below the floor): the centre changes.
  scene.Place(0.0, 0.0, -10.0);
  const Image empty = Decode(RenderScenePng(scene.world.model(), scene.data.get(), view, 320, 240));
  int changed = 0;
  for (int y = 100; y < 140; ++y) {
    for (int x = 140; x < 180; ++x) {
      const unsigned char *a = image.At(x, y), *b = empty.At(x, y);
      changed += std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 30;
    }
  }
  CHECK(changed > 200);  // of the 1600 pixels around the centre
}

TEST_CASE("the chase camera is pulled in front of a wall behind the vehicle") {
  RoomScene scene;
  const double elevation_deg = -25.0, el = elevation_deg * M_PI / 180.0;
  // At x = 1.5 facing -x, the wall at x = 3 is 1.5 m behind: the ray up and back hits it after
  // 1.5 / cos(25 deg), and the camera keeps 85 % of that.
  const Eigen::Vector3d p = scene.Place(1.5, 0.0);
  const FreeCameraView near =
      ChaseView(scene.world.model(), scene.data.get(), p, M_PI, 3.5, elevation_deg);
  CHECK(near.distance_m == Approx(0.85 * 1.5 / std::cos(el)).epsilon(1e-6));
  CHECK(near.azimuth_deg == Approx(180.0));
  const double camera_x = p.x() + near.distance_m * std::cos(el);
  CHECK(camera_x < 3.0);
  // Facing +x the wall behind is 4.5 m away: the preferred distance fits.
  const FreeCameraView far =
      ChaseView(scene.world.model(), scene.data.get(), p, 0.0, 3.5, elevation_deg);
  CHECK(far.distance_m == Approx(3.5));
  CHECK(far.lookat_m.isApprox(p));
}
