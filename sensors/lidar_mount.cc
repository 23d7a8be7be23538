#include "sensors/lidar_mount.h"

#include <Eigen/Geometry>

#include "sim/sim_error.h"

namespace nodlab::sensors {
namespace {

Eigen::Vector3d Vec(const mjtNum* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }
Eigen::Quaterniond Quat(const mjtNum* q) { return Eigen::Quaterniond(q[0], q[1], q[2], q[3]); }

Eigen::Isometry3d Pose(const mjtNum* pos, const mjtNum* quat) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Quat(quat).normalized().toRotationMatrix();
  T.translation() = Vec(pos);
  return T;
}

}  // namespace

LidarMount MountFromModel(const mjModel* m, const sim::VehicleLayout& vehicle) {
  const int site = vehicle.lidar_site_id;
  const int lidar_body = m->site_bodyid[site];
  const int joint = m->body_jntadr[lidar_body];
  if (m->body_parentid[lidar_body] != vehicle.body_id || m->body_jntnum[lidar_body] != 1 ||
      m->jnt_type[joint] != mjJNT_HINGE || m->jnt_qposadr[joint] != vehicle.servo_qpos_adr) {
    throw sim::SimError(
        "vehicle model: the LiDAR's optical site must be on a body hinged to the airframe by the "
        "servo joint");
  }
  // MuJoCo turns the child body about the joint's anchor point, given in the child's frame.
  const Eigen::Vector3d anchor = Vec(m->jnt_pos + 3 * joint);
  LidarMount mount;
  mount.T_body_hinge = Pose(m->body_pos + 3 * lidar_body, m->body_quat + 4 * lidar_body) *
                       Eigen::Translation3d(anchor);
  mount.axis_hinge = Vec(m->jnt_axis + 3 * joint).normalized();
  mount.T_hinge_lidar =
      Eigen::Translation3d(-anchor) * Pose(m->site_pos + 3 * site, m->site_quat + 4 * site);
  return mount;
}

}  // namespace nodlab::sensors
