#include "sensors/ray_scene.h"

#include <algorithm>
#include <cassert>
#include <limits>
#include <string>
#include <vector>

#include <embree3/rtcore.h>
#include <Eigen/Geometry>

#include "sensors/geom_intersect.h"
#include "sim/sim_error.h"

namespace nodlab::sensors {

using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

// Unbounded planes are cut at this half-size, beyond the sensor's 60 m reach from anywhere a
// vehicle can fly in a world of a few hundred metres.
constexpr double kPlaneFarM = 1e4;
constexpr int kSensedGroups = 3;  // groups 0..2

// One analytic geom, with its pose in the scene frame.
struct AnalyticGeom {
  Shape shape;
  Vector3d size;
  Matrix3d R;  // scene from geom
  Vector3d p;
  int geom_id;
};

std::optional<LocalHit> CastAnalytic(const AnalyticGeom& g, const Vector3d& o, const Vector3d& d) {
  std::optional<LocalHit> hit =
      IntersectShape(g.shape, g.size, g.R.transpose() * (o - g.p), g.R.transpose() * d);
  if (hit) hit->normal = g.R * hit->normal;
  return hit;
}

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

void BoundsCallback(const RTCBoundsFunctionArguments* args) {
  const auto* g = static_cast<const AnalyticGeom*>(args->geometryUserPtr);
  const Vector3d half = g->R.cwiseAbs() * ShapeHalfExtents(g->shape, g->size, kPlaneFarM);
  const Vector3d lo = g->p - half;
  const Vector3d hi = g->p + half;
  RTCBounds* b = args->bounds_o;
  // Widened by a float ulp so rounding never cuts a surface off.
  b->lower_x = std::nextafter(static_cast<float>(lo.x()), -INFINITY);
  b->lower_y = std::nextafter(static_cast<float>(lo.y()), -INFINITY);
  b->lower_z = std::nextafter(static_cast<float>(lo.z()), -INFINITY);
  b->upper_x = std::nextafter(static_cast<float>(hi.x()), INFINITY);
  b->upper_y = std::nextafter(static_cast<float>(hi.y()), INFINITY);
  b->upper_z = std::nextafter(static_cast<float>(hi.z()), INFINITY);
}

// Called for single rays and for packets; each valid lane is intersected in double precision.
void IntersectCallback(const RTCIntersectFunctionNArguments* args) {
  const auto* g = static_cast<const AnalyticGeom*>(args->geometryUserPtr);
  RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, args->N);
  RTCHitN* hits = RTCRayHitN_HitN(args->rayhit, args->N);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const RTCRay ray = rtcGetRayFromRayN(rays, args->N, i);
    const std::optional<LocalHit> hit = CastAnalytic(*g, Vector3d(ray.org_x, ray.org_y, ray.org_z),
                                                     Vector3d(ray.dir_x, ray.dir_y, ray.dir_z));
    if (!hit || hit->distance < ray.tnear || hit->distance > ray.tfar) continue;
    RTCRayN_tfar(rays, args->N, i) = static_cast<float>(hit->distance);
    RTCHit h;
    h.Ng_x = static_cast<float>(hit->normal.x());
    h.Ng_y = static_cast<float>(hit->normal.y());
    h.Ng_z = static_cast<float>(hit->normal.z());
    h.u = h.v = 0.0f;
    h.primID = args->primID;
    h.geomID = args->geomID;
    h.instID[0] = args->context->instID[0];
    rtcCopyHitToHitN(hits, &h, args->N, i);
  }
}

void BoxTriangles(const Vector3d& half, const Matrix3d& R, const Vector3d& p, int geom_id,
                  std::vector<Vector3d>* verts, std::vector<Eigen::Vector3i>* faces,
                  std::vector<int>* face_geom) {
  const int base = static_cast<int>(verts->size());
  for (int i = 0; i < 8; ++i) {
    const Vector3d corner((i & 1 ? 1 : -1) * half.x(), (i & 2 ? 1 : -1) * half.y(),
                          (i & 4 ? 1 : -1) * half.z());
    verts->push_back(R * corner + p);
  }
  // Two triangles per face; corner index bits are x, y, z.
  static const int kQuads[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                                   {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  for (const auto& q : kQuads) {
    faces->emplace_back(base + q[0], base + q[1], base + q[2]);
    faces->emplace_back(base + q[0], base + q[2], base + q[3]);
    face_geom->insert(face_geom->end(), 2, geom_id);
  }
}

void MeshTriangles(const mjModel* m, int geom, const Matrix3d& R, const Vector3d& p,
                   std::vector<Vector3d>* verts, std::vector<Eigen::Vector3i>* faces,
                   std::vector<int>* face_geom) {
  const int mesh = m->geom_dataid[geom];
  const int base = static_cast<int>(verts->size());
  for (int v = 0; v < m->mesh_vertnum[mesh]; ++v) {
    const float* mv = m->mesh_vert + 3 * (m->mesh_vertadr[mesh] + v);
    verts->push_back(R * Vector3d(mv[0], mv[1], mv[2]) + p);
  }
  for (int f = 0; f < m->mesh_facenum[mesh]; ++f) {
    const int* mf = m->mesh_face + 3 * (m->mesh_faceadr[mesh] + f);
    faces->emplace_back(base + mf[0], base + mf[1], base + mf[2]);
    face_geom->push_back(geom);
  }
}

}  // namespace

struct RayScene::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<Vector3d> verts;
  std::vector<Eigen::Vector3i> faces;
  std::vector<int> face_geom;
  std::vector<Vector3d> face_normal;  // unit, from the double vertices
  unsigned triangle_geom_id = RTC_INVALID_GEOMETRY_ID;
  // Indexed by Embree geometry id; null for the triangle geometry. Stable addresses for Embree.
  std::vector<std::unique_ptr<AnalyticGeom>> analytic;
  int geom_count = 0;

  Impl() {
    device = rtcNewDevice("threads=1");
    if (!device) throw sim::SimError("Embree: cannot create a device");
    scene = rtcNewScene(device);
    rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
  }
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }

  void AddGeom(const mjModel* m, int geom, const Matrix3d& R, const Vector3d& p);
  void Commit();
  RayHit Refine(unsigned geom_id, unsigned prim_id, float tfar, const Vector3d& Ng,
                const Vector3d& o, const Vector3d& d) const;
};

void RayScene::Impl::AddGeom(const mjModel* m, int geom, const Matrix3d& R, const Vector3d& p) {
  const int type = m->geom_type[geom];
  const Vector3d size(m->geom_size[3 * geom], m->geom_size[3 * geom + 1],
                      m->geom_size[3 * geom + 2]);
  ++geom_count;
  if (type == mjGEOM_BOX) return BoxTriangles(size, R, p, geom, &verts, &faces, &face_geom);
  if (type == mjGEOM_MESH) return MeshTriangles(m, geom, R, p, &verts, &faces, &face_geom);
  const std::optional<Shape> shape = AnalyticShape(type);
  if (!shape) {
    const char* name = mj_id2name(m, mjOBJ_GEOM, geom);
    throw sim::SimError("geom '" + std::string(name ? name : std::to_string(geom)) +
                        "': the LiDAR cannot see this geom type (height fields are unsupported)");
  }
  auto g = std::make_unique<AnalyticGeom>(AnalyticGeom{*shape, size, R, p, geom});
  RTCGeometry eg = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(eg, 1);
  rtcSetGeometryUserData(eg, g.get());
  rtcSetGeometryBoundsFunction(eg, BoundsCallback, nullptr);
  rtcSetGeometryIntersectFunction(eg, IntersectCallback);
  rtcCommitGeometry(eg);
  const unsigned id = rtcAttachGeometry(scene, eg);
  rtcReleaseGeometry(eg);
  if (analytic.size() <= id) analytic.resize(id + 1);
  analytic[id] = std::move(g);
}

void RayScene::Impl::Commit() {
  for (const Eigen::Vector3i& f : faces) {
    face_normal.push_back(
        (verts[f[1]] - verts[f[0]]).cross(verts[f[2]] - verts[f[0]]).normalized());
  }
  if (!faces.empty()) {
    RTCGeometry eg = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(
        eg, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), verts.size()));
    for (size_t i = 0; i < verts.size(); ++i) {
      for (int k = 0; k < 3; ++k) vb[3 * i + k] = static_cast<float>(verts[i][k]);
    }
    auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        eg, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), faces.size()));
    for (size_t i = 0; i < faces.size(); ++i) {
      for (int k = 0; k < 3; ++k) ib[3 * i + k] = static_cast<unsigned>(faces[i][k]);
    }
    rtcCommitGeometry(eg);
    triangle_geom_id = rtcAttachGeometry(scene, eg);
    rtcReleaseGeometry(eg);
  }
  rtcCommitScene(scene);
}

// Embree decided which primitive is first (in float); the distance and normal are recomputed in
// double from the primitive itself.
RayHit RayScene::Impl::Refine(unsigned geom_id, unsigned prim_id, float tfar, const Vector3d& Ng,
                              const Vector3d& o, const Vector3d& d) const {
  if (geom_id == triangle_geom_id) {
    const Vector3d& n = face_normal[prim_id];
    return RayHit{(verts[faces[prim_id][0]] - o).dot(n) / d.dot(n), face_geom[prim_id], n};
  }
  const AnalyticGeom& g = *analytic[geom_id];
  if (const std::optional<LocalHit> hit = CastAnalytic(g, o, d)) {
    return RayHit{hit->distance, g.geom_id, hit->normal};
  }
  // Only a ray grazing the shape, where float and double disagree, gets here.
  return RayHit{tfar, g.geom_id, Ng.normalized()};
}

RayScene::RayScene(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RayScene::RayScene(RayScene&&) noexcept = default;
RayScene& RayScene::operator=(RayScene&&) noexcept = default;
RayScene::~RayScene() = default;

namespace {

// Adds each sensed geom welded to `weld_body`, in the frame of that body.
std::unique_ptr<RayScene::Impl> BuildScene(const mjModel* m, int weld_body) {
  auto impl = std::make_unique<RayScene::Impl>();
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
      impl->AddGeom(m, g, R_world_body.transpose() * R_world_geom,
                    R_world_body.transpose() * (p_world_geom - p_world_body));
    }
  } catch (...) {
    mj_deleteData(d);
    throw;
  }
  mj_deleteData(d);
  impl->Commit();
  return impl;
}

}  // namespace

RayScene RayScene::StaticWorld(const mjModel* m) { return RayScene(BuildScene(m, 0)); }

RayScene RayScene::RigidBody(const mjModel* m, int body_id) {
  return RayScene(BuildScene(m, m->body_weldid[body_id]));
}

namespace {

void SetRay(const Vector3d& o, const Vector3d& d, double min_m, double max_m, RTCRayN* rays,
            unsigned N, unsigned i) {
  RTCRayN_org_x(rays, N, i) = static_cast<float>(o.x());
  RTCRayN_org_y(rays, N, i) = static_cast<float>(o.y());
  RTCRayN_org_z(rays, N, i) = static_cast<float>(o.z());
  RTCRayN_dir_x(rays, N, i) = static_cast<float>(d.x());
  RTCRayN_dir_y(rays, N, i) = static_cast<float>(d.y());
  RTCRayN_dir_z(rays, N, i) = static_cast<float>(d.z());
  RTCRayN_tnear(rays, N, i) = static_cast<float>(min_m);
  RTCRayN_tfar(rays, N, i) = static_cast<float>(max_m);
  RTCRayN_mask(rays, N, i) = 0xFFFFFFFFu;
  RTCRayN_time(rays, N, i) = 0.0f;
  RTCRayN_flags(rays, N, i) = 0;
  RTCRayN_id(rays, N, i) = i;
}

}  // namespace

std::optional<RayHit> RayScene::Cast(const Vector3d& origin, const Vector3d& dir,
                                     double min_range_m, double max_range_m) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  SetRay(origin, dir, min_range_m, max_range_m, reinterpret_cast<RTCRayN*>(&rh.ray), 1, 0);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  const RayHit hit = impl_->Refine(rh.hit.geomID, rh.hit.primID, rh.ray.tfar,
                                   Vector3d(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z), origin, dir);
  if (hit.distance_m < min_range_m || hit.distance_m > max_range_m) return std::nullopt;
  return hit;
}

void RayScene::CastBatch(const Vector3d* origins, const Vector3d* dirs, const double* max_range_m,
                         int n, std::optional<RayHit>* hits) const {
  constexpr unsigned kN = 16;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  for (int first = 0; first < n; first += kN) {
    const unsigned lanes = static_cast<unsigned>(std::min<int>(kN, n - first));
    alignas(64) RTCRayHit16 packet;
    alignas(64) int valid[kN];
    auto* rays = reinterpret_cast<RTCRayN*>(&packet.ray);
    for (unsigned i = 0; i < kN; ++i) {
      valid[i] = i < lanes ? -1 : 0;
      const int k = first + static_cast<int>(std::min(i, lanes - 1));
      SetRay(origins[k], dirs[k], 0.0, max_range_m[k], rays, kN, i);
      packet.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
      packet.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect16(valid, impl_->scene, &context, &packet);
    for (unsigned i = 0; i < lanes; ++i) {
      const int k = first + static_cast<int>(i);
      hits[k].reset();
      if (packet.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) continue;
      const RayHit hit =
          impl_->Refine(packet.hit.geomID[i], packet.hit.primID[i], packet.ray.tfar[i],
                        Vector3d(packet.hit.Ng_x[i], packet.hit.Ng_y[i], packet.hit.Ng_z[i]),
                        origins[k], dirs[k]);
      if (hit.distance_m >= 0.0 && hit.distance_m <= max_range_m[k]) hits[k] = hit;
    }
  }
}

int RayScene::geom_count() const { return impl_->geom_count; }

}  // namespace nodlab::sensors
