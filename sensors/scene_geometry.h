// The geoms of the world (or of one rigid body) that the LiDAR sees, gathered from the MuJoCo
// model into plain data: boxes and meshes as triangles, the other shapes analytic with their
// poses. Both the ray caster (`ray_scene`) and the closest-surface query (`surface_distance`)
// are built from this, so they see exactly the same geometry.
#pragma once

#include <vector>

#include <mujoco/mujoco.h>
#include <Eigen/Core>

#include "sensors/geom_intersect.h"

namespace nodlab::sensors {

// Unbounded planes are cut at this half-size, beyond the sensor's 60 m reach from anywhere a
// vehicle can fly in a world of a few hundred metres.
constexpr double kPlaneFarM = 1e4;
// The LiDAR sees geom groups 0..2; group 3 holds collision proxies.
constexpr int kSensedGroups = 3;

// One analytic geom, with its pose in the scene frame.
struct AnalyticGeom {
  Shape shape;
  Eigen::Vector3d size;
  Eigen::Matrix3d R;  // scene from geom
  Eigen::Vector3d p;
  int geom_id;
};

struct SceneGeometry {
  std::vector<Eigen::Vector3d> verts;
  std::vector<Eigen::Vector3i> faces;  // indices into verts
  std::vector<int> face_geom;          // MuJoCo geom id of each face
  std::vector<AnalyticGeom> analytic;  // in model order
  int geom_count = 0;
};

// The sensed geoms welded to `weld_body` (0: the static world), in that body's frame. Throws
// SimError on a geom type the LiDAR cannot see (height fields).
SceneGeometry CollectSceneGeometry(const mjModel* m, int weld_body);

}  // namespace nodlab::sensors
