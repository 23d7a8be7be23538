#include "sensors/ray_scene.h"

#include <algorithm>
#include <cassert>
#include <limits>
#include <string>
#include <vector>

#include <embree3/rtcore.h>
#include <Eigen/Geometry>

#include "sensors/embree_scene.h"
#include "sensors/geom_intersect.h"
#include "sensors/scene_geometry.h"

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

std::vector<Vector3d> FaceNormals(const SceneGeometry& g) {
  std::vector<Vector3d> normals;
  normals.reserve(g.faces.size());
  for (const Eigen::Vector3i& f : g.faces) {
    normals.push_back(
        (g.verts[f[1]] - g.verts[f[0]]).cross(g.verts[f[2]] - g.verts[f[0]]).normalized());
  }
  return normals;
}

}  // namespace

struct RayScene::Impl {
  SceneGeometry geometry;             // its analytic geoms are Embree's user data: never resized
  std::vector<Vector3d> face_normal;  // unit, from the double vertices
  EmbreeScene embree;

  explicit Impl(SceneGeometry g)
      : geometry(std::move(g)),
        face_normal(FaceNormals(geometry)),
        embree(geometry, RTC_SCENE_FLAG_ROBUST, IntersectCallback) {}

  RayHit Refine(unsigned geom_id, unsigned prim_id, float tfar, const Vector3d& Ng,
                const Vector3d& o, const Vector3d& d) const;
};

// Embree decided which primitive is first (in float); the distance and normal are recomputed in
// double from the primitive itself.
RayHit RayScene::Impl::Refine(unsigned geom_id, unsigned prim_id, float tfar, const Vector3d& Ng,
                              const Vector3d& o, const Vector3d& d) const {
  if (geom_id == embree.triangle_geom_id()) {
    const Vector3d& n = face_normal[prim_id];
    const Vector3d& a = geometry.verts[geometry.faces[prim_id][0]];
    return RayHit{(a - o).dot(n) / d.dot(n), geometry.face_geom[prim_id], n};
  }
  const AnalyticGeom& g = embree.analytic(geom_id);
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
  rtcIntersect1(impl_->embree.scene(), &context, &rh);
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
    rtcIntersect16(valid, impl_->embree.scene(), &context, &packet);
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
