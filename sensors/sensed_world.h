// Everything a LiDAR beam can meet: the static world and, optionally, the vehicle's own airframe
// (so self-returns from arms, legs and props happen as on the real UAV). The airframe's scene is
// built once in the body frame; a beam is cast in world coordinates against the world and in
// body coordinates against the airframe, so moving the vehicle costs nothing per physics step.
//
// Surface properties come from the model's colours: reflectivity is the mean of a geom's (or its
// material's) red, green and blue, and its alpha is the fraction of beams the surface stops (a
// spinning prop's disc, glass), so the same file drives the render and the LiDAR.
#pragma once

#include <optional>
#include <vector>

#include <mujoco/mujoco.h>
#include <Eigen/Geometry>

#include "sensors/ray_scene.h"

namespace nodlab::sensors {

// The instant a beam is fired: where the LiDAR is in the world and on the airframe.
struct BeamOrigin {
  Eigen::Isometry3d T_world_lidar = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_body_lidar = Eigen::Isometry3d::Identity();
};

struct BeamHit {
  double range_m = 0.0;
  double cos_incidence = 1.0;  // between the beam and the surface normal
  int geom_id = -1;
};

class SensedWorld {
 public:
  // The static world; with vehicle_body_id >= 0 also the geoms welded to that body.
  SensedWorld(const mjModel* m, int vehicle_body_id);

  // The first surface along the lidar-frame direction `dir_lidar` between min and max range.
  std::optional<BeamHit> Cast(const BeamOrigin& origin, const Eigen::Vector3d& dir_lidar,
                              double min_range_m, double max_range_m) const;
  // Cast(origins[i], dirs_lidar[i], 0, max_range_m) for every i, as packets.
  void CastFan(const std::vector<BeamOrigin>& origins,
               const std::vector<Eigen::Vector3d>& dirs_lidar, double max_range_m,
               std::vector<std::optional<BeamHit>>* hits) const;
  double reflectivity(int geom_id) const { return reflectivity_[geom_id]; }
  double opacity(int geom_id) const { return opacity_[geom_id]; }
  bool has_vehicle() const { return vehicle_.has_value(); }

 private:
  RayScene world_;
  std::optional<RayScene> vehicle_;
  std::vector<double> reflectivity_;
  std::vector<double> opacity_;
  // Scratch for CastFan, kept to avoid allocating per scan: CastFan is const but not safe to
  // call from two threads on one SensedWorld (each sensor owns its own).
  mutable std::vector<Eigen::Vector3d> fan_origin_, fan_dir_;
  mutable std::vector<double> fan_max_;
  mutable std::vector<std::optional<RayHit>> fan_hit_;
};

}  // namespace nodlab::sensors
