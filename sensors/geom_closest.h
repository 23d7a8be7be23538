// Exact closest points on MuJoCo's shapes and on triangles, in double precision, and the exact
// overlap test of a triangle with an axis-aligned box: the local pieces of the distance from a
// point to the world's true surfaces (`surface_distance`). Shapes follow geom_intersect.h's size
// conventions; a shape's surface is its boundary (a point inside a sphere is as far from it as
// the radius minus its distance from the centre).
#pragma once

#include <Eigen/Core>

#include "sensors/geom_intersect.h"

namespace nodlab::sensors {

// The point of the shape's surface nearest to p, both in the geom's frame. A bounded plane is its
// rectangle (half-extents size.x, size.y; 0 = unbounded); cylinders are closed by their caps. The
// ellipsoid's is found by bisection on the Lagrange multiplier, to rounding.
Eigen::Vector3d ClosestOnShape(Shape shape, const Eigen::Vector3d& size, const Eigen::Vector3d& p);

// The point of triangle (a, b, c) nearest to p (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d ClosestOnTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& c, const Eigen::Vector3d& p);

// Whether triangle (a, b, c) meets the closed box centre +- half (separating axis theorem,
// Akenine-Moller's 13 axes); touching counts.
bool TriangleMeetsBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                      const Eigen::Vector3d& centre, const Eigen::Vector3d& half);

}  // namespace nodlab::sensors
