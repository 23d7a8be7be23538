#include "cli/scan_command.h"

#include <cstdio>

#include <Eigen/Geometry>

#include "cli/prepared_run.h"
#include "scenarios/scenario.h"
#include "sensors/sensed_world.h"
#include "sensors/utm30lx_model.h"
#include "sim/sim_error.h"
#include "sim/world_model.h"

namespace nodlab::cli {

int ScanWorld(const ScanOptions& options) {
  std::unique_ptr<sim::WorldModel> world;
  try {
    world = std::make_unique<sim::WorldModel>(
        sim::WorldModel::Load(options.world, scenario::DefaultScenario().vehicle));
  } catch (const sim::SimError& e) {
    throw InputError(e.what());
  }
  // The world alone: the vehicle's own geometry is not in the way of a free-standing sensor.
  const sensors::SensedWorld sensed(world->model(), -1);
  sensors::LidarConfig config;
  config.noise = !options.no_noise;
  sensors::Utm30lxModel lidar(config, &sensed, options.seed);

  const std::array<double, 6>& p = options.lidar_pose;
  sensors::BeamOrigin origin;
  origin.T_world_lidar.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  origin.T_world_lidar.linear() = (Eigen::AngleAxisd(p[5], Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(p[4], Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(p[3], Eigen::Vector3d::UnitX()))
                                      .toRotationMatrix();
  const std::vector<sensors::BeamOrigin> origins(sensors::Utm30lx::kSteps, origin);
  const sensors::LidarScan scan = lidar.Scan(0.0, 0, origins);
  for (int i = 0; i < scan.step_count(); ++i) {
    std::printf("%d %.6f %.3f %u\n", i, sensors::Utm30lx::StepAngleRad(i), scan.Range(i),
                scan.Intensity(i));
  }
  return kExitOk;
}

}  // namespace nodlab::cli
