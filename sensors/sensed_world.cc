#include "sensors/sensed_world.h"

#include <cmath>

namespace nodlab::sensors {

SensedWorld::SensedWorld(const mjModel* m, int vehicle_body_id)
    : world_(RayScene::StaticWorld(m)) {
  if (vehicle_body_id >= 0) vehicle_ = RayScene::RigidBody(m, vehicle_body_id);
  reflectivity_.resize(m->ngeom);
  opacity_.resize(m->ngeom);
  for (int g = 0; g < m->ngeom; ++g) {
    const int mat = m->geom_matid[g];
    const float* rgba = mat >= 0 ? m->mat_rgba + 4 * mat : m->geom_rgba + 4 * g;
    reflectivity_[g] = (rgba[0] + rgba[1] + rgba[2]) / 3.0;
    opacity_[g] = rgba[3];
  }
}

std::optional<BeamHit> SensedWorld::Cast(const BeamOrigin& origin,
                                         const Eigen::Vector3d& dir_lidar, double min_range_m,
                                         double max_range_m) const {
  const Eigen::Vector3d dir_world = origin.T_world_lidar.linear() * dir_lidar;
  std::optional<RayHit> hit =
      world_.Cast(origin.T_world_lidar.translation(), dir_world, min_range_m, max_range_m);
  Eigen::Vector3d dir_hit_frame = dir_world;
  if (vehicle_) {
    const Eigen::Vector3d dir_body = origin.T_body_lidar.linear() * dir_lidar;
    const double reach = hit ? hit->distance_m : max_range_m;
    if (std::optional<RayHit> own = vehicle_->Cast(origin.T_body_lidar.translation(), dir_body,
                                                   min_range_m, reach)) {
      hit = own;
      dir_hit_frame = dir_body;
    }
  }
  if (!hit) return std::nullopt;
  return BeamHit{hit->distance_m, std::abs(hit->normal.dot(dir_hit_frame)), hit->geom_id};
}

}  // namespace nodlab::sensors
