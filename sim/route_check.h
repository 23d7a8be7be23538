// Checks, before anything flies, that the take-off spot has a surface under it and that every leg
// of the route leaves the vehicle room to pass: rays along the leg's axis and along its edges (the
// vehicle's half-width to either side, its prop tips above and its legs below) must reach the
// leg's end unobstructed. A waypoint inside a wall fails here too, since the leg into it cannot
// reach it.
#pragma once

#include <vector>

#include <mujoco/mujoco.h>
#include <Eigen/Core>

#include "sim/collision_monitor.h"
#include "sim/sim_error.h"

namespace nodlab::sim {

class RouteError : public SimError {
 public:
  // waypoint_index: the mission waypoint the obstructed leg leads to or from, or one of these.
  static constexpr int kTakeoffSpot = -1;    // no surface under the take-off point
  static constexpr int kTakeoffHeight = -2;  // the climb ends above the surface taken off from
  RouteError(const std::string& what, int waypoint_index)
      : SimError(what), waypoint_index_(waypoint_index) {}
  int waypoint_index() const { return waypoint_index_; }

 private:
  int waypoint_index_;
};

struct VehicleEnvelope {
  double half_width_m = 0.30;  // props' reach to either side of the body origin
  double above_m = 0.06;       // prop tips above it
  double below_m = 0.13;       // leg feet below it
};

// d must hold the world's kinematics with the vehicle out of the way (mj_ray sees only the world).
// Throws SimError if nothing is under the spot within probe_height_m.
LandingSpot FindLandingSpot(const mjModel* m, const mjData* d, const Eigen::Vector2d& xy_m,
                            double probe_height_m);

// route_m: rest position, climb top, waypoints..., climb top, rest position; spot: where it takes
// off. Throws RouteError.
void CheckRoute(const mjModel* m, const mjData* d, const std::vector<Eigen::Vector3d>& route_m,
                const LandingSpot& spot, const VehicleEnvelope& envelope);

}  // namespace nodlab::sim
