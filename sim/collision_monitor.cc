#include "sim/collision_monitor.h"

namespace nodlab::sim {

std::string GeomName(const mjModel* m, int geom_id) {
  const char* name = mj_id2name(m, mjOBJ_GEOM, geom_id);
  return name ? name : "geom #" + std::to_string(geom_id);
}

bool CollisionMonitor::IsLandingContact(const mjContact& c, int world_geom) const {
  const Eigen::Vector2d xy(c.pos[0], c.pos[1]);
  return world_geom == spot_.geom_id && (xy - spot_.xy_m).norm() <= spot_.radius_m;
}

std::optional<Contact> CollisionMonitor::FindCrash(const mjData* d) const {
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const bool first_is_vehicle = vehicle_.IsVehicleGeom(m_, c.geom1);
    const bool second_is_vehicle = vehicle_.IsVehicleGeom(m_, c.geom2);
    if (first_is_vehicle == second_is_vehicle) continue;
    const int vehicle_geom = first_is_vehicle ? c.geom1 : c.geom2;
    const int world_geom = first_is_vehicle ? c.geom2 : c.geom1;
    if (IsLandingContact(c, world_geom)) continue;
    return Contact{GeomName(m_, vehicle_geom), GeomName(m_, world_geom),
                   Eigen::Vector3d(c.pos[0], c.pos[1], c.pos[2])};
  }
  return std::nullopt;
}

bool CollisionMonitor::TouchesLandingSpot(const mjData* d) const {
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (vehicle_.IsVehicleGeom(m_, c.geom1) && IsLandingContact(c, c.geom2)) return true;
    if (vehicle_.IsVehicleGeom(m_, c.geom2) && IsLandingContact(c, c.geom1)) return true;
  }
  return false;
}

}  // namespace nodlab::sim
