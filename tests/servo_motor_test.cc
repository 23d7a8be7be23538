// The AX-18A: its torque-speed line, the nodding pattern, and in MuJoCo its speed and stall limits
// with the LiDAR's inertia, and the reaction each reversal puts on the airframe.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <vector>

#include "sim/servo_motor.h"
#include "sim/vehicle.h"
#include "sim/world_model.h"
#include "tests/test_support.h"

using namespace nodlab;

TEST_CASE("the servo's torque follows the DC motor line of the datasheet") {
  sim::ServoMotorConfig frictionless;
  frictionless.gear_friction_nm = 0.0;
  const sim::ServoMotor servo{frictionless};
  const double w0 = 97.0 * 2.0 * M_PI / 60.0;
  CHECK(servo.Torque(1.0, 0.0, 0.0) == Approx(1.8));               // stall
  CHECK(servo.Torque(1.0, 0.0, w0) == Approx(0.0).margin(1e-12));  // no-load speed
  CHECK(servo.Torque(1.0, 0.0, w0 / 2) == Approx(0.9));
  // Gear friction opposes motion: at speed it takes its full value off the motor torque.
  const sim::ServoMotor with_friction{sim::ServoMotorConfig{}};
  CHECK(with_friction.Torque(1.0, 0.0, w0 / 2) == Approx(0.9 - 0.002));
  CHECK(with_friction.Torque(-1.0, 0.0, -w0 / 2) == Approx(-0.9 + 0.002));
  CHECK(with_friction.Torque(0.0, 0.0, 0.0) == 0.0);
  CHECK(servo.Torque(-1.0, 0.0, 0.0) == Approx(-1.8));
  CHECK(servo.Torque(0.3, 0.3, 0.0) == Approx(0.0).margin(1e-12));
  CHECK(servo.Torque(0.025, 0.0, 0.0) == Approx(0.9));  // half the full-voltage error
}

TEST_CASE("the nod goal sweeps limit to limit at the sweep rate, starting level") {
  sim::NodConfig nod;  // +-90 deg, 1 sweep per second: pi rad/s
  CHECK(sim::NodGoal(nod, 0.0) == Approx(0.0).margin(1e-12));
  CHECK(sim::NodGoal(nod, 0.25) == Approx(M_PI / 4));
  CHECK(sim::NodGoal(nod, 0.5) == Approx(M_PI / 2));
  CHECK(sim::NodGoal(nod, 1.0) == Approx(0.0).margin(1e-9));
  CHECK(sim::NodGoal(nod, 1.5) == Approx(-M_PI / 2));
  CHECK(sim::NodGoal(nod, 2.5) == Approx(M_PI / 2));
  nod.enabled = false;
  CHECK(sim::NodGoal(nod, 0.5) == 0.0);
  sim::NodConfig above{true, 0.2, 1.0, 2.0};
  CHECK(sim::NodGoal(above, 0.0) == Approx(0.2));
  CHECK(sim::NodGoal(above, 0.5) == Approx(1.0));
}

namespace {

struct ServoRig {
  test::TempDir dir;
  sim::WorldModel world = sim::WorldModel::Load(dir.Write("room.xml", test::BoxRoomWorld(3, 3)),
                                                test::SourcePath("sim/uav_hframe/hframe.xml"));
  std::unique_ptr<mjModel, void (*)(mjModel*)> m{mj_copyModel(nullptr, world.model()),
                                                 mj_deleteModel};
  std::unique_ptr<mjData, void (*)(mjData*)> d{mj_makeData(m.get()), mj_deleteData};
  sim::VehicleLayout v = sim::FindVehicle(m.get());
  sim::ServoMotor servo{sim::ServoMotorConfig{}};

  explicit ServoRig(bool weightless) {
    if (weightless) m->opt.gravity[2] = 0.0;
    d->qpos[v.root_qpos_adr + 2] = 1.5;
  }
  double angle() const { return d->qpos[v.servo_qpos_adr]; }
  double rate() const { return d->qvel[v.servo_qvel_adr]; }
  void Step(double goal, bool hold_airframe) {
    d->ctrl[v.servo_actuator_id] = servo.Torque(goal, angle(), rate());
    mj_step(m.get(), d.get());
    if (hold_airframe) {
      for (int i = 0; i < 6; ++i) d->qvel[v.root_qvel_adr + i] = 0.0;
      d->qpos[v.root_qpos_adr + 0] = d->qpos[v.root_qpos_adr + 1] = 0.0;
      d->qpos[v.root_qpos_adr + 2] = 1.5;
      d->qpos[v.root_qpos_adr + 3] = 1.0;
      d->qpos[v.root_qpos_adr + 4] = d->qpos[v.root_qpos_adr + 5] = d->qpos[v.root_qpos_adr + 6] =
          0;
    }
  }
};

}  // namespace

TEST_CASE("loaded with the LiDAR the servo reaches close to its 97 rpm no-load speed, no more") {
  ServoRig rig(false);
  rig.d->qpos[rig.v.servo_qpos_adr] = -2.0;
  double peak = 0.0;
  for (int i = 0; i < 600; ++i) {
    rig.Step(2.5, true);
    peak = std::max(peak, rig.rate());
  }
  const double w0 = 97.0 * 2.0 * M_PI / 60.0;
  CHECK(peak <= w0);
  CHECK(peak > 0.9 * w0);
}

TEST_CASE("against its end stop the servo pushes with its 1.8 N m stall torque") {
  ServoRig rig(false);
  for (int i = 0; i < 2000; ++i) rig.Step(3.0, true);  // goal beyond the 150-degree joint limit
  // MuJoCo's joint limits are soft: 1.8 N m presses a little way past the 150-degree stop.
  CHECK(rig.angle() == Approx(2.618).margin(0.03));
  CHECK(std::abs(rig.rate()) < 1e-3);
  CHECK(rig.d->actuator_force[rig.v.servo_actuator_id] == Approx(1.8).epsilon(0.01));
}

TEST_CASE("each reversal of the nod pushes back on the airframe") {
  // Weightless and unpowered, airframe and LiDAR together keep zero angular momentum, so every
  // reversal of the LiDAR's swing must show up as a kick in the airframe's own rotation.
  ServoRig rig(true);
  const sim::NodConfig nod;  // reversals at t = 0.5 s, 1.5 s, 2.5 s
  std::vector<double> pitch_rate;
  double max_momentum = 0.0;
  for (int i = 0; i < 3000; ++i) {
    rig.Step(sim::NodGoal(nod, i * rig.m->opt.timestep), false);
    pitch_rate.push_back(rig.d->qvel[rig.v.root_qvel_adr + 4]);
    mj_subtreeVel(rig.m.get(), rig.d.get());
    max_momentum =
        std::max(max_momentum, Eigen::Vector3d(rig.d->subtree_angmom + 3 * rig.v.body_id).norm());
  }
  // The swinging LiDAR carries ~1e-3 N m s; Euler steps of 1 ms keep the total within 2% of it.
  CHECK(max_momentum < 2e-5);
  for (int reversal : {500, 1500, 2500}) {
    INFO("reversal at step " << reversal);
    CHECK(std::abs(pitch_rate[reversal + 60] - pitch_rate[reversal - 10]) > 0.01);
  }
  // The servo itself sweeps at the commanded pi rad/s between reversals.
  CHECK(std::abs(rig.rate()) == Approx(M_PI).epsilon(0.01));
}
