// `nodlab bench rays`: the LiDAR simulation's cost on the default indoor mission. The mission is
// flown; at every scan the 1081 beam poses are interpolated from the recorded motion and cast
// against the world and the airframe, and only that work is timed (thread CPU time).
#include <cstdio>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/bench_command.h"
#include "cli/cpu_time.h"
#include "cli/prepared_run.h"
#include "sensors/lidar_mount.h"
#include "sensors/motion_history.h"
#include "sensors/sensed_world.h"
#include "sensors/sensor_rig.h"
#include "sensors/utm30lx_model.h"

namespace nodlab::cli {
namespace {

// The UTM-30LX fires 1081 steps every 25 ms.
constexpr double kSensorStepsPerS = sensors::Utm30lx::kSteps / sensors::Utm30lx::kScanPeriodS;

struct RayFigures {
  double sim_s = 0.0;
  uint64_t scans = 0;
  uint64_t rays = 0;
  double cast_cpu_s = 0.0;    // interpolation + casting + the returns model
  double interp_cpu_s = 0.0;  // interpolation alone
  double physics_cpu_s = 0.0;
  double record_ns_per_step = 0.0;
  int64_t physics_steps = 0;
};

sensors::MotionSample Sample(const sim::Simulation& sim) {
  const sim::BodyPose pose = sim.body_pose();
  return {sim.time_s(), pose.p_world_m, pose.q_world_body, sim.servo_angle_rad()};
}

// Adding a pose to the history is all a physics step costs the LiDAR: the airframe's scene is
// never rebuilt. Timed over the whole flight's samples in one loop, since one add is a few ns.
double RecordNsPerStep(const std::vector<sensors::MotionSample>& samples) {
  sensors::MotionHistory history(0.1);
  const double start = ThreadCpuSeconds();
  for (int repeat = 0; repeat < 20; ++repeat) {
    sensors::MotionHistory fresh(0.1);
    for (const sensors::MotionSample& s : samples) fresh.Add(s);
    history = fresh;
  }
  return 1e9 * (ThreadCpuSeconds() - start) / (20.0 * static_cast<double>(samples.size()));
}

RayFigures Measure(PreparedRun& run, double duration_s) {
  sim::Simulation& sim = *run.simulation;
  const sensors::SensedWorld world(
      sim.model(), run.scenario.sensors.lidar_sees_airframe ? sim.vehicle().body_id : -1);
  const sensors::LidarMount mount = sensors::MountFromModel(sim.model(), sim.vehicle());
  sensors::Utm30lxModel lidar(run.scenario.sensors.lidar, &world, run.scenario.seed);
  sensors::MotionHistory history(0.1);
  std::vector<sensors::MotionSample> samples{Sample(sim)};
  history.Add(samples.back());
  std::vector<sensors::BeamOrigin> origins;
  const double span_s = (sensors::Utm30lx::kSteps - 1) * sensors::Utm30lx::kStepPeriodS;
  RayFigures f;
  while (sim.running() && sim.time_s() < duration_s) {
    const double physics_start = ThreadCpuSeconds();
    sim.Step();
    f.physics_cpu_s += ThreadCpuSeconds() - physics_start;
    samples.push_back(Sample(sim));
    history.Add(samples.back());
    const double scan_start_s = static_cast<double>(f.scans) * sensors::Utm30lx::kScanPeriodS;
    if (scan_start_s + span_s > history.latest_t_s()) continue;
    const double t0 = ThreadCpuSeconds();
    sensors::ScanOrigins(history, mount, scan_start_s, &origins);
    const double t1 = ThreadCpuSeconds();
    lidar.Scan(scan_start_s, f.scans, origins);
    f.cast_cpu_s += ThreadCpuSeconds() - t0;
    f.interp_cpu_s += t1 - t0;
    ++f.scans;
  }
  f.sim_s = sim.time_s();
  f.rays = lidar.rays_cast();
  f.physics_steps = sim.step_count();
  f.record_ns_per_step = RecordNsPerStep(samples);
  return f;
}

}  // namespace

int BenchRays(const std::string& scenario_path, double duration_s, bool json) {
  PreparedRun run = PrepareRun(scenario_path, {});
  const RayFigures f = Measure(run, duration_s);
  const double steps = static_cast<double>(f.scans) * sensors::Utm30lx::kSteps;
  const double physics_us = 1e6 * f.physics_cpu_s / static_cast<double>(f.physics_steps);
  nlohmann::json j = {
      {"scenario", run.scenario.file},
      {"sim_time_s", f.sim_s},
      {"scans", f.scans},
      {"rays_cast", f.rays},
      {"rays_per_step", static_cast<double>(f.rays) / steps},
      {"rays_per_s", static_cast<double>(f.rays) / f.cast_cpu_s},
      {"steps_per_s", steps / f.cast_cpu_s},
      {"us_per_scan", 1e6 * f.cast_cpu_s / static_cast<double>(f.scans)},
      {"interpolation_share_pct", 100.0 * f.interp_cpu_s / f.cast_cpu_s},
      {"sensor_core_pct", 100.0 * kSensorStepsPerS / (steps / f.cast_cpu_s)},
      {"pose_record_ns_per_physics_step", f.record_ns_per_step},
      {"physics_us_per_step", physics_us},
      {"pose_record_share_of_physics_pct", 0.1 * f.record_ns_per_step / physics_us}};
  if (json) {
    std::printf("%s\n", j.dump().c_str());
    return kExitOk;
  }
  std::printf("nodlab bench rays: UTM-30LX on %s, %.1f s flown, one thread\n",
              run.scenario.file.c_str(), f.sim_s);
  std::printf("  %-44s %12llu\n", "scans", static_cast<unsigned long long>(f.scans));
  std::printf("  %-44s %12.3f\n", "rays cast per step (edges, translucency)",
              j["rays_per_step"].get<double>());
  std::printf("  %-44s %12.2f\n", "rays per CPU second [M]", j["rays_per_s"].get<double>() / 1e6);
  std::printf("  %-44s %12.1f\n", "CPU per scan [us]", j["us_per_scan"].get<double>());
  std::printf("  %-44s %12.1f\n", "of which pose interpolation [%]",
              j["interpolation_share_pct"].get<double>());
  std::printf("  %-44s %12.2f\n", "emulating 43,240 steps/s [% of a core]",
              j["sensor_core_pct"].get<double>());
  std::printf("  %-44s %12.1f\n", "moving airframe, per physics step [ns]", f.record_ns_per_step);
  std::printf("  %-44s %12.3f\n", "  as a share of the physics step [%]",
              j["pose_record_share_of_physics_pct"].get<double>());
  return kExitOk;
}

}  // namespace nodlab::cli
