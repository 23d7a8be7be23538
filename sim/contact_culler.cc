#include "sim/contact_culler.h"

#include <algorithm>
#include <cmath>

namespace nodlab::sim {
namespace {

// The near set is recomputed once the vehicle has moved this far, with the reach inflated by as
// much, so a geom cannot come within reach unnoticed between two updates.
constexpr double kSlack_m = 0.1;

Eigen::Vector3d LocalHalfExtents(const mjModel* m, int g) {
  const mjtNum* s = m->geom_size + 3 * g;
  switch (m->geom_type[g]) {
    case mjGEOM_BOX:
    case mjGEOM_ELLIPSOID:
      return {s[0], s[1], s[2]};
    case mjGEOM_SPHERE:
      return Eigen::Vector3d::Constant(s[0]);
    case mjGEOM_CAPSULE:
      return {s[0], s[0], s[0] + s[1]};
    case mjGEOM_CYLINDER:
      return {s[0], s[0], s[1]};
    default:
      return Eigen::Vector3d::Constant(m->geom_rbound[g]);  // meshes, height fields
  }
}

}  // namespace

ContactCuller::ContactCuller(const mjModel* m, const mjData* d, const VehicleLayout& vehicle)
    : vehicle_(vehicle), contact_disabled_by_model_(m->opt.disableflags & mjDSBL_CONTACT) {
  double max_margin = 0.0;
  for (int g = 0; g < m->ngeom; ++g) max_margin = std::max(max_margin, m->geom_margin[g]);
  for (int g = 0; g < m->ngeom; ++g) {
    if (!m->geom_contype[g] && !m->geom_conaffinity[g]) continue;
    const Eigen::Vector3d center(d->geom_xpos + 3 * g);
    if (vehicle.IsVehicleGeom(m, g)) {
      // Chain of body offsets up to the airframe: a bound whatever the joint angles.
      double reach =
          (center - Eigen::Vector3d(d->xpos + 3 * m->geom_bodyid[g])).norm() + m->geom_rbound[g];
      for (int b = m->geom_bodyid[g]; b != vehicle.body_id; b = m->body_parentid[b]) {
        reach +=
            (Eigen::Vector3d(d->xpos + 3 * b) - Eigen::Vector3d(d->xpos + 3 * m->body_parentid[b]))
                .norm();
      }
      reach_m_ = std::max(reach_m_, reach);
      continue;
    }
    WorldGeom w{
        g, m->geom_contype[g], m->geom_conaffinity[g], m->geom_type[g] == mjGEOM_PLANE, {}, {}, {}};
    const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->geom_xmat + 9 * g);
    if (w.is_plane) {
      w.normal = R.col(2);
      w.point = center;
    } else {
      const Eigen::Vector3d half = R.cwiseAbs() * LocalHalfExtents(m, g);
      w.box = Eigen::AlignedBox3d(center - half, center + half);
    }
    geoms_.push_back(w);
  }
  reach_m_ += max_margin;
}

void ContactCuller::Update(mjModel* m, const mjData* d) {
  const Eigen::Vector3d p(d->qpos + vehicle_.root_qpos_adr);
  if ((p - culled_at_m_).norm() < kSlack_m) return;
  culled_at_m_ = p;
  const double reach = reach_m_ + kSlack_m;
  near_count_ = 0;
  for (const WorldGeom& w : geoms_) {
    // Behind a plane counts as near: MuJoCo's planes are half-spaces.
    const bool near = w.is_plane ? w.normal.dot(p - w.point) <= reach
                                 : w.box.squaredExteriorDistance(p) <= reach * reach;
    m->geom_contype[w.id] = near ? w.contype : 0;
    m->geom_conaffinity[w.id] = near ? w.conaffinity : 0;
    near_count_ += near;
  }
  if (near_count_ == 0 || contact_disabled_by_model_) {
    m->opt.disableflags |= mjDSBL_CONTACT;
  } else {
    m->opt.disableflags &= ~mjDSBL_CONTACT;
  }
}

}  // namespace nodlab::sim
