#include "sensors/sensed_world.h"

#include <cmath>

namespace nodlab::sensors {

SensedWorld::SensedWorld(const mjModel* m, int vehicle_body_id) : world_(RayScene::StaticWorld(m)) {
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

std::optional<BeamHit> SensedWorld::Cast(const BeamOrigin& origin, const Eigen::Vector3d& dir_lidar,
                                         double min_range_m, double max_range_m) const {
  const Eigen::Vector3d dir_world = origin.T_world_lidar.linear() * dir_lidar;
  std::optional<RayHit> hit =
      world_.Cast(origin.T_world_lidar.translation(), dir_world, min_range_m, max_range_m);
  Eigen::Vector3d dir_hit_frame = dir_world;
  if (vehicle_) {
    const Eigen::Vector3d dir_body = origin.T_body_lidar.linear() * dir_lidar;
    const double reach = hit ? hit->distance_m : max_range_m;
    if (std::optional<RayHit> own =
            vehicle_->Cast(origin.T_body_lidar.translation(), dir_body, min_range_m, reach)) {
      hit = own;
      dir_hit_frame = dir_body;
    }
  }
  if (!hit) return std::nullopt;
  return BeamHit{hit->distance_m, std::abs(hit->normal.dot(dir_hit_frame)), hit->geom_id};
}

void SensedWorld::CastFan(const std::vector<BeamOrigin>& origins,
                          const std::vector<Eigen::Vector3d>& dirs_lidar, double max_range_m,
                          std::vector<std::optional<BeamHit>>* hits) const {
  const int n = static_cast<int>(origins.size());
  fan_origin_.resize(n);
  fan_dir_.resize(n);
  fan_max_.assign(n, max_range_m);
  fan_hit_.resize(n);
  hits->assign(n, std::nullopt);
  for (int i = 0; i < n; ++i) {
    fan_origin_[i] = origins[i].T_world_lidar.translation();
    fan_dir_[i] = origins[i].T_world_lidar.linear() * dirs_lidar[i];
  }
  world_.CastBatch(fan_origin_.data(), fan_dir_.data(), fan_max_.data(), n, fan_hit_.data());
  for (int i = 0; i < n; ++i) {
    if (const std::optional<RayHit>& h = fan_hit_[i]) {
      (*hits)[i] = BeamHit{h->distance_m, std::abs(h->normal.dot(fan_dir_[i])), h->geom_id};
      fan_max_[i] = h->distance_m;
    }
  }
  if (!vehicle_) return;
  for (int i = 0; i < n; ++i) {
    fan_origin_[i] = origins[i].T_body_lidar.translation();
    fan_dir_[i] = origins[i].T_body_lidar.linear() * dirs_lidar[i];
  }
  vehicle_->CastBatch(fan_origin_.data(), fan_dir_.data(), fan_max_.data(), n, fan_hit_.data());
  for (int i = 0; i < n; ++i) {
    if (const std::optional<RayHit>& h = fan_hit_[i]) {
      (*hits)[i] = BeamHit{h->distance_m, std::abs(h->normal.dot(fan_dir_[i])), h->geom_id};
    }
  }
}

}  // namespace nodlab::sensors
