// Embree against MuJoCo's own mj_ray: two independent ray casters over the same model must agree
// on what each ray hits and how far away, in every shipped world and on the vehicle itself.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "sensors/ray_scene.h"
#include "sim/vehicle.h"
#include "sim/world_model.h"
#include "tests/test_support.h"

using namespace nodlab;
using Eigen::Vector3d;

namespace {

constexpr double kMaxRangeM = 60.0;
const mjtByte kSensedGroups[mjNGROUP] = {1, 1, 1, 0, 0, 0};

Vector3d RandomUnit(std::mt19937_64* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vector3d v(n(*rng), n(*rng), n(*rng));
  return v.normalized();
}

struct Agreement {
  int rays = 0;
  int hits = 0;
  double worst_m = 0.0;
  int mismatched = 0;
  int batch_differs = 0;
};

// mj_ray's answer, limited to the sensor's range.
std::optional<std::pair<double, int>> MujocoRay(const mjModel* m, const mjData* d,
                                                const Vector3d& o, const Vector3d& dir,
                                                bool with_static, int body_exclude) {
  int geom = -1;
  const double t =
      mj_ray(m, d, o.data(), dir.data(), kSensedGroups, with_static ? 1 : 0, body_exclude, &geom);
  if (t < 0.0 || t > kMaxRangeM) return std::nullopt;
  return std::make_pair(t, geom);
}

void Compare(const std::optional<std::pair<double, int>>& truth,
             const std::optional<sensors::RayHit>& hit, Agreement* a) {
  ++a->rays;
  if (truth.has_value() != hit.has_value()) {
    ++a->mismatched;
    return;
  }
  if (!truth) return;
  ++a->hits;
  a->worst_m = std::max(a->worst_m, std::abs(truth->first - hit->distance_m));
  // Where two surfaces coincide (a wall standing on the floor) either geom is right.
  const bool tie = std::abs(truth->first - hit->distance_m) < 1e-6;
  if (truth->second != hit->geom_id && !tie) ++a->mismatched;
}

// Random rays from anywhere inside the world's static geometry's bounding box.
Agreement CompareWorld(const std::string& world_file, int rays) {
  const sim::WorldModel world = sim::WorldModel::Load(
      test::SourcePath(world_file), test::SourcePath("sim/uav_hframe/hframe.xml"));
  const mjModel* m = world.model();
  const sim::VehicleLayout v = sim::FindVehicle(m);
  mjData* d = mj_makeData(m);
  d->qpos[v.root_qpos_adr + 2] = -1000.0;  // the vehicle out of every ray's way
  mj_kinematics(m, d);
  const sensors::RayScene scene = sensors::RayScene::StaticWorld(m);

  Vector3d lo = Vector3d::Constant(1e9), hi = Vector3d::Constant(-1e9);
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != 0 || m->geom_type[g] == mjGEOM_PLANE) continue;
    const Vector3d p(d->geom_xpos + 3 * g);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  lo.z() = 0.05;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vector3d> origins, dirs;
  for (int i = 0; i < rays; ++i) {
    origins.push_back(lo + (hi - lo).cwiseProduct(Vector3d(u(rng), u(rng), u(rng))));
    dirs.push_back(RandomUnit(&rng));
  }
  // Packets answer as single rays do.
  std::vector<std::optional<sensors::RayHit>> batch(rays);
  const std::vector<double> max_range(rays, kMaxRangeM);
  scene.CastBatch(origins.data(), dirs.data(), max_range.data(), rays, batch.data());
  Agreement a;
  for (int i = 0; i < rays; ++i) {
    const std::optional<sensors::RayHit> single = scene.Cast(origins[i], dirs[i], 0.0, kMaxRangeM);
    Compare(MujocoRay(m, d, origins[i], dirs[i], true, -1), single, &a);
    a.batch_differs += single.has_value() != batch[i].has_value() ||
                       (single && std::abs(single->distance_m - batch[i]->distance_m) > 1e-9);
  }
  mj_deleteData(d);
  return a;
}

}  // namespace

TEST_CASE("Embree agrees with mj_ray within 0.1 mm in every shipped world", "[sensors]") {
  std::vector<std::string> worlds;
  for (const auto& entry : std::filesystem::directory_iterator(test::SourcePath("sim/worlds"))) {
    if (entry.path().extension() == ".xml")
      worlds.push_back("sim/worlds/" + entry.path().filename().string());
  }
  std::sort(worlds.begin(), worlds.end());
  REQUIRE(worlds.size() >= 12);
  for (const std::string& world : worlds) {
    const Agreement a = CompareWorld(world, 4000);
    INFO(world << ": " << a.hits << " hits of " << a.rays << ", worst " << a.worst_m << " m, "
               << a.mismatched << " mismatched");
    CHECK(a.mismatched == 0);
    CHECK(a.worst_m < 1e-4);
    CHECK(a.hits > a.rays / 4);
    CHECK(a.batch_differs == 0);
  }
}

TEST_CASE("the vehicle's own geometry, cast in the body frame, agrees with mj_ray", "[sensors]") {
  test::TempDir dir;
  const sim::WorldModel world =
      sim::WorldModel::Load(dir.Write("room.xml", test::BoxRoomWorld(3, 3)),
                            test::SourcePath("sim/uav_hframe/hframe.xml"));
  const mjModel* m = world.model();
  const sim::VehicleLayout v = sim::FindVehicle(m);
  const int lidar_body = m->site_bodyid[v.lidar_site_id];
  const sensors::RayScene airframe = sensors::RayScene::RigidBody(m, v.body_id);
  CHECK(airframe.geom_count() > 10);

  mjData* d = mj_makeData(m);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Agreement a;
  for (int pose = 0; pose < 20; ++pose) {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(M_PI * u(rng), RandomUnit(&rng)));
    const Vector3d p(u(rng), u(rng), 1.5 + 0.3 * u(rng));
    for (int k = 0; k < 3; ++k) d->qpos[v.root_qpos_adr + k] = p[k];
    d->qpos[v.root_qpos_adr + 3] = q.w();
    d->qpos[v.root_qpos_adr + 4] = q.x();
    d->qpos[v.root_qpos_adr + 5] = q.y();
    d->qpos[v.root_qpos_adr + 6] = q.z();
    d->qpos[v.servo_qpos_adr] = 1.5 * u(rng);
    mj_kinematics(m, d);
    for (int i = 0; i < 200; ++i) {
      // From a point near the vehicle towards a point on it, so most rays hit something.
      const Vector3d target_body(0.3 * u(rng), 0.25 * u(rng), 0.08 * u(rng));
      const Vector3d o = p + q * (0.6 * RandomUnit(&rng));
      const Vector3d dir = (p + q * target_body - o).normalized();
      const auto truth = MujocoRay(m, d, o, dir, false, lidar_body);
      Compare(truth, airframe.Cast(q.inverse() * (o - p), q.inverse() * dir, 0.0, kMaxRangeM), &a);
    }
  }
  mj_deleteData(d);
  INFO(a.hits << " hits of " << a.rays << ", worst " << a.worst_m << " m, " << a.mismatched
              << " mismatched");
  CHECK(a.mismatched == 0);
  CHECK(a.worst_m < 1e-4);
  CHECK(a.hits > a.rays / 3);
}
