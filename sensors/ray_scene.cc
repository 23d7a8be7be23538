#include "sensors/ray_scene.h"

#include <algorithm>
#include <cassert>
#include <limits>
#include <string>
#include <vector>

#include <embree3/rtcore.h>
#include <Eigen/Geometry>

#include "sensors/geom_intersect.h"
#include "sensors/scene_geometry.h"
#include "sim/sim_error.h"

namespace nodlab::sensors {

using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

std::optional<LocalHit> CastAnalytic(const AnalyticGeom& g, const Vector3d& o, const Vector3d& d) {
  std::optional<LocalHit> hit =
      IntersectShape(g.shape, g.size, g.R.transpose() * (o - g.p), g.R.transpose() * d);
  if (hit) hit->normal = g.R * hit->normal;
  return hit;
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

}  // namespace

struct RayScene::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  SceneGeometry geometry;             // its analytic geoms are Embree's user data: never resized
  std::vector<Vector3d> face_normal;  // unit, from the double vertices
  unsigned triangle_geom_id = RTC_INVALID_GEOMETRY_ID;
  // Indexed by Embree geometry id; null for the triangle geometry.
  std::vector<const AnalyticGeom*> analytic;

  explicit Impl(SceneGeometry g) : geometry(std::move(g)) {
    device = rtcNewDevice("threads=1");
    if (!device) throw sim::SimError("Embree: cannot create a device");
    scene = rtcNewScene(device);
    rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
    for (const AnalyticGeom& a : geometry.analytic) AttachAnalytic(&a);
    AttachTriangles();
    rtcCommitScene(scene);
  }
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }

  void AttachAnalytic(const AnalyticGeom* g);
  void AttachTriangles();
  RayHit Refine(unsigned geom_id, unsigned prim_id, float tfar, const Vector3d& Ng,
                const Vector3d& o, const Vector3d& d) const;
};

void RayScene::Impl::AttachAnalytic(const AnalyticGeom* g) {
  RTCGeometry eg = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(eg, 1);
  rtcSetGeometryUserData(eg, const_cast<AnalyticGeom*>(g));
  rtcSetGeometryBoundsFunction(eg, BoundsCallback, nullptr);
  rtcSetGeometryIntersectFunction(eg, IntersectCallback);
  rtcCommitGeometry(eg);
  const unsigned id = rtcAttachGeometry(scene, eg);
  rtcReleaseGeometry(eg);
  if (analytic.size() <= id) analytic.resize(id + 1, nullptr);
  analytic[id] = g;
}

void RayScene::Impl::AttachTriangles() {
  const std::vector<Vector3d>& verts = geometry.verts;
  const std::vector<Eigen::Vector3i>& faces = geometry.faces;
  for (const Eigen::Vector3i& f : faces) {
    face_normal.push_back(
        (verts[f[1]] - verts[f[0]]).cross(verts[f[2]] - verts[f[0]]).normalized());
  }
  if (faces.empty()) return;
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

// Embree decided which primitive is first (in float); the distance and normal are recomputed in
// double from the primitive itself.
RayHit RayScene::Impl::Refine(unsigned geom_id, unsigned prim_id, float tfar, const Vector3d& Ng,
                              const Vector3d& o, const Vector3d& d) const {
  if (geom_id == triangle_geom_id) {
    const Vector3d& n = face_normal[prim_id];
    const Vector3d& a = geometry.verts[geometry.faces[prim_id][0]];
    return RayHit{(a - o).dot(n) / d.dot(n), geometry.face_geom[prim_id], n};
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

RayScene RayScene::StaticWorld(const mjModel* m) {
  return RayScene(std::make_unique<Impl>(CollectSceneGeometry(m, 0)));
}

RayScene RayScene::RigidBody(const mjModel* m, int body_id) {
  return RayScene(std::make_unique<Impl>(CollectSceneGeometry(m, m->body_weldid[body_id])));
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

int RayScene::geom_count() const { return impl_->geometry.geom_count; }

}  // namespace nodlab::sensors
