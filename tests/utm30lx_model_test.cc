// The UTM-30LX model against analytic geometry: exact ranges in a box room, the configured noise,
// the sensor's limits (range, grazing incidence, DMIN), the depth-edge artefacts, translucency,
// intensity and determinism.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include "scenarios/scenario.h"
#include "sensors/sensed_world.h"
#include "sensors/utm30lx_model.h"
#include "sim/world_model.h"
#include "tests/test_support.h"

using namespace nodlab;
using Eigen::Vector3d;
using sensors::Utm30lx;

namespace {

struct Rig {
  std::unique_ptr<sim::WorldModel> world;
  std::unique_ptr<sensors::SensedWorld> sensed;
};

Rig LoadRig(const test::TempDir& dir, const std::string& world_xml) {
  Rig rig;
  rig.world = std::make_unique<sim::WorldModel>(sim::WorldModel::Load(
      dir.Write("world.xml", world_xml), test::SourcePath("sim/uav_hframe/hframe.xml")));
  rig.sensed = std::make_unique<sensors::SensedWorld>(rig.world->model(), -1);
  return rig;
}

std::vector<sensors::BeamOrigin> StillAt(const Vector3d& p, double yaw_rad) {
  sensors::BeamOrigin o;
  o.T_world_lidar.translation() = p;
  o.T_world_lidar.linear() = Eigen::AngleAxisd(yaw_rad, Vector3d::UnitZ()).toRotationMatrix();
  return std::vector<sensors::BeamOrigin>(Utm30lx::kSteps, o);
}

sensors::LidarConfig Exact() {
  sensors::LidarConfig c;
  c.noise = false;
  c.quantise = false;
  return c;
}

// Distance from (x, y) along heading a to the inside of the box |x| <= hx, |y| <= hy.
std::string Wall(const std::string& name, double x, double half_y, const std::string& rgba) {
  return "<geom name=\"" + name + "\" type=\"box\" size=\"0.05 " + std::to_string(half_y) +
         " 3\" pos=\"" + std::to_string(x + 0.05) + " 0 3\" rgba=\"" + rgba + "\"/>\n";
}

}  // namespace

TEST_CASE("a still scan in a box room matches the analytic distance at every step", "[sensors]") {
  test::TempDir dir;
  Rig rig = LoadRig(dir, test::BoxRoomWorld(4.0, 2.5));
  const double x0 = 0.7, y0 = -0.4, yaw = 0.3;
  for (bool quantise : {false, true}) {
    sensors::LidarConfig config = Exact();
    config.quantise = quantise;
    sensors::Utm30lxModel lidar(config, rig.sensed.get(), 1);
    const sensors::LidarScan scan = lidar.Scan(0.0, 0, StillAt(Vector3d(x0, y0, 1.5), yaw));
    REQUIRE(scan.step_count() == Utm30lx::kSteps);
    double worst = 0.0;
    for (int i = 0; i < Utm30lx::kSteps; ++i) {
      const double expected =
          test::BoxRoomDistance(4.0, 2.5, x0, y0, yaw + Utm30lx::StepAngleRad(i));
      worst = std::max(worst, std::abs(scan.Range(i) - expected));
      REQUIRE(scan.Intensity(i) > 0u);
    }
    INFO("quantise " << quantise << ": worst " << worst << " m");
    CHECK(worst < (quantise ? 0.0005 + 1e-6 : 1e-5));  // float storage: ~0.5 um at 5 m
  }
}

TEST_CASE("range noise has the configured sigma near and far", "[sensors]") {
  test::TempDir dir;
  Rig rig = LoadRig(dir, "<mujoco><worldbody>" + Wall("near", 5.0, 30, "1 1 1 1") +
                             Wall("far", 20.0, 30, "1 1 1 1") + "</worldbody></mujoco>");
  for (double x0 : {0.0, 15.0}) {
    const double wall_x = x0 < 10 ? 5.0 : 20.0;
    sensors::LidarConfig config;
    config.mixed_pixels = false;
    config.sigma_near_m = 0.010;
    config.sigma_far_m = 0.020;
    sensors::Utm30lxModel lidar(config, rig.sensed.get(), 3);
    double sum2 = 0.0;
    int n = 0;
    for (int s = 0; s < 40; ++s) {
      const sensors::LidarScan scan = lidar.Scan(0.025 * s, s, StillAt(Vector3d(x0, 0, 1.0), 0));
      for (int i = 420; i <= 660; ++i) {  // +-30 degrees: the wall ahead
        const double truth = (wall_x - x0) / std::cos(Utm30lx::StepAngleRad(i));
        sum2 += std::pow(scan.Range(i) - truth, 2);
        ++n;
      }
    }
    const double range = wall_x - x0;
    const double sigma = range <= 10.0 ? 0.010 : 0.020;
    // Quantisation to 1 mm adds 1/12 mm^2; 9640 samples give the variance to about +-3%.
    const double expected = std::sqrt(sigma * sigma + 1e-6 / 12.0);
    const double measured = std::sqrt(sum2 / n);
    INFO("range " << range << " m: sigma " << measured << " expected " << expected);
    CHECK(measured == Approx(expected).epsilon(0.05));
  }
}

TEST_CASE("no return beyond 60 m, at grazing incidence, or inside 23 mm", "[sensors]") {
  test::TempDir dir;
  const std::string world =
      "<mujoco><worldbody>" + Wall("ahead", 59.0, 200, "1 1 1 1") +
      "<geom name=\"side\" type=\"box\" size=\"100 0.05 3\" pos=\"0 1.05 3\"/>"
      "<geom name=\"close\" type=\"box\" size=\"0.05 0.05 3\" "
      "pos=\"-0.06 -0.015 3\"/>"
      "</worldbody></mujoco>";
  Rig rig = LoadRig(dir, world);
  sensors::LidarConfig config = Exact();
  config.mixed_pixels = false;  // the footprint's rim would see past the side wall's far end
  sensors::Utm30lxModel lidar(config, rig.sensed.get(), 1);
  const sensors::LidarScan scan = lidar.Scan(0, 0, StillAt(Vector3d(0, 0, 1.0), 0));
  // The wall 59 m ahead is seen straight on; 12 degrees to the right it is beyond 60 m.
  CHECK(scan.Range(540) == Approx(59.0).margin(1e-4));
  CHECK(scan.Range(540 - 12 * 4) == 0.0f);
  // The side wall 1 m to the left: incidence from its normal is 90 degrees minus the step angle.
  const double max_incidence = config.max_incidence_rad;
  int checked = 0;
  for (int i = 541; i < 900; ++i) {
    const double incidence = M_PI / 2 - Utm30lx::StepAngleRad(i);
    const double expected = 1.0 / std::sin(Utm30lx::StepAngleRad(i));
    if (expected > 59.0) continue;
    if (incidence > max_incidence + 1e-3) {
      CHECK(scan.Range(i) == 0.0f);
      ++checked;
    } else if (incidence < max_incidence - 1e-3) {
      CHECK(scan.Range(i) == Approx(expected).margin(1e-4));
      ++checked;
    }
  }
  CHECK(checked > 300);
  // A post 10 mm behind the sensor's centre on the right: too close, an error code (0).
  int too_close = 0;
  for (int i = 0; i < 200; ++i) too_close += scan.Range(i) == 0.0f;
  CHECK(too_close > 0);
  for (int i = 0; i < Utm30lx::kSteps; ++i) {
    if (scan.Range(i) != 0.0f) CHECK(scan.Range(i) >= Utm30lx::kMinRangeM);
  }
}

TEST_CASE("a beam straddling a depth edge gives mixed pixels, or two echoes on the -EW",
          "[sensors]") {
  test::TempDir dir;
  // A 0.2 m post 3 m ahead in front of a wall 8 m ahead.
  const std::string world =
      "<mujoco><worldbody>" + Wall("back", 8.0, 30, "1 1 1 1") +
      "<geom name=\"post\" type=\"box\" size=\"0.1 0.1 3\" pos=\"3.1 0 3\"/></worldbody></mujoco>";
  Rig rig = LoadRig(dir, world);
  auto between = [](const sensors::LidarScan& scan) {
    int n = 0;
    for (int i = 0; i < Utm30lx::kSteps; ++i) n += scan.Range(i) > 3.2f && scan.Range(i) < 7.9f;
    return n;
  };
  // Several sideways offsets put the edges anywhere between two steps.
  for (double y : {0.0, 0.004, 0.009, 0.013, 0.017}) {
    const std::vector<sensors::BeamOrigin> origins = StillAt(Vector3d(0, y, 1.0), 0);
    sensors::LidarConfig config = Exact();
    config.mixed_pixels = false;
    CHECK(between(sensors::Utm30lxModel(config, rig.sensed.get(), 1).Scan(0, 0, origins)) == 0);
    config.mixed_pixels = true;
    // Each of the post's two edges falls within one step's footprint.
    CHECK(between(sensors::Utm30lxModel(config, rig.sensed.get(), 1).Scan(0, 0, origins)) >= 2);

    config.multi_echo = true;
    const sensors::LidarScan scan =
        sensors::Utm30lxModel(config, rig.sensed.get(), 1).Scan(0, 0, origins);
    REQUIRE(scan.echo_count == 3);
    int two_echo_steps = 0;
    for (int i = 0; i < Utm30lx::kSteps; ++i) {
      if (scan.Range(i, 1) == 0.0f) continue;
      ++two_echo_steps;
      CHECK(scan.Range(i, 0) < 3.2f);                        // the post's face, nearest first
      CHECK(scan.Range(i, 1) > 7.9f);                        // the wall behind
      CHECK(scan.Intensity(i, 0) < scan.Intensity(540, 0));  // each echo gets part of the light
    }
    CHECK(two_echo_steps >= 2);
    CHECK(between(scan) == 0);
  }
}

TEST_CASE("a translucent pane stops the fraction of beams its alpha gives", "[sensors]") {
  test::TempDir dir;
  Rig rig = LoadRig(dir, "<mujoco><worldbody>" + Wall("glass", 2.0, 30, "1 1 1 0.3") +
                             Wall("back", 6.0, 30, "1 1 1 1") + "</worldbody></mujoco>");
  sensors::LidarConfig config = Exact();
  config.mixed_pixels = false;
  sensors::Utm30lxModel lidar(config, rig.sensed.get(), 5);
  int pane = 0, n = 0;
  for (int s = 0; s < 20; ++s) {
    const sensors::LidarScan scan = lidar.Scan(0.025 * s, s, StillAt(Vector3d(0, 0, 1.0), 0));
    for (int i = 440; i <= 640; ++i, ++n) pane += scan.Range(i) < 4.0f;
  }
  // Binomial: 4020 beams at p = 0.3, sigma of the fraction 0.007.
  CHECK(static_cast<double>(pane) / n == Approx(0.3).margin(0.03));
  config.translucency = false;
  const sensors::LidarScan opaque =
      sensors::Utm30lxModel(config, rig.sensed.get(), 5).Scan(0, 0, StillAt(Vector3d(0, 0, 1), 0));
  CHECK(opaque.Range(540) == Approx(2.0).margin(1e-4));
}

TEST_CASE("intensity grows with reflectivity and falls with incidence", "[sensors]") {
  test::TempDir dir;
  Rig rig =
      LoadRig(dir, "<mujoco><worldbody>" + Wall("white", 3.0, 1.0, "0.9 0.9 0.9 1") +
                       "<geom name=\"dark\" type=\"box\" size=\"0.05 30 3\" pos=\"-3.05 0 3\" "
                       "rgba=\"0.2 0.2 0.2 1\"/></worldbody></mujoco>");
  sensors::Utm30lxModel lidar(Exact(), rig.sensed.get(), 1);
  const sensors::LidarScan scan = lidar.Scan(0, 0, StillAt(Vector3d(0, 0, 1.0), 0));
  const uint32_t white = scan.Intensity(540);
  CHECK(white > 0u);
  CHECK(scan.Intensity(540 + 60) < white);  // 15 degrees off the normal
  // The dark wall behind (step 540 +- 720 is outside the field; +-135 deg sees it at 45 deg).
  CHECK(scan.Intensity(0) > 0u);
  CHECK(scan.Intensity(0) < white);
}

TEST_CASE("scans are byte-identical for one seed and differ for another", "[sensors]") {
  test::TempDir dir;
  Rig rig = LoadRig(dir, test::BoxRoomWorld(4.0, 2.5));
  const auto origins = StillAt(Vector3d(0.2, 0.1, 1.2), 0.1);
  auto scan = [&](uint64_t seed) {
    return sensors::Utm30lxModel(sensors::LidarConfig{}, rig.sensed.get(), seed)
        .Scan(0, 7, origins);
  };
  const sensors::LidarScan a = scan(42), b = scan(42), c = scan(43);
  REQUIRE(a.range_m.size() == b.range_m.size());
  CHECK(std::memcmp(a.range_m.data(), b.range_m.data(), a.range_m.size() * sizeof(float)) == 0);
  CHECK(a.intensity == b.intensity);
  CHECK(a.range_m != c.range_m);
}
