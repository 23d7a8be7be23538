// The distance to the world's true surfaces against independent truth: a box room and analytic
// shapes measured by hand, brute force over every primitive of a shipped world, dense sampling
// of triangles and ellipsoids, and the ray caster (no surface is nearer than where a ray hits).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "sensors/geom_closest.h"
#include "sensors/ray_scene.h"
#include "sensors/scene_geometry.h"
#include "sensors/surface_distance.h"
#include "sim/world_model.h"
#include "tests/test_support.h"

using namespace nodlab;
using Eigen::Vector3d;

namespace {

sim::WorldModel LoadWorld(const std::string& path) {
  return sim::WorldModel::Load(path, test::SourcePath("sim/uav_hframe/hframe.xml"));
}

int GeomId(const mjModel* m, const char* name) { return mj_name2id(m, mjOBJ_GEOM, name); }

Vector3d Uniform(std::mt19937_64* rng, const Vector3d& lo, const Vector3d& hi) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return lo + (hi - lo).cwiseProduct(Vector3d(u(*rng), u(*rng), u(*rng)));
}

}  // namespace

TEST_CASE("distances in a box room are the ones measured by hand", "[sensors]") {
  test::TempDir dir;
  // Walls' inner faces at x = +-3, y = +-2, 0.1 m thick; floor plane 4 x 3 half-size at z = 0;
  // ceiling's lower face at z = 3.
  const sim::WorldModel world = LoadWorld(dir.Write("room.xml", test::BoxRoomWorld(3, 2)));
  const sensors::SurfaceDistance truth(world.model());
  const mjModel* m = world.model();
  CHECK(truth.Distance({1.0, 0.5, 1.0}) == Approx(1.0).margin(1e-12));  // the floor
  const sensors::SurfacePoint corner = truth.Nearest({2.5, -1.8, 2.2});
  CHECK(corner.distance_m == Approx(0.2).margin(1e-12));
  CHECK(corner.geom_id == GeomId(m, "wall_south"));
  CHECK((corner.point - Vector3d(2.5, -2.0, 2.2)).norm() < 1e-12);
  CHECK(truth.Distance({0.0, 0.0, 2.9}) == Approx(0.1).margin(1e-12));    // the ceiling
  CHECK(truth.Distance({0.0, 0.0, -0.5}) == Approx(0.5).margin(1e-12));   // under the floor
  CHECK(truth.Distance({3.05, 0.0, 1.0}) == Approx(0.05).margin(1e-12));  // inside a wall
  // Outside: the floor's rectangle ends at x = 4, nearer than the wall's outer face at 3.1.
  CHECK(truth.Distance({5.0, 0.0, 1.0}) == Approx(std::sqrt(2.0)).margin(1e-12));
  CHECK(truth.Distance({3.5, 0.0, 1.0}) == Approx(0.4).margin(1e-12));

  // Voxels: closed boxes, exact for flat faces (a centre-within-half-diagonal test would
  // accept the second, 0.06 m from the wall with a half-diagonal of 0.087 m).
  CHECK(truth.MeetsBox({2.95, 0.0, 1.0}, 0.05));   // touches the face x = 3
  CHECK(!truth.MeetsBox({2.94, 0.0, 1.0}, 0.05));  // ends at x = 2.99
  CHECK(truth.MeetsBox({1.0, 1.0, 0.04}, 0.05));   // the floor passes through
  CHECK(!truth.MeetsBox({1.0, 1.0, 1.5}, 0.5));    // free space, 1 m from the floor
  CHECK(truth.MeetsBox({1.0, 1.0, 1.5}, 1.0));     // grown to reach the walls and floor
}

TEST_CASE("curved shapes: distances by hand, inside and out", "[sensors]") {
  test::TempDir dir;
  const sim::WorldModel world = LoadWorld(
      dir.Write("shapes.xml",
                "<mujoco><compiler angle=\"radian\"/><worldbody>"
                "<geom name=\"ball\" type=\"sphere\" size=\"0.5\" pos=\"0 0 10\"/>"
                "<geom name=\"drum\" type=\"cylinder\" size=\"0.3 0.5\" pos=\"10 0 10\"/>"
                "<geom name=\"pill\" type=\"capsule\" size=\"0.2 0.4\" pos=\"-10 0 10\" "
                "euler=\"0 1.5707963267948966 0\"/>"
                "<geom name=\"egg\" type=\"ellipsoid\" size=\"1 0.5 0.25\" pos=\"0 10 10\"/>"
                "</worldbody></mujoco>"));
  const sensors::SurfaceDistance truth(world.model());
  CHECK(truth.analytic_count() == 4);
  CHECK(truth.Distance({0, 0, 11}) == Approx(0.5).margin(1e-12));
  CHECK(truth.Distance({0, 0, 10.1}) == Approx(0.4).margin(1e-12));
  CHECK(truth.Distance({10, 0, 10.7}) == Approx(0.2).margin(1e-12));  // above the cap
  CHECK(truth.Distance({10.5, 0, 10}) == Approx(0.2).margin(1e-12));  // beside the tube
  CHECK(truth.Distance({10.5, 0, 10.7}) == Approx(std::sqrt(0.08)).margin(1e-12));  // the rim
  CHECK(truth.Distance({10.05, 0, 10}) == Approx(0.25).margin(1e-12));  // inside, side nearer
  CHECK(truth.Distance({10, 0, 10.4}) == Approx(0.1).margin(1e-12));    // inside, cap nearer
  // The capsule lies along x: its end caps are at x = -10 +- 0.6.
  CHECK(truth.Distance({-9.0, 0, 10}) == Approx(0.4).margin(1e-9));
  CHECK(truth.Distance({-10.2, 0, 10.5}) == Approx(0.3).margin(1e-9));
  CHECK(truth.Distance({2, 10, 10}) == Approx(1.0).margin(1e-9));
  CHECK(truth.Distance({0, 10, 11}) == Approx(0.75).margin(1e-9));
  CHECK(truth.Distance({0, 10, 10}) == Approx(0.25).margin(1e-7));  // the centre: degenerate
}

TEST_CASE("the ellipsoid's nearest point is on it, normal to it, and beats dense sampling",
          "[sensors]") {
  std::mt19937_64 rng(3);
  const Vector3d e(1.2, 0.7, 0.3);
  // The surface sampled on a fine latitude-longitude grid.
  std::vector<Vector3d> samples;
  for (int i = 0; i <= 400; ++i) {
    const double theta = M_PI * i / 400.0;
    for (int j = 0; j < 800; ++j) {
      const double phi = 2.0 * M_PI * j / 800.0;
      samples.push_back(e.cwiseProduct(Vector3d(std::sin(theta) * std::cos(phi),
                                                std::sin(theta) * std::sin(phi), std::cos(theta))));
    }
  }
  for (int k = 0; k < 200; ++k) {
    const Vector3d p = Uniform(&rng, -2.0 * e, 2.0 * e);
    const Vector3d x = sensors::ClosestOnShape(sensors::Shape::kEllipsoid, e, p);
    CHECK(x.cwiseQuotient(e).squaredNorm() == Approx(1.0).margin(1e-9));
    const Vector3d normal = x.cwiseQuotient(e.cwiseProduct(e)).normalized();
    const Vector3d to_p = p - x;
    if (to_p.norm() > 1e-6) CHECK(std::abs(to_p.normalized().dot(normal)) > 1.0 - 1e-9);
    double sampled = std::numeric_limits<double>::infinity();
    for (const Vector3d& s : samples) sampled = std::min(sampled, (p - s).norm());
    CHECK(to_p.norm() <= sampled + 1e-12);
    CHECK(to_p.norm() > sampled - 0.01);  // grid spacing under 1 cm
  }
}

TEST_CASE("triangle closest points and box overlap agree with dense sampling", "[sensors]") {
  std::mt19937_64 rng(11);
  const Vector3d lo = Vector3d::Constant(-1.0), hi = Vector3d::Constant(1.0);
  int met = 0, missed = 0;
  for (int k = 0; k < 300; ++k) {
    const Vector3d a = Uniform(&rng, lo, hi), b = Uniform(&rng, lo, hi), c = Uniform(&rng, lo, hi);
    const Vector3d p = Uniform(&rng, 1.5 * lo, 1.5 * hi);
    const Vector3d centre = Uniform(&rng, lo, hi);
    const double half = 0.05 + 0.3 * std::uniform_real_distribution<double>(0, 1)(rng);
    double nearest = std::numeric_limits<double>::infinity();
    double linf = std::numeric_limits<double>::infinity();  // to the box centre
    constexpr int kN = 300;
    for (int i = 0; i <= kN; ++i) {
      for (int j = 0; i + j <= kN; ++j) {
        const Vector3d s = a + (b - a) * (double(i) / kN) + (c - a) * (double(j) / kN);
        nearest = std::min(nearest, (p - s).norm());
        linf = std::min(linf, (s - centre).cwiseAbs().maxCoeff());
      }
    }
    const double d = (p - sensors::ClosestOnTriangle(a, b, c, p)).norm();
    const double spacing = std::max({(b - a).norm(), (c - a).norm(), (c - b).norm()}) / kN;
    CHECK(d <= nearest + 1e-12);
    CHECK(d >= nearest - spacing);
    const bool meets = sensors::TriangleMeetsBox(a, b, c, centre, Vector3d::Constant(half));
    if (linf <= half) CHECK(meets);
    if (linf > half + spacing) CHECK(!meets);
    (meets ? met : missed)++;
  }
  CHECK(met > 20);
  CHECK(missed > 30);
}

TEST_CASE("the point query equals brute force over every primitive of a shipped world",
          "[sensors]") {
  const sim::WorldModel world = LoadWorld(test::SourcePath("sim/worlds/courtyard.xml"));
  const mjModel* m = world.model();
  const sensors::SurfaceDistance truth(m);
  const sensors::SceneGeometry g = sensors::CollectSceneGeometry(m, 0);
  REQUIRE(g.faces.size() > 100);  // the fountain's mesh
  std::mt19937_64 rng(5);
  double worst = 0.0;
  for (int k = 0; k < 300; ++k) {
    const Vector3d p = Uniform(&rng, Vector3d(-30, -30, -1), Vector3d(30, 30, 12));
    double brute = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3i& f : g.faces) {
      const Vector3d x = sensors::ClosestOnTriangle(g.verts[f[0]], g.verts[f[1]], g.verts[f[2]], p);
      brute = std::min(brute, (p - x).norm());
    }
    for (const sensors::AnalyticGeom& a : g.analytic) {
      const Vector3d local = a.R.transpose() * (p - a.p);
      brute = std::min(brute, (local - sensors::ClosestOnShape(a.shape, a.size, local)).norm());
    }
    worst = std::max(worst, std::abs(truth.Distance(p) - brute));
  }
  CHECK(worst < 1e-9);
}

TEST_CASE("no surface is nearer than a ray's hit, and hits lie on the surfaces", "[sensors]") {
  const sim::WorldModel world = LoadWorld(test::SourcePath("sim/worlds/building_floor.xml"));
  const sensors::SurfaceDistance truth(world.model());
  const sensors::RayScene rays = sensors::RayScene::StaticWorld(world.model());
  std::mt19937_64 rng(9);
  std::normal_distribution<double> n(0.0, 1.0);
  int hits = 0;
  for (int k = 0; k < 200; ++k) {
    const Vector3d p = Uniform(&rng, Vector3d(-19, -12, 0.1), Vector3d(19, 12, 2.9));
    const double d = truth.Distance(p);
    double shortest = std::numeric_limits<double>::infinity();
    for (int r = 0; r < 50; ++r) {
      const Vector3d dir = Vector3d(n(rng), n(rng), n(rng)).normalized();
      const std::optional<sensors::RayHit> hit = rays.Cast(p, dir, 0.0, 60.0);
      if (!hit) continue;
      ++hits;
      shortest = std::min(shortest, hit->distance_m);
      CHECK(truth.Distance(p + hit->distance_m * dir) < 1e-6);
    }
    CHECK(d <= shortest + 1e-9);
    // Along the direction to the nearest surface point, the ray hits at exactly that distance.
    const sensors::SurfacePoint s = truth.Nearest(p);
    if (d > 1e-6) {
      const std::optional<sensors::RayHit> hit = rays.Cast(p, (s.point - p) / d, 0.0, 60.0);
      REQUIRE(hit);
      CHECK(hit->distance_m == Approx(d).margin(1e-9));
    }
  }
  CHECK(hits > 5000);
}
