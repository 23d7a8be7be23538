// Exact ray intersections with MuJoCo's analytic geom shapes, in the geom's own frame and in double
// precision. Embree finds which primitive a ray hits first (in float); these give the distance
// and normal that the sensor reports, so results agree with MuJoCo's mj_ray to rounding.
//
// Shapes follow MuJoCo's size conventions: sphere (radius), capsule and cylinder (radius,
// half-length along z), ellipsoid (three semi-axes), plane (half-extents in x and y, 0 meaning
// unbounded; seen only from its +z side, as in mj_ray).
#pragma once

#include <optional>

#include <Eigen/Core>

namespace nodlab::sensors {

enum class Shape { kPlane, kSphere, kCapsule, kCylinder, kEllipsoid };

struct LocalHit {
  double distance = 0.0;   // along the unit direction [m]
  Eigen::Vector3d normal;  // outward unit normal at the hit, geom frame
};

// The first intersection at distance >= 0 of the ray origin + t * dir (dir unit length), if any.
// A ray starting inside a closed shape hits its far side.
std::optional<LocalHit> IntersectShape(Shape shape, const Eigen::Vector3d& size,
                                       const Eigen::Vector3d& origin, const Eigen::Vector3d& dir);

// Half-extents of the shape's axis-aligned box in its own frame (unbounded planes get `far_m`).
Eigen::Vector3d ShapeHalfExtents(Shape shape, const Eigen::Vector3d& size, double far_m);

// The first intersection at distance >= 0 with triangle (a, b, c), seen from either side.
std::optional<double> IntersectTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                        const Eigen::Vector3d& c, const Eigen::Vector3d& origin,
                                        const Eigen::Vector3d& dir);

}  // namespace nodlab::sensors
