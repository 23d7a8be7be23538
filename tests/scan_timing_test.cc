// Per-ray timing: every step of a scan is cast from the pose the LiDAR has at that step's own
// instant, so a moving sensor sees the motion distortion that LOAM must remove. Checked against
// the analytic scan of a box room from a sensor that translates and yaws at constant rates.
#include <catch2/catch.hpp>

#include <cmath>

#include "sensors/lidar_mount.h"
#include "sensors/motion_history.h"
#include "sensors/sensed_world.h"
#include "sensors/sensor_rig.h"
#include "sensors/utm30lx_model.h"
#include "sim/world_model.h"
#include "tests/test_support.h"

using namespace nodlab;
using Eigen::Vector3d;
using sensors::Utm30lx;

namespace {

constexpr double kHalfX = 6.0, kHalfY = 4.0;
constexpr double kSpeedMps = 2.0, kYawRateRadps = 1.0;
const Vector3d kLidarOnBody(0.28, 0.0, -0.02);

// The airframe flies along world x while yawing; the body origin at t.
sensors::MotionSample Truth(double t) {
  sensors::MotionSample s;
  s.t_s = t;
  s.p_world_body = Vector3d(-2.0 + kSpeedMps * t, 0.5, 1.5);
  s.q_world_body = Eigen::AngleAxisd(0.2 + kYawRateRadps * t, Vector3d::UnitZ());
  return s;
}

}  // namespace

TEST_CASE("a scan from a moving sensor shows the analytically expected distortion", "[sensors]") {
  test::TempDir dir;
  const sim::WorldModel world =
      sim::WorldModel::Load(dir.Write("room.xml", test::BoxRoomWorld(kHalfX, kHalfY)),
                            test::SourcePath("sim/uav_hframe/hframe.xml"));
  const sensors::SensedWorld sensed(world.model(), -1);
  sensors::LidarConfig config;
  config.noise = config.quantise = config.mixed_pixels = false;
  sensors::Utm30lxModel lidar(config, &sensed, 1);

  sensors::LidarMount mount;
  mount.T_body_hinge.translation() = kLidarOnBody;
  // Physics samples at 1 ms; the scan starts between two of them.
  sensors::MotionHistory history(1.0);
  for (int k = 0; k <= 40; ++k) history.Add(Truth(0.001 * k));
  const double t_start = 0.0104;
  std::vector<sensors::BeamOrigin> origins;
  sensors::ScanOrigins(history, mount, t_start, &origins);
  const sensors::LidarScan moving = lidar.Scan(t_start, 0, origins);

  double worst = 0.0, distortion = 0.0;
  const std::vector<sensors::BeamOrigin> frozen(Utm30lx::kSteps, origins.front());
  const sensors::LidarScan still = lidar.Scan(t_start, 0, frozen);
  for (int i = 0; i < Utm30lx::kSteps; ++i) {
    const sensors::MotionSample s = Truth(moving.StepTime(i));
    const Vector3d o = s.p_world_body + s.q_world_body * kLidarOnBody;
    const double yaw = 0.2 + kYawRateRadps * moving.StepTime(i);
    const double expected =
        test::BoxRoomDistance(kHalfX, kHalfY, o.x(), o.y(), yaw + Utm30lx::StepAngleRad(i));
    worst = std::max(worst, std::abs(moving.Range(i) - expected));
    distortion = std::max(distortion, double{std::abs(moving.Range(i) - still.Range(i))});
  }
  INFO("worst error " << worst << " m, largest distortion " << distortion << " m");
  CHECK(worst < 2e-5);  // float storage of ranges up to 10 m
  // The scan lasts 18.75 ms: 37 mm of travel and 19 mrad of yaw, so walls shift by centimetres.
  CHECK(distortion > 0.03);
  CHECK(moving.t_s == t_start);
  CHECK(moving.StepTime(1080) == Approx(t_start + 1080 * 0.025 / 1440).epsilon(1e-12));
}

TEST_CASE("the mount read from the model places the optical centre where MuJoCo does",
          "[sensors]") {
  test::TempDir dir;
  const std::string room = dir.Write("room.xml", test::BoxRoomWorld(3, 3));
  for (sim::ServoAxis axis : {sim::ServoAxis::kNod, sim::ServoAxis::kTurn}) {
    const sim::WorldModel world =
        sim::WorldModel::Load(room, test::SourcePath("sim/uav_hframe/hframe.xml"), axis);
    const mjModel* m = world.model();
    const sim::VehicleLayout v = sim::FindVehicle(m);
    const sensors::LidarMount mount = sensors::MountFromModel(m, v);
    CHECK(mount.axis_hinge.isApprox(axis == sim::ServoAxis::kNod ? Vector3d::UnitY()
                                                                 : Vector3d::UnitX()));
    mjData* d = mj_makeData(m);
    d->qpos[v.root_qpos_adr + 2] = 1.0;
    d->qpos[v.root_qpos_adr + 3] = std::cos(0.3);
    d->qpos[v.root_qpos_adr + 6] = std::sin(0.3);
    for (double angle : {-1.4, -0.5, 0.0, 0.7, 1.5}) {
      d->qpos[v.servo_qpos_adr] = angle;
      mj_kinematics(m, d);
      const Eigen::Matrix3d R_world_body =
          Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * v.body_id);
      const Vector3d p_world_body(d->xpos + 3 * v.body_id);
      const Eigen::Matrix3d R_world_site = Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(
          d->site_xmat + 9 * v.lidar_site_id);
      const Vector3d p_world_site(d->site_xpos + 3 * v.lidar_site_id);
      const Eigen::Isometry3d T = mount.BodyFromLidar(angle);
      CHECK((R_world_body * T.translation() + p_world_body - p_world_site).norm() < 1e-12);
      CHECK((R_world_body * T.linear() - R_world_site).norm() < 1e-12);
    }
    mj_deleteData(d);
  }
}
