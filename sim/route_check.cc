#include "sim/route_check.h"

#include <cmath>
#include <sstream>

namespace nodlab::sim {
namespace {

struct Hit {
  double distance_m = -1.0;
  int geom_id = -1;
};

Hit CastRay(const mjModel* m, const mjData* d, const Eigen::Vector3d& from,
            const Eigen::Vector3d& unit_dir) {
  Hit hit;
  mjtNum pnt[3] = {from.x(), from.y(), from.z()};
  mjtNum vec[3] = {unit_dir.x(), unit_dir.y(), unit_dir.z()};
  hit.distance_m = mj_ray(m, d, pnt, vec, nullptr, 1, -1, &hit.geom_id);
  return hit;
}

std::string Format(const Eigen::Vector3d& p) {
  std::ostringstream out;
  out.precision(3);
  out << std::fixed << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return out.str();
}

// Offsets of the rays that stand for the vehicle's outline around a leg's axis.
std::vector<Eigen::Vector3d> OutlineOffsets(const Eigen::Vector3d& dir,
                                            const VehicleEnvelope& envelope) {
  std::vector<Eigen::Vector3d> offsets = {Eigen::Vector3d::Zero()};
  const Eigen::Vector2d horizontal = dir.head<2>();
  if (horizontal.norm() > 0.2) {
    const Eigen::Vector3d side = Eigen::Vector3d(-horizontal.y(), horizontal.x(), 0.0).normalized();
    offsets.push_back(side * envelope.half_width_m);
    offsets.push_back(-side * envelope.half_width_m);
    offsets.push_back(Eigen::Vector3d(0.0, 0.0, envelope.above_m));
    offsets.push_back(Eigen::Vector3d(0.0, 0.0, -envelope.below_m));
  } else {
    for (const Eigen::Vector3d axis : {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()}) {
      offsets.push_back(axis * envelope.half_width_m);
      offsets.push_back(-axis * envelope.half_width_m);
    }
  }
  return offsets;
}

}  // namespace

LandingSpot FindLandingSpot(const mjModel* m, const mjData* d, const Eigen::Vector2d& xy_m,
                            double probe_height_m) {
  const Hit hit =
      CastRay(m, d, Eigen::Vector3d(xy_m.x(), xy_m.y(), probe_height_m), -Eigen::Vector3d::UnitZ());
  if (hit.geom_id < 0) {
    std::ostringstream out;
    out << "no surface under the take-off spot (" << xy_m.x() << ", " << xy_m.y() << ")";
    throw RouteError(out.str(), RouteError::kTakeoffSpot);
  }
  LandingSpot spot;
  spot.geom_id = hit.geom_id;
  spot.xy_m = xy_m;
  spot.z_m = probe_height_m - hit.distance_m;
  return spot;
}

void CheckRoute(const mjModel* m, const mjData* d, const std::vector<Eigen::Vector3d>& route_m,
                const LandingSpot& spot, const VehicleEnvelope& envelope) {
  const int waypoint_count = static_cast<int>(route_m.size()) - 4;
  for (size_t leg = 0; leg + 1 < route_m.size(); ++leg) {
    const Eigen::Vector3d delta = route_m[leg + 1] - route_m[leg];
    const double length = delta.norm();
    if (length < 1e-9) continue;
    const Eigen::Vector3d dir = delta / length;
    for (const Eigen::Vector3d& offset : OutlineOffsets(dir, envelope)) {
      const Hit hit = CastRay(m, d, route_m[leg] + offset, dir);
      if (hit.geom_id < 0 || hit.distance_m > length) continue;
      // The spot is the first surface below the climb's top, so a climb above the ceiling finds
      // the roof, and the first leg then runs back down through it to a waypoint that has a
      // floor under it (one with none is below the floor itself: the waypoint is wrong).
      const bool through_spot = leg == 1 && hit.geom_id == spot.geom_id;
      if (through_spot && CastRay(m, d, route_m[leg + 1], -Eigen::Vector3d::UnitZ()).geom_id >= 0) {
        std::ostringstream out;
        out << "the climb ends " << route_m[1].z() - spot.z_m << " m above '"
            << GeomName(m, spot.geom_id) << "' (top at z = " << spot.z_m
            << " m), the first surface under it, and the leg to the first waypoint runs back "
               "through it";
        throw RouteError(out.str(), RouteError::kTakeoffHeight);
      }
      // Legs 1..n lead to waypoint leg-1; the return leg comes from the last waypoint.
      int waypoint = RouteError::kTakeoffSpot;
      if (leg >= 1 && static_cast<int>(leg) <= waypoint_count) waypoint = static_cast<int>(leg) - 1;
      if (static_cast<int>(leg) == waypoint_count + 1) waypoint = waypoint_count - 1;
      throw RouteError("the leg from " + Format(route_m[leg]) + " to " + Format(route_m[leg + 1]) +
                           " runs into '" + GeomName(m, hit.geom_id) + "' at " +
                           Format(route_m[leg] + offset + hit.distance_m * dir),
                       waypoint);
    }
  }
}

}  // namespace nodlab::sim
