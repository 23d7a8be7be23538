// The culler must leave MuJoCo's contacts exactly as they are without it: compared over many
// vehicle poses pressed against the walls, doorways and furniture of the building floor.
#include <catch2/catch.hpp>

#include <memory>
#include <random>
#include <set>
#include <tuple>

#include "sim/contact_culler.h"
#include "sim/vehicle.h"
#include "sim/world_model.h"
#include "tests/test_support.h"

using namespace nodlab;

namespace {
using ContactSet = std::set<std::tuple<int, int, long, long, long>>;

ContactSet Contacts(const mjData* d) {
  ContactSet set;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    set.insert({c.geom1, c.geom2, std::lround(c.pos[0] * 1e9), std::lround(c.pos[1] * 1e9),
                std::lround(c.pos[2] * 1e9)});
  }
  return set;
}
}  // namespace

TEST_CASE("culling far geoms leaves MuJoCo's contacts unchanged") {
  const sim::WorldModel world =
      sim::WorldModel::Load(test::SourcePath("sim/worlds/building_floor.xml"),
                            test::SourcePath("sim/uav_hframe/hframe.xml"));
  using ModelPtr = std::unique_ptr<mjModel, void (*)(mjModel*)>;
  using DataPtr = std::unique_ptr<mjData, void (*)(mjData*)>;
  ModelPtr full(mj_copyModel(nullptr, world.model()), mj_deleteModel);
  ModelPtr culled(mj_copyModel(nullptr, world.model()), mj_deleteModel);
  DataPtr d_full(mj_makeData(full.get()), mj_deleteData);
  DataPtr d_culled(mj_makeData(culled.get()), mj_deleteData);
  const sim::VehicleLayout v = sim::FindVehicle(full.get());
  mj_kinematics(culled.get(), d_culled.get());
  sim::ContactCuller culler(culled.get(), d_culled.get(), v);
  CHECK(culler.vehicle_reach_m() > 0.3);
  CHECK(culler.vehicle_reach_m() < 0.5);

  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int poses_with_contacts = 0, poses_far = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    // A random pose near a random world geom's centre, or anywhere on the floor.
    int g = 0;
    do g = static_cast<int>((unit(rng) + 1.0) * 0.5 * full->ngeom) % full->ngeom;
    while (v.IsVehicleGeom(full.get(), g));
    Eigen::Vector3d p(d_culled->geom_xpos + 3 * g);
    p += Eigen::Vector3d(unit(rng), unit(rng), unit(rng)) * 1.5;
    const Eigen::Quaterniond q =
        Eigen::Quaterniond(Eigen::Vector4d(unit(rng), unit(rng), unit(rng), unit(rng)))
            .normalized();
    const double servo_rad = 2.0 * unit(rng);
    for (mjData* d : {d_full.get(), d_culled.get()}) {
      double* root = d->qpos + v.root_qpos_adr;
      root[0] = p.x(), root[1] = p.y(), root[2] = p.z();
      root[3] = q.w(), root[4] = q.x(), root[5] = q.y(), root[6] = q.z();
      d->qpos[v.servo_qpos_adr] = servo_rad;
    }
    culler.Update(culled.get(), d_culled.get());
    mj_forward(full.get(), d_full.get());
    mj_forward(culled.get(), d_culled.get());
    const ContactSet expected = Contacts(d_full.get());
    REQUIRE(Contacts(d_culled.get()) == expected);
    poses_with_contacts += !expected.empty();
    poses_far += culler.near_geom_count() == 0;
  }
  // The comparison means something only if both cases occurred often.
  CHECK(poses_with_contacts > 300);
  CHECK(poses_far > 100);
}
