#include "sensors/surface_distance.h"

#include <cmath>
#include <limits>
#include <vector>

#include <embree3/rtcore.h>
#include <Eigen/Geometry>

#include "sensors/embree_scene.h"
#include "sensors/geom_closest.h"
#include "sensors/scene_geometry.h"

namespace nodlab::sensors {

using Eigen::Vector3d;

namespace {

// Embree tests its float bounds against the query sphere at a float position: the radius is
// widened by this so rounding never drops a candidate (float's ulp is 8 um at 100 m).
double Widened(double radius_m) { return radius_m * (1.0 + 1e-5) + 1e-4; }

// A plane geom as its rectangle (unbounded sides cut at kPlaneFarM), two triangles.
void PlaneTriangles(const AnalyticGeom& g, SceneGeometry* out) {
  const double hx = g.size.x() > 0.0 ? g.size.x() : kPlaneFarM;
  const double hy = g.size.y() > 0.0 ? g.size.y() : kPlaneFarM;
  const int base = static_cast<int>(out->verts.size());
  for (const auto& [x, y] : {std::pair{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}}) {
    out->verts.push_back(g.R * Vector3d(x, y, 0.0) + g.p);
  }
  out->faces.emplace_back(base, base + 1, base + 2);
  out->faces.emplace_back(base, base + 2, base + 3);
  out->face_geom.insert(out->face_geom.end(), 2, g.geom_id);
}

// The geometry with its planes as rectangles (so Embree's point query sees them as triangles), the
// other analytic geoms kept in order.
SceneGeometry WithPlanesAsTriangles(SceneGeometry g) {
  std::vector<AnalyticGeom> curved;
  for (const AnalyticGeom& a : g.analytic) {
    if (a.shape == Shape::kPlane) {
      PlaneTriangles(a, &g);
    } else {
      curved.push_back(a);
    }
  }
  g.analytic = std::move(curved);
  return g;
}

}  // namespace

struct SurfaceDistance::Impl {
  SceneGeometry geometry;  // planes moved to the triangles; the rest is Embree's user data
  EmbreeScene embree;

  explicit Impl(SceneGeometry g)
      : geometry(WithPlanesAsTriangles(std::move(g))),
        embree(geometry, RTC_SCENE_FLAG_NONE, nullptr) {}
};

namespace {

// One query's state, handed to Embree's callback for each candidate primitive.
struct Query {
  const SurfaceDistance::Impl* scene = nullptr;
  Vector3d p;
  // Nearest mode: the best so far. Box mode (half_edge_m > 0): whether a surface meets the box.
  SurfacePoint best{std::numeric_limits<double>::infinity(), Vector3d::Zero(), -1};
  double half_edge_m = 0.0;
  bool meets = false;
};

bool QueryCallback(RTCPointQueryFunctionArguments* args) {
  auto* q = static_cast<Query*>(args->userPtr);
  const SurfaceDistance::Impl& s = *q->scene;
  if (q->meets) return false;
  Vector3d closest = Vector3d::Zero();
  int geom_id = -1;
  if (args->geomID == s.embree.triangle_geom_id()) {
    const Eigen::Vector3i& f = s.geometry.faces[args->primID];
    const Vector3d& a = s.geometry.verts[f[0]];
    const Vector3d& b = s.geometry.verts[f[1]];
    const Vector3d& c = s.geometry.verts[f[2]];
    geom_id = s.geometry.face_geom[args->primID];
    if (q->half_edge_m > 0.0) {
      q->meets = TriangleMeetsBox(a, b, c, q->p, Vector3d::Constant(q->half_edge_m));
    } else {
      closest = ClosestOnTriangle(a, b, c, q->p);
    }
  } else {
    const AnalyticGeom& g = s.embree.analytic(args->geomID);
    geom_id = g.geom_id;
    closest = g.R * ClosestOnShape(g.shape, g.size, g.R.transpose() * (q->p - g.p)) + g.p;
    if (q->half_edge_m > 0.0) {
      // The tangent plane at the nearest point (normal n) meets the box iff d <= h |n|_1.
      const Vector3d to_centre = q->p - closest;
      const double d = to_centre.norm();
      q->meets = d == 0.0 || d <= q->half_edge_m * to_centre.cwiseAbs().sum() / d;
    }
  }
  if (q->half_edge_m > 0.0) {
    if (!q->meets) return false;
    args->query->radius = 0.0f;
    return true;
  }
  const double d = (q->p - closest).norm();
  if (d >= q->best.distance_m) return false;
  q->best = SurfacePoint{d, closest, geom_id};
  args->query->radius = static_cast<float>(Widened(d));
  return true;
}

void RunQuery(const SurfaceDistance::Impl& s, double radius_m, Query* q) {
  q->scene = &s;
  RTCPointQuery query;
  query.x = static_cast<float>(q->p.x());
  query.y = static_cast<float>(q->p.y());
  query.z = static_cast<float>(q->p.z());
  query.radius = static_cast<float>(radius_m);
  query.time = 0.0f;
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(s.embree.scene(), &query, &context, QueryCallback, q);
}

}  // namespace

SurfaceDistance::SurfaceDistance(const mjModel* m)
    : impl_(std::make_unique<Impl>(CollectSceneGeometry(m, 0))) {}
SurfaceDistance::SurfaceDistance(SurfaceDistance&&) noexcept = default;
SurfaceDistance& SurfaceDistance::operator=(SurfaceDistance&&) noexcept = default;
SurfaceDistance::~SurfaceDistance() = default;

SurfacePoint SurfaceDistance::Nearest(const Vector3d& p_world) const {
  Query q;
  q.p = p_world;
  RunQuery(*impl_, std::numeric_limits<float>::infinity(), &q);
  return q.best;
}

bool SurfaceDistance::MeetsBox(const Vector3d& centre_world, double half_edge_m) const {
  Query q;
  q.p = centre_world;
  q.half_edge_m = half_edge_m;
  RunQuery(*impl_, Widened(std::sqrt(3.0) * half_edge_m), &q);
  return q.meets;
}

int SurfaceDistance::triangle_count() const {
  return static_cast<int>(impl_->geometry.faces.size());
}
int SurfaceDistance::analytic_count() const {
  return static_cast<int>(impl_->geometry.analytic.size());
}

}  // namespace nodlab::sensors
