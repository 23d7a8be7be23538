#include "sensors/embree_scene.h"

#include <cmath>

#include <Eigen/Core>

#include "sensors/geom_intersect.h"
#include "sim/sim_error.h"

namespace nodlab::sensors {

using Eigen::Vector3d;

namespace {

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

}  // namespace

EmbreeScene::EmbreeScene(const SceneGeometry& geometry, RTCSceneFlags flags,
                         RTCIntersectFunctionN intersect) {
  device_ = rtcNewDevice("threads=1");
  if (!device_) throw sim::SimError("Embree: cannot create a device");
  scene_ = rtcNewScene(device_);
  rtcSetSceneFlags(scene_, flags);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
  for (const AnalyticGeom& a : geometry.analytic) AttachAnalytic(&a, intersect);
  AttachTriangles(geometry);
  rtcCommitScene(scene_);
}

EmbreeScene::~EmbreeScene() {
  if (scene_) rtcReleaseScene(scene_);
  if (device_) rtcReleaseDevice(device_);
}

void EmbreeScene::AttachAnalytic(const AnalyticGeom* g, RTCIntersectFunctionN intersect) {
  RTCGeometry eg = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(eg, 1);
  rtcSetGeometryUserData(eg, const_cast<AnalyticGeom*>(g));
  rtcSetGeometryBoundsFunction(eg, BoundsCallback, nullptr);
  if (intersect) rtcSetGeometryIntersectFunction(eg, intersect);
  rtcCommitGeometry(eg);
  const unsigned id = rtcAttachGeometry(scene_, eg);
  rtcReleaseGeometry(eg);
  if (analytic_.size() <= id) analytic_.resize(id + 1, nullptr);
  analytic_[id] = g;
}

void EmbreeScene::AttachTriangles(const SceneGeometry& geometry) {
  const std::vector<Vector3d>& verts = geometry.verts;
  const std::vector<Eigen::Vector3i>& faces = geometry.faces;
  if (faces.empty()) return;
  RTCGeometry eg = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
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
  triangle_geom_id_ = rtcAttachGeometry(scene_, eg);
  rtcReleaseGeometry(eg);
}

}  // namespace nodlab::sensors
