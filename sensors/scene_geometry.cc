#include "sensors/scene_geometry.h"

#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "sim/sim_error.h"

namespace nodlab::sensors {

using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

std::optional<Shape> AnalyticShape(int type) {
  switch (type) {
    case mjGEOM_PLANE:
      return Shape::kPlane;
    case mjGEOM_SPHERE:
      return Shape::kSphere;
    case mjGEOM_CAPSULE:
      return Shape::kCapsule;
    case mjGEOM_CYLINDER:
      return Shape::kCylinder;
    case mjGEOM_ELLIPSOID:
      return Shape::kEllipsoid;
    default:
      return std::nullopt;
  }
}

void BoxTriangles(const Vector3d& half, const Matrix3d& R, const Vector3d& p, int geom_id,
                  SceneGeometry* out) {
  const int base = static_cast<int>(out->verts.size());
  for (int i = 0; i < 8; ++i) {
    const Vector3d corner((i & 1 ? 1 : -1) * half.x(), (i & 2 ? 1 : -1) * half.y(),
                          (i & 4 ? 1 : -1) * half.z());
    out->verts.push_back(R * corner + p);
  }
  // Two triangles per face; corner index bits are x, y, z.
  static const int kQuads[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                                   {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  for (const auto& q : kQuads) {
    out->faces.emplace_back(base + q[0], base + q[1], base + q[2]);
    out->faces.emplace_back(base + q[0], base + q[2], base + q[3]);
    out->face_geom.insert(out->face_geom.end(), 2, geom_id);
  }
}

void MeshTriangles(const mjModel* m, int geom, const Matrix3d& R, const Vector3d& p,
                   SceneGeometry* out) {
  const int mesh = m->geom_dataid[geom];
  const int base = static_cast<int>(out->verts.size());
  for (int v = 0; v < m->mesh_vertnum[mesh]; ++v) {
    const float* mv = m->mesh_vert + 3 * (m->mesh_vertadr[mesh] + v);
    out->verts.push_back(R * Vector3d(mv[0], mv[1], mv[2]) + p);
  }
  for (int f = 0; f < m->mesh_facenum[mesh]; ++f) {
    const int* mf = m->mesh_face + 3 * (m->mesh_faceadr[mesh] + f);
    out->faces.emplace_back(base + mf[0], base + mf[1], base + mf[2]);
    out->face_geom.push_back(geom);
  }
}

void AddGeom(const mjModel* m, int geom, const Matrix3d& R, const Vector3d& p, SceneGeometry* out) {
  const int type = m->geom_type[geom];
  const Vector3d size(m->geom_size[3 * geom], m->geom_size[3 * geom + 1],
                      m->geom_size[3 * geom + 2]);
  ++out->geom_count;
  if (type == mjGEOM_BOX) return BoxTriangles(size, R, p, geom, out);
  if (type == mjGEOM_MESH) return MeshTriangles(m, geom, R, p, out);
  const std::optional<Shape> shape = AnalyticShape(type);
  if (!shape) {
    const char* name = mj_id2name(m, mjOBJ_GEOM, geom);
    throw sim::SimError("geom '" + std::string(name ? name : std::to_string(geom)) +
                        "': the LiDAR cannot see this geom type (height fields are unsupported)");
  }
  out->analytic.push_back(AnalyticGeom{*shape, size, R, p, geom});
}

}  // namespace

SceneGeometry CollectSceneGeometry(const mjModel* m, int weld_body) {
  SceneGeometry out;
  mjData* d = mj_makeData(m);
  mj_kinematics(m, d);
  const Matrix3d R_world_body =
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * weld_body);
  const Vector3d p_world_body(d->xpos[3 * weld_body], d->xpos[3 * weld_body + 1],
                              d->xpos[3 * weld_body + 2]);
  try {
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->body_weldid[m->geom_bodyid[g]] != weld_body) continue;
      if (m->geom_group[g] < 0 || m->geom_group[g] >= kSensedGroups) continue;
      const Matrix3d R_world_geom =
          Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->geom_xmat + 9 * g);
      const Vector3d p_world_geom(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1],
                                  d->geom_xpos[3 * g + 2]);
      AddGeom(m, g, R_world_body.transpose() * R_world_geom,
              R_world_body.transpose() * (p_world_geom - p_world_body), &out);
    }
  } catch (...) {
    mj_deleteData(d);
    throw;
  }
  mj_deleteData(d);
  return out;
}

}  // namespace nodlab::sensors
