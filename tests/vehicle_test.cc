// The H-frame airframe against its parts list and the paper's design: balance, mass, width,
// thrust-to-weight, and that hovering takes exactly the vehicle's weight in thrust.
#include <catch2/catch.hpp>

#include <cmath>

#include "sim/simulation.h"
#include "sim/vehicle.h"
#include "sim/world_model.h"
#include "tests/test_support.h"

using namespace nodlab;

namespace {
sim::WorldModel RoomWithVehicle(const test::TempDir& dir) {
  return sim::WorldModel::Load(dir.Write("room.xml", test::BoxRoomWorld(3, 3)),
                               test::SourcePath("sim/uav_hframe/hframe.xml"));
}
}  // namespace

TEST_CASE("the centre of gravity lies within 1 cm of the rotors' geometric centre") {
  test::TempDir dir;
  const sim::WorldModel world = RoomWithVehicle(dir);
  const mjModel* m = world.model();
  const sim::VehicleLayout v = sim::FindVehicle(m);
  // Geometric centre: the centroid of the four rotor hubs, straight from the model's sites.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const char* name : {"uav_rotor_fl", "uav_rotor_fr", "uav_rotor_rl", "uav_rotor_rr"}) {
    centroid += Eigen::Vector3d(m->site_pos + 3 * mj_name2id(m, mjOBJ_SITE, name)) / 4.0;
  }
  const double horizontal_offset = (v.com_body_m - centroid).head<2>().norm();
  INFO("COM " << v.com_body_m.transpose() << ", rotor centroid " << centroid.transpose());
  CHECK(horizontal_offset < 0.01);
  CHECK(std::abs(v.com_body_m.z()) < 0.03);
}

TEST_CASE("mass, width and thrust-to-weight match the parts list and the paper") {
  test::TempDir dir;
  const sim::WorldModel world = RoomWithVehicle(dir);
  const mjModel* m = world.model();
  const sim::VehicleLayout v = sim::FindVehicle(m);
  // Parts list in hframe.xml: 200+2*60+4*(70+12+25+15)+210+40+55+30+38+250+530+20+60 g.
  CHECK(v.rigid_body.mass_kg == Approx(2.041).margin(1e-6));
  double half_width = 0.0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (!v.IsVehicleGeom(m, g) || m->geom_type[g] != mjGEOM_CYLINDER) continue;
    half_width = std::max(half_width, std::abs(m->geom_pos[3 * g + 1]) + m->geom_size[3 * g]);
  }
  CHECK(2.0 * half_width <= 0.600);
  CHECK(2.0 * half_width > 0.55);
  const double thrust_to_weight = 4.0 * v.max_rotor_thrust_n / (v.rigid_body.mass_kg * 9.81);
  CHECK(thrust_to_weight == Approx(2.0).margin(0.05));
  // The LiDAR sits ahead of the front props, so its 180-degree front view is clear of them.
  const Eigen::Vector3d lidar(m->body_pos + 3 * mj_name2id(m, mjOBJ_BODY, "uav_lidar"));
  CHECK(lidar.x() > v.rotors[0].xy_from_com_m.x() + 0.1016);
}

TEST_CASE("hover thrust equals weight") {
  test::TempDir dir;
  const sim::WorldModel world = RoomWithVehicle(dir);
  sim::FlightSetup setup;
  setup.nod.enabled = false;
  setup.mission.takeoff_height_m = 1.5;
  setup.mission.settle_s = 20.0;
  sim::Simulation sim(world, setup);
  const sim::VehicleLayout& v = sim.vehicle();
  while (sim.time_s() < 12.0) sim.Step();  // climb ~3 s, then hover
  double thrust_sum = 0.0;
  int samples = 0;
  while (sim.time_s() < 14.0) {
    sim.Step();
    for (int id : v.rotor_actuator_ids) thrust_sum += sim.data()->actuator_force[id];
    ++samples;
  }
  const double weight = v.rigid_body.mass_kg * 9.81;
  CHECK(thrust_sum / samples == Approx(weight).epsilon(0.002));
  CHECK((sim.body_pose().p_world_m - Eigen::Vector3d(0, 0, 1.5)).norm() < 0.005);
}
