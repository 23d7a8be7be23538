// Internal to sensors/ (it includes Embree, which stays private to nodlab_sensors): the Embree
// scene that the ray caster (ray_scene.cc) and the closest-surface query (surface_distance.cc)
// both build from a SceneGeometry. Analytic geoms become one-primitive user geometries whose
// bounds are their float-widened boxes, the triangles one triangle geometry; each user decides
// what to do with a candidate (an intersect callback, a point-query callback).
#pragma once

#include <vector>

#include <embree3/rtcore.h>

#include "sensors/scene_geometry.h"

namespace nodlab::sensors {

class EmbreeScene {
 public:
  // Attaches geometry.analytic (in order, as Embree geometry ids 0, 1, ...) then the triangles,
  // and commits. `geometry` is Embree's user data: it must outlive this scene and its analytic
  // geoms must not move. `intersect` may be null (a scene only for point queries). Throws
  // SimError when Embree cannot create a device.
  EmbreeScene(const SceneGeometry& geometry, RTCSceneFlags flags, RTCIntersectFunctionN intersect);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  RTCScene scene() const { return scene_; }
  // The Embree geometry id of the triangles; RTC_INVALID_GEOMETRY_ID without any.
  unsigned triangle_geom_id() const { return triangle_geom_id_; }
  // The analytic geom behind an Embree geometry id other than the triangles'.
  const AnalyticGeom& analytic(unsigned geom_id) const { return *analytic_[geom_id]; }

 private:
  void AttachAnalytic(const AnalyticGeom* g, RTCIntersectFunctionN intersect);
  void AttachTriangles(const SceneGeometry& geometry);

  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  unsigned triangle_geom_id_ = RTC_INVALID_GEOMETRY_ID;
  std::vector<const AnalyticGeom*> analytic_;  // by Embree geometry id; null for the triangles
};

}  // namespace nodlab::sensors
