// The distance from a point to the world's true surfaces: the static geoms the LiDAR sees (groups
// 0-2 welded to the world body; not the vehicle), from the same MuJoCo model and the same geometry
// as the ray caster. The truth for map accuracy: how far a mapped point lies from the nearest real
// surface, and which voxels a real surface passes through.
//
// Embree's point query walks a BVH over the triangles (boxes, meshes, and planes as rectangles)
// and the analytic shapes (spheres, capsules, cylinders, ellipsoids as user geometry); each
// candidate's distance is computed exactly in double (geom_closest.h). The surfaces of overlapping
// geoms are all surfaces here, so a point inside a solid may be nearer to a buried face than to
// the visible one; a point in free space is not affected (any path into a solid crosses its
// visible boundary first).
#pragma once

#include <memory>

#include <mujoco/mujoco.h>
#include <Eigen/Core>

namespace nodlab::sensors {

struct SurfacePoint {
  double distance_m = 0.0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // nearest surface point, world frame
  int geom_id = -1;                                 // MuJoCo geom id; -1 for an empty world
};

class SurfaceDistance {
 public:
  // Throws SimError on a geom type the LiDAR cannot see (height fields).
  explicit SurfaceDistance(const mjModel* m);
  SurfaceDistance(SurfaceDistance&&) noexcept;
  SurfaceDistance& operator=(SurfaceDistance&&) noexcept;
  ~SurfaceDistance();

  // The nearest surface point to p_world; distance infinity in an empty world.
  SurfacePoint Nearest(const Eigen::Vector3d& p_world) const;
  double Distance(const Eigen::Vector3d& p_world) const { return Nearest(p_world).distance_m; }
  // Whether a surface meets the closed axis-aligned box centre +- half_edge_m. Exact for
  // triangles (boxes, meshes, planes); for curved shapes the surface is taken as its tangent
  // plane at the point nearest the centre, which errs by about half_edge^2 / curvature radius.
  bool MeetsBox(const Eigen::Vector3d& centre_world, double half_edge_m) const;

  int triangle_count() const;
  int analytic_count() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace nodlab::sensors
