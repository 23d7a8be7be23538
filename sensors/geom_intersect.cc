#include "sensors/geom_intersect.h"

#include <cmath>

#include <Eigen/Geometry>

namespace nodlab::sensors {
namespace {

using Eigen::Vector3d;

// Keeps the nearest candidate at distance >= 0.
struct Nearest {
  std::optional<LocalHit> hit;
  void Offer(double t, const Vector3d& normal) {
    if (t >= 0.0 && (!hit || t < hit->distance)) hit = LocalHit{t, normal.normalized()};
  }
};

// Roots of a t^2 + 2 b t + c = 0, smaller first; false when there are none.
bool SolveQuadratic(double a, double b, double c, double* t0, double* t1) {
  if (a <= 0.0) return false;
  const double det = b * b - a * c;
  if (det < 0.0) return false;
  const double root = std::sqrt(det);
  *t0 = (-b - root) / a;
  *t1 = (-b + root) / a;
  return true;
}

// Sphere of radius r centred at `centre`; `accept` filters points by where they lie.
template <typename Accept>
void OfferSphere(const Vector3d& centre, double r, const Vector3d& o, const Vector3d& d,
                 Accept accept, Nearest* nearest) {
  const Vector3d oc = o - centre;
  double t[2];
  if (!SolveQuadratic(d.dot(d), oc.dot(d), oc.dot(oc) - r * r, &t[0], &t[1])) return;
  for (double ti : t) {
    const Vector3d p = o + ti * d;
    if (accept(p)) nearest->Offer(ti, p - centre);
  }
}

// The lateral surface of a z-aligned cylinder, between z = -h and z = h.
void OfferTube(double r, double h, const Vector3d& o, const Vector3d& d, Nearest* nearest) {
  double t[2];
  const double a = d.x() * d.x() + d.y() * d.y();
  if (!SolveQuadratic(a, o.x() * d.x() + o.y() * d.y(), o.x() * o.x() + o.y() * o.y() - r * r,
                      &t[0], &t[1])) {
    return;
  }
  for (double ti : t) {
    const Vector3d p = o + ti * d;
    if (std::abs(p.z()) <= h) nearest->Offer(ti, Vector3d(p.x(), p.y(), 0.0));
  }
}

void OfferCaps(double r, double h, const Vector3d& o, const Vector3d& d, Nearest* nearest) {
  if (d.z() == 0.0) return;
  for (double z : {-h, h}) {
    const double t = (z - o.z()) / d.z();
    const Vector3d p = o + t * d;
    if (p.x() * p.x() + p.y() * p.y() <= r * r) nearest->Offer(t, Vector3d(0, 0, z));
  }
}

std::optional<LocalHit> IntersectPlane(const Vector3d& size, const Vector3d& o, const Vector3d& d) {
  if (d.z() >= 0.0) return std::nullopt;  // parallel, or seen from below
  const double t = -o.z() / d.z();
  if (t < 0.0) return std::nullopt;
  const Vector3d p = o + t * d;
  if (size.x() > 0.0 && std::abs(p.x()) > size.x()) return std::nullopt;
  if (size.y() > 0.0 && std::abs(p.y()) > size.y()) return std::nullopt;
  return LocalHit{t, Vector3d::UnitZ()};
}

std::optional<LocalHit> IntersectEllipsoid(const Vector3d& radii, const Vector3d& o,
                                           const Vector3d& d) {
  // In coordinates scaled to the unit sphere; t keeps its meaning since d is only rescaled.
  const Vector3d os = o.cwiseQuotient(radii);
  const Vector3d ds = d.cwiseQuotient(radii);
  Nearest nearest;
  double t[2];
  if (SolveQuadratic(ds.dot(ds), os.dot(ds), os.dot(os) - 1.0, &t[0], &t[1])) {
    for (double ti : t) {
      const Vector3d p = o + ti * d;
      nearest.Offer(ti, p.cwiseQuotient(radii.cwiseProduct(radii)));
    }
  }
  return nearest.hit;
}

}  // namespace

std::optional<LocalHit> IntersectShape(Shape shape, const Vector3d& size, const Vector3d& origin,
                                       const Vector3d& dir) {
  Nearest nearest;
  const double r = size.x();
  const double h = size.y();
  switch (shape) {
    case Shape::kPlane:
      return IntersectPlane(size, origin, dir);
    case Shape::kEllipsoid:
      return IntersectEllipsoid(size, origin, dir);
    case Shape::kSphere:
      OfferSphere(
          Vector3d::Zero(), r, origin, dir, [](const Vector3d&) { return true; }, &nearest);
      break;
    case Shape::kCylinder:
      OfferTube(r, h, origin, dir, &nearest);
      OfferCaps(r, h, origin, dir, &nearest);
      break;
    case Shape::kCapsule:
      OfferTube(r, h, origin, dir, &nearest);
      OfferSphere(
          Vector3d(0, 0, h), r, origin, dir, [h](const Vector3d& p) { return p.z() >= h; },
          &nearest);
      OfferSphere(
          Vector3d(0, 0, -h), r, origin, dir, [h](const Vector3d& p) { return p.z() <= -h; },
          &nearest);
      break;
  }
  return nearest.hit;
}

Vector3d ShapeHalfExtents(Shape shape, const Vector3d& size, double far_m) {
  const double r = size.x();
  switch (shape) {
    case Shape::kPlane:
      return Vector3d(size.x() > 0.0 ? size.x() : far_m, size.y() > 0.0 ? size.y() : far_m, 0.0);
    case Shape::kSphere:
      return Vector3d::Constant(r);
    case Shape::kCapsule:
      return Vector3d(r, r, size.y() + r);
    case Shape::kCylinder:
      return Vector3d(r, r, size.y());
    case Shape::kEllipsoid:
      return size;
  }
  return size;
}

std::optional<double> IntersectTriangle(const Vector3d& a, const Vector3d& b, const Vector3d& c,
                                        const Vector3d& origin, const Vector3d& dir) {
  // Moller-Trumbore.
  const Vector3d e1 = b - a;
  const Vector3d e2 = c - a;
  const Vector3d pv = dir.cross(e2);
  const double det = e1.dot(pv);
  if (det == 0.0) return std::nullopt;
  const double inv = 1.0 / det;
  const Vector3d tv = origin - a;
  const double u = tv.dot(pv) * inv;
  if (u < 0.0 || u > 1.0) return std::nullopt;
  const Vector3d qv = tv.cross(e1);
  const double v = dir.dot(qv) * inv;
  if (v < 0.0 || u + v > 1.0) return std::nullopt;
  const double t = e2.dot(qv) * inv;
  if (t < 0.0) return std::nullopt;
  return t;
}

}  // namespace nodlab::sensors
