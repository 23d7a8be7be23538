// The geometry the LiDAR sees, as an Embree scene built from the same MuJoCo model as the physics,
// so there is one source of truth for geometry. Boxes and meshes become triangles; spheres,
// capsules, cylinders, ellipsoids and planes stay analytic (Embree user geometry). Embree picks
// the first primitive along a ray and the distance is then recomputed in double precision, so a
// cast agrees with MuJoCo's own mj_ray to rounding.
//
// A scene is either the static world (geoms welded to the world body, world coordinates) or one
// rigid body's geoms in that body's frame. A moving vehicle is therefore never rebuilt: a ray is
// expressed in the body frame and cast against the body's scene.
//
// The LiDAR sees geom groups 0-2; group 3 holds collision proxies (the vehicle's prop spheres).
#pragma once

#include <memory>
#include <optional>

#include <mujoco/mujoco.h>
#include <Eigen/Core>

namespace nodlab::sensors {

struct RayHit {
  double distance_m = 0.0;
  int geom_id = -1;        // MuJoCo geom id
  Eigen::Vector3d normal;  // unit surface normal in the scene's frame (either side)
};

class RayScene {
 public:
  // Geoms welded to the world body. Throws SimError on a geom type the LiDAR cannot see
  // (height fields).
  static RayScene StaticWorld(const mjModel* m);
  // Geoms welded to `body_id` (not those of bodies moving on joints below it), in its frame.
  static RayScene RigidBody(const mjModel* m, int body_id);

  RayScene(RayScene&&) noexcept;
  RayScene& operator=(RayScene&&) noexcept;
  ~RayScene();

  // The first surface within [min_range_m, max_range_m] along origin + t * dir (dir unit).
  std::optional<RayHit> Cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                             double min_range_m, double max_range_m) const;
  // The first surface within [0, max_range_m[i]] of each of n rays, cast as packets: the rays of a
  // scan fan out from one point, and coherent rays traverse the scene faster together. Each
  // result is the same as Cast's for the same ray.
  void CastBatch(const Eigen::Vector3d* origins, const Eigen::Vector3d* dirs,
                 const double* max_range_m, int n, std::optional<RayHit>* hits) const;
  int geom_count() const;

  struct Impl;

 private:
  explicit RayScene(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace nodlab::sensors
