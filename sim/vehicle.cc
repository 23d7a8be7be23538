#include "sim/vehicle.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "sim/sim_error.h"

namespace nodlab::sim {
namespace {

int RequireId(const mjModel* m, mjtObj type, const char* name) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) throw SimError(std::string("vehicle model has no '") + name + "'");
  return id;
}

// Lowest world z of a geom: exact for primitives, the bounding sphere for meshes.
double LowestPointZ(const mjModel* m, const mjData* d, int g) {
  const mjtNum* s = m->geom_size + 3 * g;
  const mjtNum* R = d->geom_xmat + 9 * g;  // row-major; row 2 holds the z components of the axes
  const Eigen::Vector3d axis_z(std::abs(R[6]), std::abs(R[7]), std::abs(R[8]));
  double depth = m->geom_rbound[g];
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE:
      depth = s[0];
      break;
    case mjGEOM_CAPSULE:
      depth = s[0] + axis_z.z() * s[1];
      break;
    case mjGEOM_CYLINDER:
      depth = axis_z.z() * s[1] + s[0] * std::sqrt(std::max(0.0, 1.0 - axis_z.z() * axis_z.z()));
      break;
    case mjGEOM_BOX:
      depth = axis_z.dot(Eigen::Vector3d(s[0], s[1], s[2]));
      break;
    case mjGEOM_ELLIPSOID:
      depth = Eigen::Vector3d(R[6] * s[0], R[7] * s[1], R[8] * s[2]).norm();
      break;
    default:
      break;
  }
  return d->geom_xpos[3 * g + 2] - depth;
}

}  // namespace

VehicleLayout FindVehicle(const mjModel* m) {
  VehicleLayout v;
  v.body_id = RequireId(m, mjOBJ_BODY, "uav");
  const int root_joint = m->body_jntadr[v.body_id];
  if (root_joint < 0 || m->jnt_type[root_joint] != mjJNT_FREE) {
    throw SimError("vehicle model: body 'uav' must have a free joint");
  }
  v.root_qpos_adr = m->jnt_qposadr[root_joint];
  v.root_qvel_adr = m->jnt_dofadr[root_joint];
  v.imu_site_id = RequireId(m, mjOBJ_SITE, "uav_imu");
  v.lidar_site_id = RequireId(m, mjOBJ_SITE, "uav_lidar_optical");
  const int servo_joint = RequireId(m, mjOBJ_JOINT, "uav_servo");
  v.servo_qpos_adr = m->jnt_qposadr[servo_joint];
  v.servo_qvel_adr = m->jnt_dofadr[servo_joint];
  v.servo_actuator_id = RequireId(m, mjOBJ_ACTUATOR, "uav_servo");

  // Mass properties of the whole airframe at the reference pose, from MuJoCo's own composite.
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m), mj_deleteData);
  mj_resetData(m, d.get());
  d->qpos[v.root_qpos_adr + 0] = 0.0;
  d->qpos[v.root_qpos_adr + 1] = 0.0;
  d->qpos[v.root_qpos_adr + 2] = 0.0;
  mj_forward(m, d.get());
  const Eigen::Map<const Eigen::Vector3d> origin(d->xpos + 3 * v.body_id);
  const Eigen::Map<const Eigen::Vector3d> com(d->subtree_com + 3 * v.body_id);
  v.com_body_m = com - origin;  // identity orientation at the reference pose
  v.rigid_body.mass_kg = m->body_subtreemass[v.body_id];
  v.rigid_body.gravity_mps2 = -m->opt.gravity[2];
  // Composite inertia about the COM: each body's principal inertia rotated into world (= body)
  // axes, moved to the COM by the parallel-axis theorem.
  using RowMajor3 = Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>;
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  for (int b = v.body_id; b < m->nbody; ++b) {
    if (m->body_rootid[b] != v.body_id) continue;
    const Eigen::Map<const RowMajor3> R(d->ximat + 9 * b);
    const Eigen::Vector3d principal(m->body_inertia + 3 * b);
    const Eigen::Vector3d r = Eigen::Vector3d(d->xipos + 3 * b) - com;
    inertia +=
        R * principal.asDiagonal() * R.transpose() +
        m->body_mass[b] * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  v.rigid_body.inertia_kgm2 = inertia;

  double lowest = 0.0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (v.IsVehicleGeom(m, g) && (m->geom_contype[g] || m->geom_conaffinity[g])) {
      lowest = std::min(lowest, LowestPointZ(m, d.get(), g));
    }
  }
  v.rest_height_m = -lowest;

  static const char* kRotors[4] = {"uav_rotor_fl", "uav_rotor_fr", "uav_rotor_rl", "uav_rotor_rr"};
  for (int i = 0; i < 4; ++i) {
    const int act = RequireId(m, mjOBJ_ACTUATOR, kRotors[i]);
    const int site = RequireId(m, mjOBJ_SITE, kRotors[i]);
    v.rotor_actuator_ids[i] = act;
    const Eigen::Vector3d hub = Eigen::Vector3d(d->site_xpos + 3 * site) - com;
    v.rotors[i].xy_from_com_m = hub.head<2>();
    v.rotors[i].yaw_torque_per_n_m = m->actuator_gear[6 * act + 5];
    v.max_rotor_thrust_n = m->actuator_ctrlrange[2 * act + 1];
  }
  return v;
}

}  // namespace nodlab::sim
