// A broad phase for MuJoCo 2.2 that knows the world is static. MuJoCo's own broad phase works on
// bodies, and a static world is one body, so at every step it tests every world geom against every
// vehicle geom: in a building of a hundred walls that costs several times the vehicle's dynamics.
// A contact can only arise with a geom whose bounding box comes within the vehicle's reach, so
// the culler enables collisions for those geoms alone, and turns contact detection off while there
// are none. The contacts MuJoCo finds, and so every result, stay exactly as without it.
#pragma once

#include <vector>

#include <mujoco/mujoco.h>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/vehicle.h"

namespace nodlab::sim {

class ContactCuller {
 public:
  // d: any state of m (world geoms are static). Keeps the geoms' own collision bits to restore.
  ContactCuller(const mjModel* m, const mjData* d, const VehicleLayout& vehicle);

  // Before each mj_step: updates m's collision bits for the vehicle's position in d.
  void Update(mjModel* m, const mjData* d);
  // Radius about the body origin that contains every colliding vehicle geom at any servo angle.
  double vehicle_reach_m() const { return reach_m_; }
  int near_geom_count() const { return near_count_; }

 private:
  struct WorldGeom {
    int id;
    int contype;
    int conaffinity;
    bool is_plane;
    Eigen::AlignedBox3d box;  // world-axis bounding box (not for planes)
    Eigen::Vector3d normal;   // planes: unit normal and a point on it
    Eigen::Vector3d point;
  };

  VehicleLayout vehicle_;
  std::vector<WorldGeom> geoms_;
  double reach_m_ = 0.0;
  bool contact_disabled_by_model_ = false;
  Eigen::Vector3d culled_at_m_ = Eigen::Vector3d::Constant(1e300);
  int near_count_ = 0;
};

}  // namespace nodlab::sim
