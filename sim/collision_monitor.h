// Watches MuJoCo's contacts for the vehicle touching anything but its landing spot.
#pragma once

#include <optional>
#include <string>

#include <mujoco/mujoco.h>
#include <Eigen/Core>

#include "sim/vehicle.h"

namespace nodlab::sim {

struct Contact {
  std::string vehicle_geom;
  std::string world_geom;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
};

struct LandingSpot {
  int geom_id = -1;  // the surface under the take-off point
  Eigen::Vector2d xy_m = Eigen::Vector2d::Zero();
  double radius_m = 0.5;  // contacts with that surface within this radius are allowed
  double z_m = 0.0;       // surface height
};

class CollisionMonitor {
 public:
  CollisionMonitor(const mjModel* m, const VehicleLayout& vehicle, const LandingSpot& spot)
      : m_(m), vehicle_(vehicle), spot_(spot) {}

  // The first contact of the vehicle with anything other than its landing spot, if any.
  std::optional<Contact> FindCrash(const mjData* d) const;
  // Whether any part of the vehicle rests on the landing spot.
  bool TouchesLandingSpot(const mjData* d) const;

 private:
  bool IsLandingContact(const mjContact& c, int world_geom) const;

  const mjModel* m_;
  VehicleLayout vehicle_;
  LandingSpot spot_;
};

std::string GeomName(const mjModel* m, int geom_id);

}  // namespace nodlab::sim
