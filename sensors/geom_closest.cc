#include "sensors/geom_closest.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace nodlab::sensors {
namespace {

using Eigen::Vector3d;

Vector3d OnSphere(const Vector3d& centre, double r, const Vector3d& p) {
  const Vector3d d = p - centre;
  const double n = d.norm();
  return centre + (n > 0.0 ? (r / n) * d : Vector3d(r, 0, 0));
}

// A closed z-aligned cylinder of radius r, half-length h.
Vector3d OnCylinder(double r, double h, const Vector3d& p) {
  const double rho = std::hypot(p.x(), p.y());
  const Eigen::Vector2d u =
      rho > 0.0 ? Eigen::Vector2d(p.x() / rho, p.y() / rho) : Eigen::Vector2d::UnitX();
  const double z = std::clamp(p.z(), -h, h);
  if (rho > r || std::abs(p.z()) > h) {
    // Outside: the solid's nearest point is on its surface.
    const double rc = std::min(rho, r);
    return Vector3d(rc * u.x(), rc * u.y(), z);
  }
  if (r - rho < h - std::abs(p.z())) return Vector3d(r * u.x(), r * u.y(), p.z());
  return Vector3d(p.x(), p.y(), p.z() >= 0.0 ? h : -h);
}

// Eberly, "Distance from a point to an ellipse, an ellipsoid, or a hyperellipsoid": the nearest
// point is x_i = e_i^2 y_i / (t + e_i^2) for the one root t > -min e_i^2 of
// F(t) = sum (e_i y_i / (t + e_i^2))^2 - 1, F decreasing there. A zero coordinate is nudged off
// zero by a few nanometres so that root always exists (the degenerate interior cases).
Vector3d OnEllipsoid(const Vector3d& e, const Vector3d& p) {
  const double nudge = 1e-9 * e.maxCoeff();
  Vector3d y = p.cwiseAbs().cwiseMax(nudge);
  const Vector3d e2 = e.cwiseProduct(e);
  const auto F = [&](double t) {
    return (e.cwiseProduct(y).array() / (t + e2.array())).square().sum() - 1.0;
  };
  double lo = -e2.minCoeff();
  double hi = e.maxCoeff() * y.norm();  // F(hi) <= 0
  for (int i = 0; i < 2000; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (F(mid) > 0.0 ? lo : hi) = mid;
  }
  const double t = 0.5 * (lo + hi);
  Vector3d x = e2.cwiseProduct(y).array() / (t + e2.array());
  for (int i = 0; i < 3; ++i) {
    if (p[i] < 0.0) x[i] = -x[i];
  }
  return x;
}

}  // namespace

Vector3d ClosestOnShape(Shape shape, const Vector3d& size, const Vector3d& p) {
  const double r = size.x();
  const double h = size.y();
  switch (shape) {
    case Shape::kPlane: {
      const double hx = size.x() > 0.0 ? size.x() : INFINITY;
      const double hy = size.y() > 0.0 ? size.y() : INFINITY;
      return Vector3d(std::clamp(p.x(), -hx, hx), std::clamp(p.y(), -hy, hy), 0.0);
    }
    case Shape::kSphere:
      return OnSphere(Vector3d::Zero(), r, p);
    case Shape::kCapsule:
      return OnSphere(Vector3d(0, 0, std::clamp(p.z(), -h, h)), r, p);
    case Shape::kCylinder:
      return OnCylinder(r, h, p);
    case Shape::kEllipsoid:
      return OnEllipsoid(size, p);
  }
  return p;
}

Vector3d ClosestOnTriangle(const Vector3d& a, const Vector3d& b, const Vector3d& c,
                           const Vector3d& p) {
  const Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) {
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

bool TriangleMeetsBox(const Vector3d& a, const Vector3d& b, const Vector3d& c,
                      const Vector3d& centre, const Vector3d& half) {
  const Vector3d v[3] = {a - centre, b - centre, c - centre};
  const Vector3d edge[3] = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
  // True when the projections of the triangle and of the box on `axis` do not meet.
  const auto separated = [&](const Vector3d& axis) {
    const double p0 = v[0].dot(axis), p1 = v[1].dot(axis), p2 = v[2].dot(axis);
    const double r = half.dot(axis.cwiseAbs());
    return std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r;
  };
  for (int k = 0; k < 3; ++k) {
    if (separated(Vector3d::Unit(k))) return false;
  }
  if (separated(edge[0].cross(edge[1]))) return false;
  for (const Vector3d& e : edge) {
    for (int k = 0; k < 3; ++k) {
      if (separated(Vector3d::Unit(k).cross(e))) return false;
    }
  }
  return true;
}

}  // namespace nodlab::sensors
